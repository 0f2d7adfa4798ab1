#include "render/PhaseTextureSet.h"

#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkTextureObject.h>
#include <vtk_glew.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "io/volume/VtkImageConversion.h"
#include "render/PhasePrefetcher.h"
#include "render/RaycastEmptySpace.h"
#include "render/RaycastVolumeTexture.h"

namespace cardio {

namespace {

vtkSmartPointer<vtkImageData> structureOnly(const VolumeGeometry& g) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(g.dimensions.data());
  image->SetSpacing(g.spacing.data());
  image->SetOrigin(g.origin.data());
  double d[9];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) d[3 * r + c] = g.direction[r][c];
  image->SetDirectionMatrix(d);
  return image;
}

// What differs between the placement of `image` and `first`, or "" when nothing does.
std::string geometryDifference(vtkImageData* image, vtkImageData* first) {
  const int* n = image->GetDimensions();
  const int* n0 = first->GetDimensions();
  if (n[0] != n0[0] || n[1] != n0[1] || n[2] != n0[2])
    return "dimensions " + std::to_string(n[0]) + "x" + std::to_string(n[1]) + "x" +
           std::to_string(n[2]) + " differ from phase 0's " + std::to_string(n0[0]) + "x" +
           std::to_string(n0[1]) + "x" + std::to_string(n0[2]);
  const auto near = [](const double* a, const double* b, int count) {
    for (int i = 0; i < count; ++i)
      if (std::abs(a[i] - b[i]) > 1e-6) return false;
    return true;
  };
  if (!near(image->GetSpacing(), first->GetSpacing(), 3)) return "spacing differs from phase 0's";
  if (!near(image->GetOrigin(), first->GetOrigin(), 3)) return "origin differs from phase 0's";
  if (!near(image->GetDirectionMatrix()->GetData(), first->GetDirectionMatrix()->GetData(), 9))
    return "direction matrix differs from phase 0's";
  return "";
}

}  // namespace

PhaseTextureSet::PhaseTextureSet(std::shared_ptr<const PhaseSeries> series)
    : series_(std::move(series)) {
  if (!series_ || series_->empty())
    throw std::invalid_argument("4D series: no phases to put on the GPU");
  phaseSlot_.assign(series_->size(), -1);
  capacity_ = series_->size();
  geometryImage_ = structureOnly(series_->geometry());
  buildBlockRanges();
}

PhaseTextureSet::~PhaseTextureSet() = default;

PhaseSeries PhaseTextureSet::seriesFromImages(const std::vector<vtkImageData*>& images,
                                              const std::vector<double>& rrPercent,
                                              double rrIntervalMs) {
  if (images.size() != rrPercent.size())
    throw std::invalid_argument("4D series: " + std::to_string(images.size()) + " images but " +
                                std::to_string(rrPercent.size()) + " R-R positions");
  PhaseSeries series(rrIntervalMs);
  for (std::size_t k = 0; k < images.size(); ++k) {
    const std::string source = "4D series phase " + std::to_string(k);
    if (!images[k]) throw std::invalid_argument(source + ": no image");
    const std::string difference = k == 0 ? "" : geometryDifference(images[k], images[0]);
    if (!difference.empty()) throw std::invalid_argument(source + ": " + difference);
    series.add(fromVtkImage(images[k], source), rrPercent[k], source);
  }
  return series;
}

void PhaseTextureSet::buildBlockRanges() {
  for (std::size_t k = 0; k < series_->size(); ++k) {
    phaseGrids_.emplace_back(series_->phase(k).volume);
    const EmptySpaceGrid& grid = phaseGrids_.back();
    if (k == 0) {
      blockCounts_ = grid.blockCounts();
      unionMin_ = grid.minimum();
      unionMax_ = grid.maximum();
      continue;
    }
    for (std::size_t b = 0; b < unionMin_.size(); ++b) {
      unionMin_[b] = std::min(unionMin_[b], grid.minimum()[b]);
      unionMax_[b] = std::max(unionMax_[b], grid.maximum()[b]);
    }
  }
}

void PhaseTextureSet::setMemoryBudget(std::size_t bytes) {
  budget_ = bytes;
  if (!context_) return;
  context_->MakeCurrent();
  release(context_);
}

void PhaseTextureSet::decideCapacity() {
  std::size_t budget = budget_;
  budgetSource_ = "configured";
  if (budget == 0) {
    budgetSource_ = "no GPU memory query";
    GLint kb[4] = {0, 0, 0, 0};
    if (glewIsSupported("GL_NVX_gpu_memory_info")) {
      glGetIntegerv(GL_GPU_MEMORY_INFO_CURRENT_AVAILABLE_VIDMEM_NVX, kb);
      budgetSource_ = "GL_NVX_gpu_memory_info";
    } else if (glewIsSupported("GL_ATI_meminfo")) {
      glGetIntegerv(GL_TEXTURE_FREE_MEMORY_ATI, kb);  // kb[0]: total free in the texture pool
      budgetSource_ = "GL_ATI_meminfo";
    }
    // Leave a tenth of the free memory to framebuffers, tables and other props.
    budget = kb[0] > 0 ? static_cast<std::size_t>(kb[0]) * 1024 / 10 * 9 : 0;
  }
  const std::size_t n = series_->size();
  // Blending needs the bracketing pair on the GPU together: never fewer than two.
  capacity_ = budget == 0 ? n : std::min(n, std::max<std::size_t>(budget / phaseBytes(), 2));
}

void PhaseTextureSet::update(vtkOpenGLRenderWindow* window, std::size_t first) {
  if (window != context_) {
    if (context_) release(context_);
    context_ = window;
    decideCapacity();
    slots_.resize(capacity_);
    slotPhase_.assign(capacity_, -1);
    const bool wanted =
        prefetch_ == Prefetch::Always ||
        (prefetch_ == Prefetch::Auto && PhasePrefetcher::transfersRunBesideTheCpu());
    if (capacity_ < size() && wanted && PhasePrefetcher::supported())
      prefetcher_ = std::make_unique<PhasePrefetcher>(phaseBytes(), kStagingBuffers);
  }
  if (prefetcher_) return streamRing(first);
  // Every phase resident, or a ring without pixel buffers: what is missing is uploaded now.
  for (std::size_t k = 0; k < capacity_; ++k) {
    const std::size_t phase = (first + k) % size();
    if (!resident(phase)) uploadInto(freeSlot(first), phase);
  }
}

void PhaseTextureSet::setPrefetch(Prefetch mode) {
  prefetch_ = mode;
  if (!context_) return;
  context_->MakeCurrent();
  release(context_);
}

std::size_t PhaseTextureSet::freeSlot(std::size_t first) const {
  const std::size_t n = size();
  std::size_t slot = 0;
  while (slotPhase_[slot] >= 0 &&
         (static_cast<std::size_t>(slotPhase_[slot]) + n - first) % n < capacity_)
    ++slot;
  return slot;
}

void PhaseTextureSet::streamRing(std::size_t first) {
  const std::size_t n = size();
  const std::size_t window = std::min(n, capacity_ + prefetcher_->bufferCount());
  const auto ahead = [&](std::size_t phase) { return (phase + n - first) % n; };
  // Copies the playback jumped away from.
  for (int phase : prefetcher_->phasesHeld())
    if (ahead(phase) >= window) prefetcher_->discard(phase);
  // What this frame samples (the phase shown and the next, the bracket) must be resident now.
  for (std::size_t k = 0; k < 2; ++k) {
    const std::size_t phase = (first + k) % n;
    if (resident(phase)) continue;
    if (prefetcher_->holds(static_cast<int>(phase)))
      commitInto(freeSlot(first), phase);
    else
      uploadInto(freeSlot(first), phase);
  }
  // The rest of the ring takes the copies that have finished, without waiting for the others.
  for (std::size_t k = 2; k < capacity_; ++k) {
    const std::size_t phase = (first + k) % n;
    if (!resident(phase) && prefetcher_->ready(static_cast<int>(phase)))
      commitInto(freeSlot(first), phase);
  }
  // Keep the pixel buffers copying the nearest phases not yet resident.
  for (std::size_t k = 2; k < window; ++k) {
    const std::size_t phase = (first + k) % n;
    if (resident(phase) || prefetcher_->holds(static_cast<int>(phase))) continue;
    if (!prefetcher_->stage(static_cast<int>(phase), series_->phase(phase).volume.data())) break;
  }
}

void PhaseTextureSet::uploadInto(std::size_t slot, std::size_t phase) {
  if (slotPhase_[slot] >= 0) phaseSlot_[slotPhase_[slot]] = -1;
  if (!slots_[slot]) slots_[slot] = vtkSmartPointer<vtkTextureObject>::New();
  const Volume& volume = series_->phase(phase).volume;
  RaycastVolumeTexture::upload(slots_[slot], context_, volume.geometry().dimensions, volume.data());
  slotPhase_[slot] = static_cast<int>(phase);
  phaseSlot_[phase] = static_cast<int>(slot);
  ++uploads_;
}

void PhaseTextureSet::commitInto(std::size_t slot, std::size_t phase) {
  if (slotPhase_[slot] >= 0) phaseSlot_[slotPhase_[slot]] = -1;
  if (!slots_[slot]) slots_[slot] = vtkSmartPointer<vtkTextureObject>::New();
  const auto& dimensions = series_->geometry().dimensions;
  if (!slots_[slot]->GetHandle())  // storage only; the voxels come from the pixel buffer
    RaycastVolumeTexture::upload(slots_[slot], context_, dimensions, nullptr);
  prefetcher_->commit(static_cast<int>(phase), slots_[slot], dimensions);
  slotPhase_[slot] = static_cast<int>(phase);
  phaseSlot_[phase] = static_cast<int>(slot);
  ++uploads_;
  ++prefetched_;
}

vtkTextureObject* PhaseTextureSet::texture(std::size_t phase) const {
  const int slot = phaseSlot_.at(phase);
  return slot < 0 ? nullptr : slots_[slot].Get();
}

std::size_t PhaseTextureSet::phaseBytes() const {
  return series_->geometry().voxelCount() * sizeof(int16_t);
}

std::size_t PhaseTextureSet::gpuBytes() const {
  return phaseBytes() *
         std::count_if(slotPhase_.begin(), slotPhase_.end(), [](int phase) { return phase >= 0; });
}

PhaseTextureSet::BlockFlags PhaseTextureSet::classify(const std::vector<int16_t>& low,
                                                      const std::vector<int16_t>& high,
                                                      const TransferFunction& tf,
                                                      double huMargin) const {
  std::vector<std::uint8_t> empty(low.size());
  std::size_t count = 0;
  for (std::size_t b = 0; b < low.size(); ++b) {
    empty[b] = tf.maxOpacity(low[b] - huMargin, high[b] + huMargin) == 0.0;
    count += empty[b];
  }
  BlockFlags flags{vtkSmartPointer<vtkTextureObject>::New(),
                   static_cast<double>(count) / static_cast<double>(low.size())};
  RaycastEmptySpace::uploadFlags(flags.texture, flagsContext_, blockCounts_, empty);
  return flags;
}

void PhaseTextureSet::updateEmptySpace(vtkOpenGLRenderWindow* window, const TransferFunction& tf,
                                       vtkMTimeType tfTime, double huMargin, std::size_t first,
                                       std::size_t second) {
  if (window != flagsContext_ || tfTime != classifiedTime_) {
    releaseFlags(flagsContext_);
    flagsContext_ = window;
    classifiedTime_ = tfTime;
  }
  const bool perPhase = skipGrid_ == SkipGrid::PerPhase;
  const std::pair<int, int> key = perPhase
                                      ? std::make_pair(static_cast<int>(std::min(first, second)),
                                                       static_cast<int>(std::max(first, second)))
                                      : std::make_pair(-1, -1);
  auto found = flags_.find(key);
  if (found == flags_.end()) {
    if (!perPhase) {
      found = flags_.emplace(key, classify(unionMin_, unionMax_, tf, huMargin)).first;
    } else {
      const EmptySpaceGrid& a = phaseGrids_[first];
      const EmptySpaceGrid& b = phaseGrids_[second];
      std::vector<int16_t> low(a.minimum()), high(a.maximum());
      for (std::size_t i = 0; i < low.size(); ++i) {
        low[i] = std::min(low[i], b.minimum()[i]);
        high[i] = std::max(high[i], b.maximum()[i]);
      }
      found = flags_.emplace(key, classify(low, high, tf, huMargin)).first;
    }
  }
  current_ = &found->second;
}

void PhaseTextureSet::releaseFlags(vtkWindow* window) {
  if (window)
    for (auto& entry : flags_) entry.second.texture->ReleaseGraphicsResources(window);
  flags_.clear();
  current_ = nullptr;
  flagsContext_ = nullptr;
}

void PhaseTextureSet::release(vtkWindow* window) {
  for (auto& texture : slots_)
    if (texture) texture->ReleaseGraphicsResources(window);
  if (prefetcher_) prefetcher_->release();
  prefetcher_.reset();
  slots_.clear();
  slotPhase_.clear();
  phaseSlot_.assign(phaseSlot_.size(), -1);
  context_ = nullptr;
  releaseFlags(window);
  classifiedTime_ = 0;
}

}  // namespace cardio
