// Runs the radreg tool from an argument vector (no shell: paths may hold any character), with
// its stdout and stderr captured together and a wall-clock limit.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <vector>

extern char** environ;

namespace radreg::test {

struct ToolResult {
  int status = -1;  ///< Exit code; -1 if it did not exit (killed, or not started).
  int signal = 0;   ///< The signal that ended it.
  bool timed_out = false;
  double seconds = 0.0;
  long max_rss_kb = 0;  ///< Its peak resident memory (getrusage's ru_maxrss).
  std::string out;      ///< stdout and stderr, interleaved.
};

/// Runs `argv` (argv[0] a path) and waits at most `limit_s`, then kills it. `stdout_path`
/// (optional) sends stdout to that file instead, e.g. /dev/full. `on_started` is called with the
/// child's pid once it runs (to send it a signal).
template <typename OnStarted = void (*)(pid_t)>
ToolResult runArgv(
    const std::vector<std::string>& argv, double limit_s = 60.0,
    const std::string& stdout_path = "", OnStarted on_started = [](pid_t) {}) {
  ToolResult r;
  int fds[2];
  if (pipe(fds) != 0) return r;
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  if (stdout_path.empty())
    posix_spawn_file_actions_adddup2(&fa, fds[1], 1);
  else
    posix_spawn_file_actions_addopen(&fa, 1, stdout_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
  posix_spawn_file_actions_adddup2(&fa, fds[1], 2);
  posix_spawn_file_actions_addclose(&fa, fds[0]);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = posix_spawn(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  close(fds[1]);
  if (rc != 0) {
    close(fds[0]);
    r.out = "could not start " + argv[0];
    return r;
  }
  on_started(pid);
  char buf[4096];
  for (;;) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (elapsed > limit_s) {
      r.timed_out = true;
      kill(pid, SIGKILL);
      break;
    }
    pollfd p{fds[0], POLLIN, 0};
    if (poll(&p, 1, 100) > 0) {
      const ssize_t n = read(fds[0], buf, sizeof buf);
      if (n <= 0) break;
      r.out.append(buf, static_cast<std::size_t>(n));
    }
  }
  close(fds[0]);
  int st = 0;
  rusage usage{};
  wait4(pid, &st, 0, &usage);
  r.max_rss_kb = usage.ru_maxrss;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (WIFEXITED(st)) r.status = WEXITSTATUS(st);
  if (WIFSIGNALED(st)) r.signal = WTERMSIG(st);
  return r;
}

}  // namespace radreg::test
