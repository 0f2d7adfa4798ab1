#pragma once
// Bounded lock-free single-producer single-consumer ring: the acquisition thread pushes, the
// gating thread pops, neither ever blocks the other. Head and tail count up without wrapping
// (64 bits outlast any run); a slot is index & mask. Each side writes only its own counter and
// reads the other's with acquire ordering, so a popped slot is always fully written.
#include <atomic>
#include <cstddef>
#include <vector>

namespace cardio {

template <typename T>
class SampleQueue {
 public:
  // Capacity rounded up to a power of two, at least 2.
  explicit SampleQueue(std::size_t capacity) {
    std::size_t size = 2;
    while (size < capacity) size *= 2;
    slots_.resize(size);
    mask_ = size - 1;
  }
  SampleQueue(const SampleQueue&) = delete;
  SampleQueue& operator=(const SampleQueue&) = delete;

  std::size_t capacity() const { return slots_.size(); }

  // Producer only. False (nothing stored) when the queue is full.
  bool push(const T& value) {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) == slots_.size()) return false;
    slots_[head & mask_] = value;
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  // Consumer only. False when the queue is empty.
  bool pop(T& value) {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_.load(std::memory_order_acquire)) return false;
    value = slots_[tail & mask_];
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  // Either side; exact only when the other side is idle.
  std::size_t size() const {
    return head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire);
  }

 private:
  std::vector<T> slots_;
  std::size_t mask_ = 1;
  alignas(64) std::atomic<std::size_t> head_{0};  // next slot to write
  alignas(64) std::atomic<std::size_t> tail_{0};  // next slot to read
};

}  // namespace cardio
