#pragma once
// HWRC's empty-space skipping data (RENDERING.md): the cardio::EmptySpaceGrid of the volume,
// built when the volume changes, and its empty flags as a small R8 3D texture (one texel per
// 8^3 block), re-classified when the transfer function changes.
#include <vtkSmartPointer.h>
#include <vtkTextureObject.h>
#include <vtkType.h>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "core/raycast/EmptySpaceGrid.h"
#include "core/raycast/TransferFunction.h"

class vtkImageData;
class vtkOpenGLRenderWindow;

class vtkWindow;

namespace cardio {

class RaycastEmptySpace {
 public:
  RaycastEmptySpace();
  ~RaycastEmptySpace();

  // Rebuilds the grid when the volume texture was uploaded again since (`volumeUploads`
  // differs), re-classifies and uploads the flags when the grid, the transfer function
  // (`tfTime`: when it was last set) or the context changed. Classifies with a margin of
  // `huMargin` (the filtered table's bin width), so skipping stays invisible.
  void update(vtkOpenGLRenderWindow* window, vtkImageData* image, int volumeUploads,
              const TransferFunction& tf, vtkMTimeType tfTime, double huMargin);
  vtkTextureObject* flags() const { return flags_; }
  // Creates `texture` in `window`'s context as the R8 block texture of `empty` (1 = empty, block x
  // fastest, counts[0] x counts[1] x counts[2]); throws std::runtime_error when the GL refuses it.
  static void uploadFlags(vtkTextureObject* texture, vtkOpenGLRenderWindow* window,
                          const std::array<int, 3>& counts, const std::vector<std::uint8_t>& empty);
  const EmptySpaceGrid* grid() const { return grid_.get(); }
  void release(vtkWindow* window);

 private:
  std::unique_ptr<EmptySpaceGrid> grid_;
  int gridUploads_ = -1;
  vtkMTimeType classifiedTime_ = 0;
  vtkSmartPointer<vtkTextureObject> flags_;
};

}  // namespace cardio
