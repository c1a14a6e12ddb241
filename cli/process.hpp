// Child processes of the tool (the figure scripts), started from an argument vector: no text
// from a user or a file ever reaches a shell, so a path may hold quotes, spaces, `$`, backticks
// or newlines.
#pragma once

#include <string>
#include <vector>

namespace radreg::cli {

/// How a child ended.
struct ProcessResult {
  bool started = false;  ///< false: it could not be started (`error` says why).
  int exit_code = -1;    ///< Its exit status when it exited, else -1.
  int signal = 0;        ///< The signal that ended it, else 0.
  std::string error;
  bool ok() const { return started && exit_code == 0; }
  /// "exit 3", "killed by signal 9" or "could not start: ...".
  std::string describe() const;
};

/// Runs argv[0] (looked up on PATH when it has no '/') with `argv` and waits for it. The child
/// inherits stdin, stdout and stderr; while it runs, `currentChild()` gives its pid.
ProcessResult runProcess(const std::vector<std::string>& argv);

/// The pid of the child `runProcess` is waiting for, or 0: a signal handler waits for it before
/// it removes the files that child may be writing.
int currentChild();

}  // namespace radreg::cli
