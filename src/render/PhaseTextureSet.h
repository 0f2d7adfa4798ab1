#pragma once
// The GPU side of a 4D series (paper 3.7, dynamic texture binding): every cardiac phase resident
// as its own int16 GL_R16_SNORM 3D texture, uploaded once, so that showing another phase binds
// another texture instead of uploading one. It also holds the series' empty-space flags, in one
// of two kinds (SkipGrid): Union classifies once per transfer function the union of all phases'
// block HU ranges (minimum of the minima, maximum of the maxima), so one flag texture serves
// every frame; PerPhase classifies the frame's own phase, or for a blended frame the union of its
// two phases (a blend of two HU lies between them), so it skips wherever that frame is empty
// even when the heart fills the block in another phase. Both give the same image.
//
// Residency: when the phases do not fit the memory budget (configured, else the free GPU memory
// that GL_NVX_gpu_memory_info or GL_ATI_meminfo report, else unlimited), only a ring of C >= 2
// phases is resident: the phase shown and the C - 1 after it. The ring is filled ahead of time
// through pixel buffers (PhasePrefetcher): a worker thread copies the next phases not resident
// into kStagingBuffers buffers while frames are drawn, and a frame moves a finished copy into the
// slot of the phase that just left the ring. Playing forward, the frame that shows a phase finds
// it resident; only a jump (or playing faster than a copy takes) uploads synchronously the
// bracketing pair it needs, and those uploads are counted. The staging buffers are driver (host)
// memory and not part of the texture budget. On a CPU rasteriser (llvmpipe), where a texture is
// host memory and staging only adds a copy, the default (Prefetch::Auto) uploads each phase
// directly in the frame that brings it into the ring, still C - 1 frames before it is shown.
#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/raycast/EmptySpaceGrid.h"
#include "core/PhaseSeries.h"
#include "core/raycast/TransferFunction.h"

class vtkImageData;
class vtkOpenGLRenderWindow;
class vtkTextureObject;
class vtkWindow;

namespace cardio {

class PhasePrefetcher;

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
  // How a ring is filled: through pixel buffers ahead of time (Always), by uploading each phase
  // in the frame that brings it into the ring (Never), or (Auto, the default) through pixel
  // buffers where the GL's transfers run beside the CPU and directly on a CPU rasteriser, where
  // a pixel buffer only adds a copy (PhasePrefetcher::transfersRunBesideTheCpu). Released as
  // setMemoryBudget.
  enum class Prefetch { Auto, Always, Never };
  void setPrefetch(Prefetch mode);
  // Whether the ring is being filled through pixel buffers: a ring, the mode, and a GL with
  // persistent buffer mappings (GL 4.4 or GL_ARB_buffer_storage).
  bool prefetching() const { return static_cast<bool>(prefetcher_); }
  // Makes phase `first` and the phases after it resident in `window`'s context: all phases (each
  // uploaded once) when they fit the budget, else the ring. The first call in a context decides
  // the residency. Throws std::runtime_error when the GL refuses a texture.
  void update(vtkOpenGLRenderWindow* window, std::size_t first);
  // The texture of `phase`, or null when it is not resident.
  vtkTextureObject* texture(std::size_t phase) const;
  static constexpr std::size_t kStagingBuffers = 2;

  // Phase textures uploaded so far: N for N phases with all resident, whatever the phases shown.
  int uploadCount() const { return uploads_; }
  // Of those, the ring's uploads from pixel buffers filled ahead, and the ones a frame had to make
  // itself for a phase it was about to show (a cold start or a jump).
  int prefetchedUploadCount() const { return prefetched_; }
  int synchronousUploadCount() const { return uploads_ - prefetched_; }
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

  enum class SkipGrid { Union, PerPhase };
  void setSkipGrid(SkipGrid grid) { skipGrid_ = grid; }
  // Makes the flags of a frame that blends phase `first` with `second` (second == first for one
  // phase) current: classified and uploaded once per transfer function (`tfTime`) and context,
  // then reused; `huMargin` as in EmptySpaceGrid::classify.
  void updateEmptySpace(vtkOpenGLRenderWindow* window, const TransferFunction& tf,
                        vtkMTimeType tfTime, double huMargin, std::size_t first,
                        std::size_t second);
  // The current flags and the fraction of the blocks they mark empty.
  vtkTextureObject* emptyFlags() const { return current_ ? current_->texture.Get() : nullptr; }
  double emptyFraction() const { return current_ ? current_->emptyFraction : 0.0; }
  const std::array<int, 3>& blockCounts() const { return blockCounts_; }

  void release(vtkWindow* window);

 private:
  struct BlockFlags {
    vtkSmartPointer<vtkTextureObject> texture;
    double emptyFraction = 0;
  };
  void buildBlockRanges();
  BlockFlags classify(const std::vector<int16_t>& low, const std::vector<int16_t>& high,
                      const TransferFunction& tf, double huMargin) const;
  void releaseFlags(vtkWindow* window);
  void decideCapacity();
  void streamRing(std::size_t first);
  bool resident(std::size_t phase) const { return phaseSlot_[phase] >= 0; }
  // A slot that is empty or holds a phase outside the ring starting at `first`.
  std::size_t freeSlot(std::size_t first) const;
  void uploadInto(std::size_t slot, std::size_t phase);
  void commitInto(std::size_t slot, std::size_t phase);

  std::shared_ptr<const PhaseSeries> series_;
  std::vector<vtkSmartPointer<vtkTextureObject>> slots_;
  std::vector<int> slotPhase_;  // phase held by each slot, -1 when none
  std::vector<int> phaseSlot_;  // slot holding each phase, -1 when not resident
  vtkOpenGLRenderWindow* context_ = nullptr;
  std::size_t budget_ = 0;
  std::size_t capacity_ = 0;
  std::string budgetSource_ = "undecided";
  vtkSmartPointer<vtkImageData> geometryImage_;
  int uploads_ = 0, prefetched_ = 0;
  Prefetch prefetch_ = Prefetch::Auto;
  std::unique_ptr<PhasePrefetcher> prefetcher_;  // Ring residency only, see prefetching()
  std::array<int, 3> blockCounts_{0, 0, 0};
  std::vector<EmptySpaceGrid> phaseGrids_;
  std::vector<int16_t> unionMin_, unionMax_;
  SkipGrid skipGrid_ = SkipGrid::Union;
  // Flags made for this transfer function and context, by (first, second); (-1, -1) is Union.
  std::map<std::pair<int, int>, BlockFlags> flags_;
  const BlockFlags* current_ = nullptr;
  vtkOpenGLRenderWindow* flagsContext_ = nullptr;
  vtkMTimeType classifiedTime_ = 0;
};

}  // namespace cardio
