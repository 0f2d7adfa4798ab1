#pragma once
// Fills the streaming ring ahead of time (PhaseTextureSet, Ring residency): a phase that will be
// shown soon is staged into a pixel-unpack buffer object by a worker thread copying its int16
// voxels into the mapped buffer, while the GL thread keeps drawing; a later frame moves it into a
// ring texture with glTexSubImage3D from the buffer, a copy the driver runs without the CPU
// (DMA on a discrete GPU). So the frame that shows the phase finds it resident, and the frame
// that starts its upload pays for neither the CPU copy nor a synchronous transfer.
//
// Every method except the destructor is called on the GL thread with the buffers' context
// current.
#include <array>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <thread>
#include <vector>

class vtkTextureObject;

namespace cardio {

class PhasePrefetcher {
 public:
  // `buffers` pixel buffers of `phaseBytes` each (allocated at the first stage()).
  PhasePrefetcher(std::size_t phaseBytes, std::size_t buffers);
  // Waits for copies in flight (the buffers stay mapped: call release() while the context is
  // alive to free them).
  ~PhasePrefetcher();
  PhasePrefetcher(const PhasePrefetcher&) = delete;
  PhasePrefetcher& operator=(const PhasePrefetcher&) = delete;

  // Starts copying `phase` (`voxels`, phaseBytes of them) into a free buffer; false when every
  // buffer is taken. Throws std::runtime_error when the GL refuses the buffer.
  bool stage(int phase, const void* voxels);
  // Whether a buffer holds `phase`, copied or still copying.
  bool holds(int phase) const;
  // Whether the copy of `phase` into its buffer has finished (never blocks).
  bool ready(int phase) const;
  // Phases held (copied or copying).
  std::vector<int> phasesHeld() const;
  // Moves `phase` into `texture` (a 3D texture of dimensions `n`, allocated, GL_RED / GL_SHORT),
  // waiting for its copy first, and frees the buffer. Throws std::logic_error when no buffer
  // holds the phase.
  void commit(int phase, vtkTextureObject* texture, const std::array<int, 3>& n);
  // Frees the buffer holding `phase` (waiting for its copy) without uploading it.
  void discard(int phase);
  // Deletes the buffers (the context current); nothing is held afterwards.
  void release();

  std::size_t bufferCount() const { return buffers_.size(); }
  std::size_t bytesPerBuffer() const { return phaseBytes_; }

 private:
  struct Buffer {
    unsigned handle = 0;
    int phase = -1;          // -1: free
    void* mapped = nullptr;  // while mapped (copy pending or done, not yet committed)
    bool copied = false;     // guarded by mutex_
  };
  struct Copy {
    std::size_t buffer;
    const void* source;
  };

  int find(int phase) const;
  void waitCopied(std::size_t buffer);
  void unmap(Buffer& b);
  void work();

  const std::size_t phaseBytes_;
  std::vector<Buffer> buffers_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Copy> copies_;
  bool stopping_ = false;
  std::thread worker_;
};

}  // namespace cardio
