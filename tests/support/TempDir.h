#pragma once
// A fresh folder under the system temp directory for one test, removed with everything in it
// when the test ends. Named by process and a counter, so parallel ctest processes never share.
#include <unistd.h>

#include <filesystem>
#include <string>

namespace cardio {

class TempDir {
 public:
  explicit TempDir(const std::string& tag = "test") {
    static int counter = 0;
    path_ =
        std::filesystem::temp_directory_path() /
        ("cardio4d_" + tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace cardio
