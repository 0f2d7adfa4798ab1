#pragma once
// Saves a workspace whenever it changes, on its own thread so that the window never waits for
// the disk: offer() the current workspace every frame; one that differs from the last offered
// is saved (WorkspaceFile::save, atomic) at most once per `interval`, the newest one winning,
// so nothing that was on screen more than interval + one save ago is lost. The destructor saves
// what is still pending. A failed save is reported on stderr (each distinct reason once) and
// retried with the next change.
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "core/workspace/Workspace.h"

namespace cardio {

class WorkspaceAutosave {
 public:
  using Clock = std::chrono::steady_clock;
  explicit WorkspaceAutosave(std::filesystem::path file,
                             Clock::duration interval = std::chrono::milliseconds(500));
  ~WorkspaceAutosave();
  WorkspaceAutosave(const WorkspaceAutosave&) = delete;
  WorkspaceAutosave& operator=(const WorkspaceAutosave&) = delete;

  // Counts as a change only when it differs from the last one offered (or given to
  // markSaved); the first offer is always a change.
  void offer(const Workspace& workspace);
  // What is on disk already (a restored workspace): not saved again until it changes.
  void markSaved(const Workspace& workspace);
  // Saves what is pending now (not waiting for the interval) and blocks until it is saved or
  // its save failed.
  void flush();

  const std::filesystem::path& file() const { return file_; }
  std::size_t saves() const;      // successful saves so far
  std::string lastError() const;  // "" when the last save succeeded

 private:
  void run();

  const std::filesystem::path file_;
  const Clock::duration interval_;
  std::optional<Workspace> lastOffered_;  // the caller's thread only
  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::optional<Workspace> pending_;
  bool saving_ = false, stop_ = false, urgent_ = false;  // urgent_: flush() is waiting
  std::size_t saves_ = 0;
  std::string lastError_, reported_;
  std::thread thread_;
};

}  // namespace cardio
