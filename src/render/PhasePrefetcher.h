#pragma once
// Fills the streaming ring ahead of time (PhaseTextureSet, Ring residency): a phase that will be
// shown soon is staged into a pixel-unpack buffer by a worker thread copying its int16 voxels
// into the buffer's persistent mapping, while the GL thread keeps drawing; a later frame moves it
// into a ring texture with glTexSubImage3D from the buffer, a transfer the driver runs without
// the CPU (DMA on a discrete GPU). So the frame that shows the phase finds it resident, and the
// frame that starts its upload pays neither for the CPU copy nor for a synchronous transfer.
//
// The buffers are allocated and mapped once (glBufferStorage, persistent and coherent: no
// allocation, map or unmap per phase); a fence after each transfer keeps the worker from
// overwriting a buffer the GPU still reads. Needs GL 4.4 or GL_ARB_buffer_storage (supported()).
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
struct __GLsync;

namespace cardio {

class PhasePrefetcher {
 public:
  // `buffers` pixel buffers of `phaseBytes` each (allocated at the first stage()).
  PhasePrefetcher(std::size_t phaseBytes, std::size_t buffers);
  // Waits for copies in flight (call release() while the context is alive to free the buffers).
  ~PhasePrefetcher();
  PhasePrefetcher(const PhasePrefetcher&) = delete;
  PhasePrefetcher& operator=(const PhasePrefetcher&) = delete;

  // Whether the current context has persistent buffer mappings.
  static bool supported();
  // Whether the current context's textures live in GPU memory, so that a transfer from a pixel
  // buffer runs beside the CPU. False for the CPU rasterisers (llvmpipe, softpipe, swrast, SWR):
  // their textures are host memory and a pixel buffer only adds a copy.
  static bool transfersRunBesideTheCpu();

  // Starts copying `phase` (`voxels`, phaseBytes of them) into a free buffer; false when every
  // buffer is taken or still read by a transfer. Throws std::runtime_error when the GL refuses
  // the buffer.
  bool stage(int phase, const void* voxels);
  // Whether a buffer holds `phase`, copied or still copying.
  bool holds(int phase) const;
  // Whether the copy of `phase` into its buffer has finished (never blocks).
  bool ready(int phase) const;
  // Phases held (copied or copying).
  std::vector<int> phasesHeld() const;
  // Moves `phase` into `texture` (a 3D texture of dimensions `n`, allocated, GL_RED / GL_SHORT),
  // waiting for its copy first; the buffer is free again once the GPU has read it. Throws
  // std::logic_error when no buffer holds the phase.
  void commit(int phase, vtkTextureObject* texture, const std::array<int, 3>& n);
  // Frees the buffer holding `phase` (waiting for its copy) without uploading it.
  void discard(int phase);
  // Deletes the buffers (the context current); nothing is held afterwards.
  void release();

  std::size_t bufferCount() const { return buffers_.size(); }

 private:
  struct Buffer {
    unsigned handle = 0;
    void* mapped = nullptr;    // the persistent mapping
    int phase = -1;            // -1: holds nothing
    bool copied = false;       // guarded by mutex_
    __GLsync* read = nullptr;  // fence after the last transfer from this buffer
  };
  struct Copy {
    std::size_t buffer;
    const void* source;
  };

  int find(int phase) const;
  // A buffer that holds nothing and that no transfer still reads, or -1.
  int freeBuffer();
  void allocate(Buffer& b);
  void waitCopied(std::size_t buffer);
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
