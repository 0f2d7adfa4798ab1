#include "io/export/WorkspaceFile.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <optional>
#include <sstream>

namespace cardio {
namespace fs = std::filesystem;
namespace {

std::string reason() { return std::strerror(errno); }

bool readAll(const fs::path& file, std::string& text) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return false;
  std::stringstream s;
  s << in.rdbuf();
  text = s.str();
  return !in.bad();
}

// Closes the descriptor on every path out.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

void fsyncFolder(const fs::path& folder) {
  Descriptor dir{::open(folder.c_str(), O_RDONLY | O_DIRECTORY)};
  if (dir.fd >= 0) ::fsync(dir.fd);  // best effort: the rename itself already happened
}

// Writes `bytes` to a fresh temporary file next to `file`, fsyncs it and renames it over `file`.
// On failure removes the temporary file and throws, `file` untouched.
void writeAtomically(const fs::path& file, const std::string& bytes) {
  const fs::path temp =
      file.parent_path() / ("." + file.filename().string() + ".tmp-" + std::to_string(::getpid()));
  auto fail = [&](const std::string& step) {
    const std::string why = reason();
    ::unlink(temp.c_str());
    throw WorkspaceError(file, step + " " + temp.string() + ": " + why);
  };
  {
    Descriptor out{::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644)};
    if (out.fd < 0) fail("cannot create");
    std::size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::write(out.fd, bytes.data() + done, bytes.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) fail("cannot write");
      done += static_cast<std::size_t>(n);
    }
    if (::fsync(out.fd) != 0) fail("cannot fsync");
    const int fd = out.fd;
    out.fd = -1;
    if (::close(fd) != 0) fail("cannot close");
  }
  if (::rename(temp.c_str(), file.c_str()) != 0) fail("cannot rename over the workspace from");
  fsyncFolder(file.parent_path());
}

std::string utcStamp() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y%m%dT%H%M%SZ", &tm);
  return text;
}

// "other-study" or "unverified" when `old` is not known to be the study `next` was made for
// (the file must then not become next's backup), else nullptr. A `next` without an identity
// (written by a tool or an old build) claims no study.
const char* otherStudy(const Workspace& old, const Workspace& next) {
  if (!next.identity) return nullptr;
  if (!old.identity) return "unverified";
  return next.identity->differenceFrom(*old.identity) ? "other-study" : nullptr;
}

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace

WorkspaceError::WorkspaceError(const fs::path& file, const std::string& problem,
                               const std::string& field)
    : std::runtime_error("workspace " + file.string() + ": " + problem), file(file), field(field) {}

Workspace WorkspaceFile::load(const fs::path& file) {
  std::error_code ec;
  if (!fs::exists(file, ec)) throw WorkspaceError(file, "does not exist");
  std::string text;
  if (!readAll(file, text)) throw WorkspaceError(file, "cannot be read: " + reason());
  try {
    return Workspace::fromJson(text);
  } catch (const WorkspaceFieldError& e) {
    throw WorkspaceError(file, e.what(), e.field);
  }
}

void WorkspaceFile::save(const fs::path& file, const Workspace& workspace) {
  std::string bytes;
  try {
    bytes = workspace.toJson();
  } catch (const WorkspaceFieldError& e) {
    throw WorkspaceError(file, std::string("not saved: ") + e.what(), e.field);
  }
  std::error_code ec;
  if (!file.parent_path().empty()) fs::create_directories(file.parent_path(), ec);
  if (ec) throw WorkspaceError(file, "cannot create its folder: " + ec.message());
  std::string old;
  if (fs::exists(file, ec)) {
    if (!readAll(file, old)) throw WorkspaceError(file, "cannot read the old file: " + reason());
    if (old == bytes) return;
    std::optional<Workspace> previous;
    try {
      previous = Workspace::fromJson(old);
    } catch (const WorkspaceFieldError&) {
    }
    if (!previous)
      setAside(file);
    else if (const char* tag = otherStudy(*previous, workspace))
      moveAside(file, tag);  // never the backup of another study's workspace
    else
      writeAtomically(backupPath(file), old);
  }
  writeAtomically(file, bytes);
}

fs::path WorkspaceFile::backupPath(const fs::path& file) {
  return file.parent_path() / (file.filename().string() + ".bak");
}

fs::path WorkspaceFile::setAside(const fs::path& file) {
  const fs::path aside = asidePath(file, "broken");
  std::error_code ec;
  fs::copy_file(file, aside, ec);
  if (ec)
    throw WorkspaceError(
        file, "cannot copy the broken file aside to " + aside.string() + ": " + ec.message());
  return aside;
}

fs::path WorkspaceFile::moveAside(const fs::path& file, const std::string& tag) {
  const fs::path aside = asidePath(file, tag);
  std::error_code ec;
  fs::rename(file, aside, ec);
  if (ec)
    throw WorkspaceError(file, "cannot move it aside to " + aside.string() + ": " + ec.message());
  const fs::path bak = backupPath(file);
  if (fs::exists(bak, ec)) {
    fs::rename(bak, backupPath(aside), ec);
    if (ec)
      throw WorkspaceError(file, "moved aside to " + aside.string() + ", but its backup " +
                                     bak.string() + " could not follow: " + ec.message());
  }
  fsyncFolder(file.parent_path());
  return aside;
}

fs::path WorkspaceFile::asidePath(const fs::path& file, const std::string& tag) {
  const std::string base = file.filename().string() + "." + tag + "-" + utcStamp();
  fs::path aside = file.parent_path() / base;
  for (int n = 2; fs::exists(aside) || fs::exists(backupPath(aside)); ++n)
    aside = file.parent_path() / (base + "-" + std::to_string(n));
  return aside;
}

std::string WorkspaceFile::studyKey(const std::string& study) {
  std::string safe;
  for (char c : study) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '.' || c == '-' || c == '_';
    safe += keep ? c : '_';
  }
  const std::size_t first = safe.find_first_not_of("._-");
  safe = first == std::string::npos ? "study" : safe.substr(first);
  if (safe.size() > 48) safe = safe.substr(safe.size() - 48);
  char hash[16];
  std::snprintf(hash, sizeof hash, "%012llx",
                static_cast<unsigned long long>(fnv1a(study) & 0xffffffffffffull));
  return safe + "-" + hash;
}

fs::path WorkspaceFile::defaultPath(const std::string& study) {
  const char* state = std::getenv("XDG_STATE_HOME");
  fs::path root;
  if (state && *state && fs::path(state).is_absolute()) {
    root = state;
  } else {
    const char* home = std::getenv("HOME");
    if (!home || !*home)
      throw WorkspaceError("$XDG_STATE_HOME/cardio4d/workspaces",
                           "neither XDG_STATE_HOME nor HOME is set");
    root = fs::path(home) / ".local" / "state";
  }
  return root / "cardio4d" / "workspaces" / (studyKey(study) + ".json");
}

}  // namespace cardio
