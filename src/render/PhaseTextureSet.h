#pragma once
// The GPU side of a 4D series (paper 3.7, dynamic texture binding): every cardiac phase resident
// as its own int16 GL_R16_SNORM 3D texture, uploaded once, so that showing another phase binds
// another texture instead of uploading one. It also holds the series' empty-space flags,
// classified once per transfer function over the union of the phases' block HU ranges (minimum
// of the minima, maximum of the maxima): a block is skipped only when every HU any phase or any
// blend of two phases can take there is invisible, so one flag texture serves every frame.
//
// Residency: when the phases do not fit the memory budget (configured, else the free GPU memory
// that GL_NVX_gpu_memory_info or GL_ATI_meminfo report, else unlimited), only a ring of C >= 2
// phases is resident: the phase shown and the C - 1 after it, filled ahead, so playing forward
// uploads one phase per phase step and the bracketing pair is always on the GPU.
#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/PhaseSeries.h"
#include "core/TransferFunction.h"

class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

namespace cardio {

class PhaseTextureSet {
 public:
  // Throws std::invalid_argument for an empty series.
  explicit PhaseTextureSet(std::shared_ptr<const PhaseSeries> series);
  ~PhaseTextureSet();

  // A series of separately given images (one int16-convertible component each) at R-R positions
  // `rrPercent`. Throws std::invalid_argument naming the phase whose dimensions, spacing, origin
  // or direction differ from phase 0's, or when the counts differ.
  static PhaseSeries seriesFromImages(const std::vector<vtkImageData*>& images,
                                      const std::vector<double>& rrPercent,
                                      double rrIntervalMs = 833.0);

  enum class Residency { AllPhases, Ring };

  const PhaseSeries& series() const { return *series_; }
  std::size_t size() const { return phaseSlot_.size(); }
  // Bytes for the phase textures; 0 (the default) asks the GPU. The textures are released (in
  // their context) and the residency decided again at the next update.
  void setMemoryBudget(std::size_t bytes);
  // Makes phase `first` and the phases after it resident in `window`'s context: all phases (each
  // uploaded once) when they fit the budget, else the ring. The first call in a context decides
  // the residency. Throws std::runtime_error when the GL refuses a texture.
  void update(vtkOpenGLRenderWindow* window, std::size_t first);
  // The texture of `phase`, or null when it is not resident.
  vtkTextureObject* texture(std::size_t phase) const;
  // Phase textures uploaded so far: N for N phases with all resident, whatever the phases shown.
  int uploadCount() const { return uploads_; }
  Residency residency() const {
    return capacity_ < size() ? Residency::Ring : Residency::AllPhases;
  }
  // Phases resident at once (decided at the first update; N before it).
  std::size_t capacity() const { return capacity_; }
  // The context the textures live in (null before the first update).
  vtkOpenGLRenderWindow* context() const { return context_; }
  // Where the budget came from: "configured", "GL_NVX_gpu_memory_info", "GL_ATI_meminfo" or
  // "no GPU memory query" (then unlimited).
  const std::string& budgetSource() const { return budgetSource_; }
  // GPU memory the phase textures hold: 2 bytes per voxel per resident phase.
  std::size_t gpuBytes() const;
  std::size_t phaseBytes() const;
  // A vtkImageData with the series' geometry and no voxels, for placement and bounds.
  vtkImageData* geometryImage() const { return geometryImage_; }

  // Re-classifies the union block ranges and uploads the flags when the transfer function
  // (`tfTime`) or the context changed; `huMargin` as in EmptySpaceGrid::classify.
  void updateEmptySpace(vtkOpenGLRenderWindow* window, const TransferFunction& tf,
                        vtkMTimeType tfTime, double huMargin);
  vtkTextureObject* emptyFlags() const { return flags_; }
  const std::array<int, 3>& blockCounts() const { return blockCounts_; }
  // 1 where the block is empty over the union range (block x fastest), after updateEmptySpace.
  const std::vector<std::uint8_t>& unionEmptyFlags() const { return empty_; }

  void release(vtkWindow* window);

 private:
  void buildUnionRanges();
  void decideCapacity();
  void uploadInto(std::size_t slot, std::size_t phase);

  std::shared_ptr<const PhaseSeries> series_;
  std::vector<vtkSmartPointer<vtkTextureObject>> slots_;
  std::vector<int> slotPhase_;  // phase held by each slot, -1 when none
  std::vector<int> phaseSlot_;  // slot holding each phase, -1 when not resident
  vtkOpenGLRenderWindow* context_ = nullptr;
  std::size_t budget_ = 0;
  std::size_t capacity_ = 0;
  std::string budgetSource_ = "undecided";
  vtkSmartPointer<vtkImageData> geometryImage_;
  int uploads_ = 0;
  std::array<int, 3> blockCounts_{0, 0, 0};
  std::vector<int16_t> unionMin_, unionMax_;
  std::vector<std::uint8_t> empty_;
  vtkSmartPointer<vtkTextureObject> flags_;
  vtkMTimeType classifiedTime_ = 0;
};

}  // namespace cardio
