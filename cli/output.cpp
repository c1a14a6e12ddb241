#include "output.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <memory>
#include <mutex>

#include "process.hpp"
#include "radreg/engine/error.hpp"

namespace radreg::cli {
namespace fs = std::filesystem;
namespace {

// What a signal handler removes: files to unlink, then a folder to rmdir. A handler may run on
// any thread (oneTBB's workers too) at any time, so it reads an immutable snapshot through an
// atomic pointer; snapshots are kept alive for the life of the process (there are a few).
struct Cleanup {
  std::vector<std::string> files;
  std::string folder;
};
std::atomic<const Cleanup*> g_cleanup{nullptr};
std::mutex g_cleanup_mu;
std::vector<std::unique_ptr<Cleanup>>& cleanupStore() {
  static std::vector<std::unique_ptr<Cleanup>> store;
  return store;
}

void publishCleanup(Cleanup c) {
  std::lock_guard<std::mutex> lock(g_cleanup_mu);
  cleanupStore().push_back(std::make_unique<Cleanup>(std::move(c)));
  g_cleanup.store(cleanupStore().back().get());
}

void clearCleanup() {
  std::lock_guard<std::mutex> lock(g_cleanup_mu);
  g_cleanup.store(nullptr);
}

extern "C" void onSignal(int sig) {
  // Only async-signal-safe calls: kill, waitpid, unlink, rmdir, signal, raise.
  const int child = currentChild();
  if (child > 0) {
    kill(child, SIGTERM);
    int st = 0;
    waitpid(child, &st, 0);
  }
  if (const Cleanup* c = g_cleanup.load()) {
    for (const std::string& f : c->files) unlink(f.c_str());
    if (!c->folder.empty()) rmdir(c->folder.c_str());
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

std::string errnoText() { return std::strerror(errno); }

// Built with append: GCC 12 warns (-Wrestrict, falsely) on "'" + string.
std::string quoted(const std::string& s) {
  std::string out;
  out.reserve(s.size() + 2);
  out.append(1, '\'').append(s).append(1, '\'');
  return out;
}

// Writes all of `text` to a new file at `path` (O_EXCL), flushed to disk before it is closed.
void writeNew(const fs::path& path, const std::string& text, int fd = -1) {
  if (fd < 0) fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) throw OutputError("cannot create '" + path.string() + "': " + errnoText());
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = n < 0 ? errnoText() : "no progress";
      ::close(fd);
      ::unlink(path.c_str());
      throw OutputError("writing '" + path.string() + "' failed: " + why);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) {
    const std::string why = errnoText();
    ::close(fd);
    ::unlink(path.c_str());
    throw OutputError("writing '" + path.string() + "' failed: " + why);
  }
  if (::close(fd) != 0) {
    const std::string why = errnoText();
    ::unlink(path.c_str());
    throw OutputError("writing '" + path.string() + "' failed: " + why);
  }
}

// Follows symbolic links from `path` to the node they lead to; "" and `why` when that exists
// and is not a regular file, or its folder does not exist.
fs::path resolveOutputFile(const fs::path& path, std::string& why) {
  fs::path at = path;
  for (int hops = 0;; ++hops) {
    struct stat st {};
    if (::lstat(at.c_str(), &st) != 0) {
      if (errno != ENOENT) {
        why = "cannot be examined: " + errnoText();
        return {};
      }
      break;  // a new file
    }
    if (S_ISLNK(st.st_mode)) {
      if (hops >= 40) {
        why = "is a chain of more than 40 symbolic links";
        return {};
      }
      std::error_code ec;
      const fs::path target = fs::read_symlink(at, ec);
      if (ec) {
        why = "is a symbolic link that cannot be read: " + ec.message();
        return {};
      }
      at = target.is_absolute()
               ? target
               : (at.has_parent_path() ? at.parent_path() : fs::path(".")) / target;
      continue;
    }
    if (S_ISREG(st.st_mode)) return at;
    why = std::string("exists and is not a regular file (") +
          (S_ISDIR(st.st_mode)    ? "a folder"
           : S_ISCHR(st.st_mode)  ? "a character device"
           : S_ISBLK(st.st_mode)  ? "a block device"
           : S_ISFIFO(st.st_mode) ? "a FIFO"
           : S_ISSOCK(st.st_mode) ? "a socket"
                                  : "not a file") +
          "): it is left as it is; give a file name";
    return {};
  }
  const fs::path parent = at.has_parent_path() ? at.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(parent, ec)) {
    why = "cannot be written: its folder '" + parent.string() + "' does not exist";
    return {};
  }
  return at;
}

}  // namespace

void checkInputFile(const std::string& path, const std::string& option, const std::string& what) {
  struct stat st {};
  const bool stdin_ = path == "-";
  if (stdin_ ? ::fstat(STDIN_FILENO, &st) != 0 : ::stat(path.c_str(), &st) != 0)
    throw InputError(option, (stdin_ ? std::string("the standard input") : quoted(path)) +
                                 ": cannot open the " + what + " file: " + errnoText());
  if (S_ISREG(st.st_mode)) return;
  if (stdin_ && (S_ISFIFO(st.st_mode) || S_ISSOCK(st.st_mode) || ::isatty(STDIN_FILENO))) return;
  // /dev/null on standard input is an empty input, not an endless one.
  struct stat null {};
  if (stdin_ && S_ISCHR(st.st_mode) && ::stat("/dev/null", &null) == 0 &&
      st.st_rdev == null.st_rdev)
    return;
  const char* kind = S_ISDIR(st.st_mode)    ? "a folder"
                     : S_ISCHR(st.st_mode)  ? "a character device"
                     : S_ISBLK(st.st_mode)  ? "a block device"
                     : S_ISFIFO(st.st_mode) ? "a FIFO (give - and pipe it to the standard input)"
                     : S_ISSOCK(st.st_mode) ? "a socket"
                                            : "not a file";
  throw InputError(option, (stdin_ ? std::string("the standard input") : quoted(path)) + " is " +
                               kind + ", not a " + what + " file");
}

void checkExecutable(const std::string& program, const std::string& option) {
  const auto runnable = [](const fs::path& p) {
    struct stat st {};
    return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(p.c_str(), X_OK) == 0;
  };
  if (program.find('/') != std::string::npos) {
    if (runnable(program)) return;
  } else if (const char* path = std::getenv("PATH")) {
    std::string dirs = path;
    for (std::size_t at = 0; at <= dirs.size();) {
      const std::size_t end = std::min(dirs.find(':', at), dirs.size());
      const fs::path dir = end > at ? fs::path(dirs.substr(at, end - at)) : fs::path(".");
      if (!program.empty() && runnable(dir / program)) return;
      at = end + 1;
    }
  }
  throw InputError(option, quoted(program) + " is not a program that can be run");
}

fs::path checkOutputFile(const fs::path& path, const std::string& option) {
  if (path.empty()) throw InputError(option, "must not be empty");
  std::string why;
  fs::path at = resolveOutputFile(path, why);
  if (at.empty()) throw InputError(option, quoted(path.string()) + " " + why);
  return at;
}

OutputDir::OutputDir(fs::path dir, std::string option, std::vector<std::string> names)
    : dir_(std::move(dir)), option_(std::move(option)), names_(std::move(names)) {
  const std::string shown = quoted(dir_.string());
  if (dir_.empty()) throw InputError(option_, "must not be empty");
  std::error_code ec;
  const auto st = fs::status(dir_, ec);
  if (fs::exists(st) && !fs::is_directory(st))
    throw InputError(option_, shown + " exists and is not a directory");
  if (!fs::exists(st)) {
    created_dir_ = fs::create_directories(dir_, ec);
    if (ec) throw InputError(option_, "cannot create the folder " + shown + ": " + ec.message());
  }
  // A name that is a folder, a device or a link would be replaced by the rename: refused
  // before any work, so that the commit is all or nothing.
  checkNames();
  // A probe, so that a folder that cannot be written is found before the long work.
  std::string probe = (dir_ / ".radreg-probe-XXXXXX").string();
  if (::mkdtemp(probe.data()) == nullptr) {
    const std::string why = errnoText();
    discard();
    throw InputError(option_, "cannot write into " + shown + ": " + why);
  }
  ::rmdir(probe.c_str());
}

OutputDir::~OutputDir() {
  if (!committed_) discard();
}

const fs::path& OutputDir::staging() {
  if (!staging_.empty()) return staging_;
  std::string tmpl = (dir_ / ".radreg-staging-XXXXXX").string();
  if (::mkdtemp(tmpl.data()) == nullptr)
    throw OutputError("cannot write into '" + dir_.string() + "': " + errnoText());
  staging_ = tmpl;
  Cleanup c;
  for (const std::string& n : names_) c.files.push_back((staging_ / n).string());
  c.folder = staging_.string();
  publishCleanup(std::move(c));
  return staging_;
}

void OutputDir::write(const std::string& name, const std::string& text) {
  writeNew(staging() / name, text);
}

void OutputDir::checkNames() const {
  for (const std::string& n : names_) {
    struct stat st {};
    if (::lstat((dir_ / n).c_str(), &st) != 0) continue;
    if (!S_ISREG(st.st_mode))
      throw InputError(option_, quoted((dir_ / n).string()) +
                                    " exists and is not a regular file: it is left as it is; "
                                    "give another folder or remove it");
  }
}

void OutputDir::commit() {
  try {
    checkNames();
  } catch (const InputError& e) {
    throw OutputError(e.what());
  }
  std::vector<std::string> written;
  if (!staging_.empty()) {
    for (const std::string& n : names_) {
      const fs::path from = staging_ / n;
      if (::access(from.c_str(), F_OK) != 0) continue;
      if (::rename(from.c_str(), (dir_ / n).c_str()) != 0)
        throw OutputError("cannot move '" + from.string() + "' into place: " + errnoText());
      written.push_back(n);
    }
  }
  // Files of an earlier run that this one did not write over would mix two runs.
  for (const std::string& n : names_) {
    bool ours = false;
    for (const std::string& w : written) ours = ours || w == n;
    if (!ours) ::unlink((dir_ / n).c_str());
  }
  committed_ = true;
  discard();
}

void OutputDir::discard() noexcept {
  if (!staging_.empty()) {
    clearCleanup();
    for (const std::string& n : names_) ::unlink((staging_ / n).c_str());
    std::error_code ec;
    fs::remove_all(staging_, ec);  // anything a child left that is not among the names
    staging_.clear();
  }
  if (created_dir_ && !committed_) {
    std::error_code ec;
    fs::remove(dir_, ec);  // only if still empty
  }
}

void writeFileAtomic(const fs::path& requested, const std::string& text) {
  std::string refused;
  const fs::path path = resolveOutputFile(requested, refused);
  if (path.empty()) throw OutputError(quoted(requested.string()) + " " + refused);
  const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::string tmpl =
      (parent / std::string(".").append(path.filename().string()).append(".tmp-XXXXXX")).string();
  const int fd = ::mkostemp(tmpl.data(), O_CLOEXEC);
  if (fd < 0) throw OutputError("cannot write '" + path.string() + "': " + errnoText());
  ::fchmod(fd, 0644);
  publishCleanup({{tmpl}, {}});
  try {
    writeNew(tmpl, text, fd);
  } catch (...) {
    clearCleanup();
    throw;
  }
  if (::rename(tmpl.c_str(), path.c_str()) != 0) {
    const std::string why = errnoText();
    ::unlink(tmpl.c_str());
    clearCleanup();
    throw OutputError("cannot write '" + path.string() + "': " + why);
  }
  clearCleanup();
}

void installSignalCleanup() {
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaction(s, &sa, nullptr);
  // A file-size limit (RLIMIT_FSIZE) then fails the write with EFBIG, reported like a full disk.
  std::signal(SIGXFSZ, SIG_IGN);
}

void flushStdout() {
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout))
    throw OutputError("writing the standard output failed" +
                      (errno != 0 ? ": " + errnoText() : std::string()));
}

}  // namespace radreg::cli
