#pragma once
#include <filesystem>
#include <set>
#include <string_view>
#include <utility>
#include <vector>

namespace illum {

// Makes the guarantee below hold when the process is stopped: SIGINT, SIGTERM and SIGHUP remove
// every temporary file not yet committed before the signal ends the process, and SIGPIPE is
// ignored (a log read through a pipe that closed does not stop the work half-written). Called once,
// by main. A SIGKILL cannot be caught: its temporaries stay, named .STEM.illum-XXXXXX.EXT.
void removeTemporariesOnSignals();

// The files one command writes, as one transaction. Each target is checked before the work starts,
// written to a temporary file created exclusively in the target's folder (O_EXCL: never through a
// symbolic link, never a name another user prepared), and renamed into place by commit(). Whatever
// is not committed is removed, so a failure at any point leaves no partial output behind.
class OutputFiles {
public:
  explicit OutputFiles(
      std::vector<std::filesystem::path> inputs = {});  // files no output may replace
  ~OutputFiles();
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;

  // Throws an Error naming `target` when it may not be written: its folder does not exist, its name
  // is too long, or it is a directory, a symbolic link, another kind of non-regular file,
  // read-only, or one of the inputs.
  void check(const std::filesystem::path& target) const;
  // check() before the work starts, and keeps the target: naming the same file twice (under any
  // spelling) is an Error, since one output would silently replace the other.
  void plan(const std::filesystem::path& target);
  // More files no output may replace (a scene's inputs, known once it is loaded); the planned
  // targets are checked again against them.
  void protect(const std::vector<std::filesystem::path>& inputs);
  // check(), then `bytes` into a new temporary file for `target`; returns that file (for a program
  // that reads it before the commit).
  std::filesystem::path write(const std::filesystem::path& target, std::string_view bytes);
  // check(), then a new, empty temporary file for `target` with the same extension, for another
  // program to write (the bench's plot).
  std::filesystem::path reserve(const std::filesystem::path& target);
  // Renames every temporary file over its target, in the order written.
  void commit();
  // Removes every temporary file not yet committed (as the destructor does).
  void discard();

private:
  struct Pending {
    std::filesystem::path temporary, target;
    int slot;  // in the signal handler's table
  };
  std::pair<int, std::filesystem::path> create(const std::filesystem::path& target);
  std::vector<std::filesystem::path> inputs_;
  std::set<std::filesystem::path> planned_, written_;  // canonical
  std::vector<Pending> pending_;
};

}  // namespace illum
