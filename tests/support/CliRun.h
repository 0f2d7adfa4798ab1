#pragma once
// Runs this build's cardio4d binary with (shell-quoted) arguments, stdout and stderr captured in
// files of `dir`: what the command-line tests assert on.
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "support/TempDir.h"

namespace cardio {

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct CliRun {
  int status;  // the exit status; -1 when the command did not exit normally
  std::string out, err;
};

// `prefix`: shell words before the command (e.g. "cd DIR &&").
inline CliRun runCardio4d(const std::string& prefix, const std::string& arguments,
                          const TempDir& dir) {
  const std::string out = dir.file("stdout.txt"), err = dir.file("stderr.txt");
  // The test's own XDG state folder: `view` keeps its workspaces there, not in the user's.
  const std::string command = prefix + " XDG_STATE_HOME='" + dir.file("state") + "' '" +
                              CARDIO4D_BINARY + "' " + arguments + " > '" + out + "' 2> '" + err +
                              "'";
  const int raw = std::system(command.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

inline CliRun cardio4d(const std::string& arguments, const TempDir& dir) {
  return runCardio4d("", arguments, dir);
}

// The same with `dir` as the working folder (for what the program writes there by default).
inline CliRun cardio4dIn(const TempDir& dir, const std::string& arguments) {
  return runCardio4d("cd '" + dir.path().string() + "' &&", arguments, dir);
}

}  // namespace cardio
