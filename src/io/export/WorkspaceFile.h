#pragma once
// A study's workspace on disk (JSON, core/workspace/Workspace), written so that it is never lost:
//   save  atomic: the JSON goes to a temporary file in the same folder, is fsync'ed and renamed
//         over the workspace (then the folder is fsync'ed), so a reader or a crash sees the old
//         file or the new one, never a part. The file it replaces is kept as NAME.bak when it is
//         a good workspace; when it is broken (does not load) it is copied aside to
//         NAME.broken-<UTC time, YYYYMMDDTHHMMSSZ> first and NAME.bak is left as it was.
//         An unchanged workspace (the same bytes) is not written again. A good file that is not
//         known to be the same study's (core/workspace/StudyIdentity: another identity, or none
//         while the new workspace has one) never becomes its backup: it is moved aside to
//         NAME.other-study-<UTC> or NAME.unverified-<UTC> (its NAME.bak with it), never merged.
//   load  refuses a broken file with a WorkspaceError naming the file and what is wrong
//         (truncated JSON, a wrong type naming the field, an unknown version, a NaN) and never
//         changes it; the caller starts from defaults, and its first save sets the file aside.
// The default place of a study's workspace is $XDG_STATE_HOME/cardio4d/workspaces/<key>.json
// (~/.local/state when XDG_STATE_HOME is unset, empty or relative, per the XDG spec).
#include <filesystem>
#include <stdexcept>
#include <string>

#include "core/workspace/Workspace.h"

namespace cardio {

struct WorkspaceError : std::runtime_error {
  // what(): "workspace FILE: PROBLEM".
  WorkspaceError(const std::filesystem::path& file, const std::string& problem,
                 const std::string& field = "");
  std::filesystem::path file;
  std::string field;  // the wrong field's JSON path, "" when the problem is not one field
};

class WorkspaceFile {
 public:
  // Throws WorkspaceError when the file does not exist, cannot be read or is not a valid
  // workspace.
  static Workspace load(const std::filesystem::path& file);
  // Creates the folder when missing. Throws WorkspaceError naming the file and the failing
  // step (with the system's reason); the file is then as it was.
  static void save(const std::filesystem::path& file, const Workspace& workspace);

  static std::filesystem::path backupPath(const std::filesystem::path& file);  // NAME.bak
  // Copies `file` to NAME.broken-<UTC time> (with -2, -3, ... when taken) and returns that path;
  // throws WorkspaceError when it cannot.
  static std::filesystem::path setAside(const std::filesystem::path& file);
  // Renames `file` to NAME.<tag>-<UTC time> (-2, ... when taken), and NAME.bak to that name's
  // .bak when there is one, and returns the new path; throws WorkspaceError when it cannot.
  // For a workspace of another study ("other-study") or of none known ("unverified").
  static std::filesystem::path moveAside(const std::filesystem::path& file, const std::string& tag);

  // The study's name made safe for a file name (letters, digits, '.', '-', '_' kept, anything
  // else '_', at most its last 48 characters) and a 12-hex-digit FNV-1a hash of the whole
  // name, so that two studies never share a key: "phantom_hr_72-3fa2...". `study` is the
  // input's absolute path or the phantom spec.
  static std::string studyKey(const std::string& study);
  // Throws WorkspaceError when neither XDG_STATE_HOME (absolute) nor HOME is set.
  static std::filesystem::path defaultPath(const std::string& study);

 private:
  static std::filesystem::path asidePath(const std::filesystem::path& file, const std::string& tag);
};

}  // namespace cardio
