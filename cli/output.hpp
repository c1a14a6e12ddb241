// Outputs written atomically: every file of a command is first written into a staging folder
// inside the target folder, then renamed into place, so an error or a signal never leaves a
// partial file, and a rerun never leaves files of an earlier run that it did not write over.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace radreg::cli {

/// The output folder of one command (`--out DIR`).
class OutputDir {
 public:
  /// Checks at once, before any long work, that `dir` is or can be made a writable folder;
  /// throws InputError naming `option` and the path otherwise. `names` are every file the
  /// command may write there (those the figure scripts write too): the ones a run does not
  /// write are removed from `dir` when it commits, and a signal removes their staged copies.
  OutputDir(std::filesystem::path dir, std::string option, std::vector<std::string> names);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  const std::filesystem::path& dir() const { return dir_; }
  /// The staging folder (made on first use); child processes write their files into it.
  const std::filesystem::path& staging();
  /// Writes `text` as `name` into the staging folder; throws OutputError when the write fails.
  void write(const std::string& name, const std::string& text);
  /// Renames every staged file into the folder, removes the names that this run did not
  /// write, and removes the staging folder. Throws OutputError when a rename fails.
  void commit();

 private:
  void discard() noexcept;
  void checkNames() const;

  std::filesystem::path dir_, staging_;
  std::string option_;
  std::vector<std::string> names_;
  bool created_dir_ = false, committed_ = false;
};

/// The file an output path names: `path` itself when it does not exist yet or is a regular
/// file, or what a symbolic link at `path` leads to (followed, never replaced). Throws
/// InputError naming `option` when that exists and is not a regular file (a device, a FIFO, a
/// socket, a folder) or its folder does not exist: such a node is left as it was. Checked
/// before the work starts, and again by writeFileAtomic.
std::filesystem::path checkOutputFile(const std::filesystem::path& path, const std::string& option);

/// Checks an input path before it is opened: it must lead to a regular file. A FIFO (which
/// would wait for a writer forever), a device (/dev/zero, /dev/urandom: endless), a socket or a
/// folder is refused with InputError naming `option` and what the path is. "-" is standard
/// input, which may also be a pipe, a socket or a terminal, but not a device or a folder.
void checkInputFile(const std::string& path, const std::string& option, const std::string& what);

/// Throws InputError naming `option` unless `program` (a path, or a name looked up on PATH)
/// is an executable regular file.
void checkExecutable(const std::string& program, const std::string& option);

/// Writes one file atomically: a temporary file beside it, then a rename (onto the file a
/// symbolic link leads to, see checkOutputFile). OutputError on failure, and when the path is
/// not a regular file, with nothing left behind and nothing replaced.
void writeFileAtomic(const std::filesystem::path& path, const std::string& text);

/// Installs the SIGINT, SIGTERM and SIGHUP handlers that end a running child and remove the
/// staged files of the OutputDir (or the temporary file) being written, then end the process
/// with that signal. Call once at start-up.
void installSignalCleanup();

/// Flushes standard output; OutputError when it could not be written (`--json > /dev/full`).
void flushStdout();

}  // namespace radreg::cli
