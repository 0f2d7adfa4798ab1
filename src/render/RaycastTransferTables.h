#pragma once
// HWRC's transfer-function textures: the 1024 x 1024 pre-integrated (front, back) table of
// cardio::PreIntegrationTable as RGBA32F (rgb mean colour, a mean extinction tau in 1/mm) and a
// 4096-texel classification row (rgb colour, opacity per unit length) for MIP / MinIP. Both
// span -1024..3071 HU and are rebuilt only when the transfer function changes.
#include <vtkSmartPointer.h>
#include <vtkTextureObject.h>

#include <cstdint>
#include <vector>

#include "core/raycast/RaycastDefaults.h"
#include "core/raycast/TransferFunction.h"

class vtkOpenGLRenderWindow;

class vtkWindow;

namespace cardio {

class RaycastTransferTables {
 public:
  static constexpr int kPreIntegrationSize = cardio::kPreIntegrationSize;
  static constexpr int kClassificationSize = 4096;  // one texel per HU
  static constexpr double kHuMin = -1024.0;
  static constexpr double kHuMax = 3071.0;

  RaycastTransferTables();
  ~RaycastTransferTables();

  // Rebuilds the tables when `tf`'s revision differs from the resident one (or its nodes do,
  // for a different function that happens to carry the same revision). True when it rebuilt.
  bool update(vtkOpenGLRenderWindow* window, const TransferFunction& tf);
  vtkTextureObject* preIntegrated() const { return preIntegrated_; }
  vtkTextureObject* classification() const { return classification_; }
  int buildCount() const { return builds_; }
  // Bin width of the pre-integrated table: bilinear filtering spreads opacity this far in HU.
  static double binWidth() { return (kHuMax - kHuMin) / (kPreIntegrationSize - 1); }
  void release(vtkWindow* window);

 private:
  static std::vector<float> classificationTexels(const TransferFunction& tf);
  static void upload(vtkTextureObject* texture, vtkOpenGLRenderWindow* window, int width,
                     int height, const std::vector<float>& texels);

  vtkSmartPointer<vtkTextureObject> preIntegrated_, classification_;
  std::uint64_t revision_ = 0;
  std::vector<float> classificationTexels_;
  int builds_ = 0;
};

}  // namespace cardio
