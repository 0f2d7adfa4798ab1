#include "ecg/EcgSource.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace cardio {

const char* toString(EcgSourceState state) {
  switch (state) {
    case EcgSourceState::Idle:
      return "idle";
    case EcgSourceState::Running:
      return "running";
    case EcgSourceState::Stalled:
      return "stalled";
    case EcgSourceState::Disconnected:
      return "disconnected";
    case EcgSourceState::Finished:
      return "finished";
    case EcgSourceState::Failed:
      return "failed";
  }
  return "unknown";
}

double EcgSource::nowS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

EcgSource::EcgSource(std::string name, std::size_t queueCapacity)
    : name_(std::move(name)), queue_(queueCapacity) {}

EcgSource::~EcgSource() = default;

void EcgSource::start() {
  if (thread_.joinable() || state() != EcgSourceState::Idle)
    throw std::logic_error(name_ + ": already started");
  thread_ = std::thread([this] {
    try {
      acquire();
    } catch (const std::exception& e) {
      report(EcgSourceState::Failed, e.what());
    }
    finished_ = true;
  });
}

void EcgSource::stop() {
  {
    std::lock_guard<std::mutex> lock(pauseMutex_);
    stopRequested_ = true;
  }
  pauseWake_.notify_all();
  if (!thread_.joinable()) return;
  while (!finished_) {
    interrupt();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  thread_.join();
}

std::string EcgSource::lastError() const {
  std::lock_guard<std::mutex> lock(errorMutex_);
  return lastError_;
}

double EcgSource::delayS() const {
  const std::uint64_t n = delayCount_.load();
  return n == 0 ? std::nan("") : delayS_.load();
}

EcgSourceStats EcgSource::stats() const {
  return {samples_.load(), triggers_.load(), overflowed_.load(),
          lost_.load(),    badBytes_.load(), reconnects_.load()};
}

double EcgSource::stallAfterS() const {
  const double rate = sampleRateHz();
  return rate > 0 ? std::max(0.25, 25 / rate) : 0.25;
}

void EcgSource::pause(double seconds) {
  std::unique_lock<std::mutex> lock(pauseMutex_);
  pauseWake_.wait_for(lock, std::chrono::duration<double>(std::max(0.0, seconds)),
                      [this] { return stopRequested_.load(); });
}

void EcgSource::setState(EcgSourceState state) {
  if (state == EcgSourceState::Disconnected) disconnectedSinceRunning_ = true;
  state_.store(state);
}

void EcgSource::opened(double nowS) {
  lastArrivalS_.store(nowS);
  if (state() == EcgSourceState::Disconnected) setState(EcgSourceState::Stalled);
}

void EcgSource::report(EcgSourceState state, const std::string& message) {
  {
    std::lock_guard<std::mutex> lock(errorMutex_);
    lastError_ = name_ + ": " + message;
  }
  setState(state);
}

void EcgSource::markArrival(double nowS) {
  lastArrivalS_.store(nowS);
  state_.store(EcgSourceState::Running);
  if (disconnectedSinceRunning_) {
    ++reconnects_;
    disconnectedSinceRunning_ = false;
  }
}

void EcgSource::keepOrder(EcgReading& reading) {
  if (reading.kind != EcgReading::Kind::Sample) return;
  reading.timeS = std::max(reading.timeS, lastSampleS_);
  lastSampleS_ = reading.timeS;
}

void EcgSource::deliver(EcgReading reading, double nowS) {
  keepOrder(reading);
  if (!queue_.push(reading)) {
    ++overflowed_;
  } else {
    ++(reading.kind == EcgReading::Kind::Sample ? samples_ : triggers_);
  }
  markArrival(nowS);
}

bool EcgSource::deliverWaiting(EcgReading reading, double nowS) {
  keepOrder(reading);
  while (!queue_.push(reading)) {
    if (stopRequested()) return false;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  ++(reading.kind == EcgReading::Kind::Sample ? samples_ : triggers_);
  markArrival(nowS);
  return true;
}

void EcgSource::checkStall(double nowS) {
  const EcgSourceState s = state();
  if ((s == EcgSourceState::Running || s == EcgSourceState::Idle) &&
      nowS - lastArrivalS_.load() > stallAfterS())
    setState(EcgSourceState::Stalled);
}

void EcgSource::noteDelay(double seconds) {
  // Only the acquisition thread writes, so load-then-store is safe.
  const std::uint64_t n = std::min<std::uint64_t>(delayCount_.load() + 1, 256);
  const double mean = delayS_.load();
  delayS_.store(mean + (seconds - mean) / n);
  ++delayCount_;
}

}  // namespace cardio
