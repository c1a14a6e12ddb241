#include "process.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

extern char** environ;

namespace radreg::cli {
namespace {
std::atomic<int> g_child{0};
}  // namespace

std::string ProcessResult::describe() const {
  if (!started) return "could not start: " + error;
  if (signal != 0) return "killed by signal " + std::to_string(signal);
  return "exit " + std::to_string(exit_code);
}

int currentChild() { return g_child.load(); }

ProcessResult runProcess(const std::vector<std::string>& argv) {
  ProcessResult res;
  if (argv.empty() || argv[0].empty()) {
    res.error = "no program given";
    return res;
  }
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  // posix_spawnp: PATH look-up like execvp, no shell in between.
  const int rc = posix_spawnp(&pid, args[0], nullptr, nullptr, args.data(), environ);
  if (rc != 0) {
    res.error = "'" + argv[0] + "': " + std::strerror(rc);
    return res;
  }
  res.started = true;
  g_child.store(pid);
  int status = 0;
  pid_t w;
  do {
    w = waitpid(pid, &status, 0);
  } while (w < 0 && errno == EINTR);
  g_child.store(0);
  if (w < 0) {
    res.error = std::string("waitpid: ") + std::strerror(errno);
    return res;
  }
  if (WIFEXITED(status)) res.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) res.signal = WTERMSIG(status);
  return res;
}

}  // namespace radreg::cli
