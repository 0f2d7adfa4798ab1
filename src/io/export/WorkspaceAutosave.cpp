#include "io/export/WorkspaceAutosave.h"

#include <iostream>

#include "io/export/WorkspaceFile.h"

namespace cardio {

WorkspaceAutosave::WorkspaceAutosave(std::filesystem::path file, Clock::duration interval)
    : file_(std::move(file)), interval_(interval), thread_([this] { run(); }) {}

WorkspaceAutosave::~WorkspaceAutosave() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void WorkspaceAutosave::offer(const Workspace& workspace) {
  if (lastOffered_ && *lastOffered_ == workspace) return;
  lastOffered_ = workspace;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_ = workspace;
  }
  wake_.notify_all();
}

void WorkspaceAutosave::markSaved(const Workspace& workspace) { lastOffered_ = workspace; }

void WorkspaceAutosave::flush() {
  std::unique_lock<std::mutex> lock(mutex_);
  urgent_ = true;
  wake_.notify_all();
  idle_.wait(lock, [this] { return !pending_ && !saving_; });
  urgent_ = false;
}

std::size_t WorkspaceAutosave::saves() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return saves_;
}

std::string WorkspaceAutosave::lastError() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return lastError_;
}

void WorkspaceAutosave::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  Clock::time_point lastSave = Clock::now() - interval_;
  for (;;) {
    wake_.wait(lock, [this] { return pending_ || stop_; });
    if (!pending_) break;  // stopping with nothing left
    // At most one save per interval; stopping or flushing saves at once.
    wake_.wait_until(lock, lastSave + interval_, [this] { return stop_ || urgent_; });
    Workspace workspace = std::move(*pending_);
    pending_.reset();
    saving_ = true;
    lock.unlock();
    std::string error;
    try {
      WorkspaceFile::save(file_, workspace);
    } catch (const std::exception& e) {
      error = e.what();
    }
    lock.lock();
    lastSave = Clock::now();
    saving_ = false;
    lastError_ = error;
    if (error.empty()) {
      ++saves_;
    } else if (error != reported_) {
      std::cerr << "workspace: not saved: " << error << "\n";
      reported_ = error;
    }
    idle_.notify_all();
  }
  idle_.notify_all();
}

}  // namespace cardio
