#include "render/PhasePrefetcher.h"

#include <vtkTextureObject.h>
#include <vtk_glew.h>

#include <cstring>
#include <stdexcept>
#include <string>

namespace cardio {

PhasePrefetcher::PhasePrefetcher(std::size_t phaseBytes, std::size_t buffers)
    : phaseBytes_(phaseBytes), buffers_(buffers), worker_([this] { work(); }) {}

PhasePrefetcher::~PhasePrefetcher() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  worker_.join();
}

bool PhasePrefetcher::supported() {
  return glewIsSupported("GL_VERSION_4_4") || glewIsSupported("GL_ARB_buffer_storage");
}

bool PhasePrefetcher::transfersRunBesideTheCpu() {
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  if (!renderer) return false;
  const std::string name(renderer);
  for (const char* cpu : {"llvmpipe", "softpipe", "swrast", "SWR", "Software Rasterizer"})
    if (name.find(cpu) != std::string::npos) return false;
  return true;
}

void PhasePrefetcher::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return stopping_ || !copies_.empty(); });
    // Finish what was queued even when stopping: the buffers' memory is still mapped.
    if (copies_.empty()) return;
    const Copy copy = copies_.front();
    copies_.pop_front();
    void* target = buffers_[copy.buffer].mapped;
    lock.unlock();
    std::memcpy(target, copy.source, phaseBytes_);
    lock.lock();
    buffers_[copy.buffer].copied = true;
    changed_.notify_all();
  }
}

int PhasePrefetcher::find(int phase) const {
  for (std::size_t i = 0; i < buffers_.size(); ++i)
    if (buffers_[i].phase == phase) return static_cast<int>(i);
  return -1;
}

bool PhasePrefetcher::holds(int phase) const { return phase >= 0 && find(phase) >= 0; }

bool PhasePrefetcher::ready(int phase) const {
  const int i = phase >= 0 ? find(phase) : -1;
  if (i < 0) return false;
  std::lock_guard<std::mutex> lock(mutex_);
  return buffers_[i].copied;
}

std::vector<int> PhasePrefetcher::phasesHeld() const {
  std::vector<int> phases;
  for (const Buffer& b : buffers_)
    if (b.phase >= 0) phases.push_back(b.phase);
  return phases;
}

int PhasePrefetcher::freeBuffer() {
  for (std::size_t i = 0; i < buffers_.size(); ++i) {
    Buffer& b = buffers_[i];
    if (b.phase >= 0) continue;
    if (b.read) {
      // Never wait here: a buffer the GPU still reads is simply not free yet.
      if (glClientWaitSync(b.read, 0, 0) == GL_TIMEOUT_EXPIRED) continue;
      glDeleteSync(b.read);
      b.read = nullptr;
    }
    return static_cast<int>(i);
  }
  return -1;
}

void PhasePrefetcher::allocate(Buffer& b) {
  const GLbitfield flags = GL_MAP_WRITE_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
  glGenBuffers(1, &b.handle);
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, b.handle);
  glBufferStorage(GL_PIXEL_UNPACK_BUFFER, static_cast<GLsizeiptr>(phaseBytes_), nullptr, flags);
  b.mapped =
      glMapBufferRange(GL_PIXEL_UNPACK_BUFFER, 0, static_cast<GLsizeiptr>(phaseBytes_), flags);
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  if (!b.mapped) {
    glDeleteBuffers(1, &b.handle);
    b.handle = 0;
    throw std::runtime_error("HWRC: the GL refused a persistently mapped " +
                             std::to_string(phaseBytes_) + "-byte pixel buffer for streaming");
  }
}

bool PhasePrefetcher::stage(int phase, const void* voxels) {
  const int free = freeBuffer();
  if (free < 0) return false;
  Buffer& b = buffers_[free];
  if (!b.handle) allocate(b);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    b.phase = phase;
    b.copied = false;
    copies_.push_back({static_cast<std::size_t>(free), voxels});
  }
  changed_.notify_all();
  return true;
}

void PhasePrefetcher::waitCopied(std::size_t buffer) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return buffers_[buffer].copied; });
}

void PhasePrefetcher::commit(int phase, vtkTextureObject* texture, const std::array<int, 3>& n) {
  const int i = phase >= 0 ? find(phase) : -1;
  if (i < 0) throw std::logic_error("HWRC: phase " + std::to_string(phase) + " was never staged");
  waitCopied(i);
  Buffer& b = buffers_[i];
  texture->Activate();
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, b.handle);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  // With an unpack buffer bound, the data argument is an offset into it. The mapping is
  // coherent, so the worker's finished copy is what this transfer reads.
  glTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 0, n[0], n[1], n[2], GL_RED, GL_SHORT, nullptr);
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  texture->Deactivate();
  b.read = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
  b.phase = -1;
}

void PhasePrefetcher::discard(int phase) {
  const int i = phase >= 0 ? find(phase) : -1;
  if (i < 0) return;
  waitCopied(i);
  buffers_[i].phase = -1;
}

void PhasePrefetcher::release() {
  for (Buffer& b : buffers_) {
    if (b.phase >= 0) discard(b.phase);
    if (b.read) glDeleteSync(b.read);
    b.read = nullptr;
    if (!b.handle) continue;
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, b.handle);
    glUnmapBuffer(GL_PIXEL_UNPACK_BUFFER);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    glDeleteBuffers(1, &b.handle);
    b.handle = 0;
    b.mapped = nullptr;
  }
}

}  // namespace cardio
