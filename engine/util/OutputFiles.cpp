#include "util/OutputFiles.hpp"

#include "util/Errors.hpp"
#include "util/Paths.hpp"

#include <sys/stat.h>
#include <unistd.h>
#include <array>
#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdlib>
#include <cstring>

namespace illum {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void refuse(const fs::path& target, const std::string& why) {
  throw Error("cannot write '" + target.string() + "': " + why);
}

constexpr std::size_t kLongestName = 255;  // NAME_MAX of Linux file systems

// No write bit for anyone, or no write access for this user.
bool writable(const fs::path& path, const struct stat& s) {
  return (s.st_mode & 0222) != 0 && ::access(path.c_str(), W_OK) == 0;
}

// The temporary files of every OutputFiles, for a signal handler to remove: a fixed table of
// fixed-size names, since a handler may neither allocate nor lock. A slot is Free, being Written
// (by claim, which the handler skips), or Ready. A signal taken on another thread (llvmpipe's
// workers) while the main thread claims a slot may miss that one temporary: no worse than before.
enum SlotState : int { Free, Written, Ready };
struct Slot {
  std::atomic<int> state{Free};
  char name[PATH_MAX];
};
std::array<Slot, 64> slots;

int claim(const std::string& name) {
  if (name.size() >= PATH_MAX) return -1;
  for (std::size_t i = 0; i < slots.size(); ++i) {
    int expected = Free;
    if (slots[i].state.compare_exchange_strong(expected, Written)) {
      std::memcpy(slots[i].name, name.c_str(), name.size() + 1);
      slots[i].state.store(Ready);
      return static_cast<int>(i);
    }
  }
  return -1;  // more temporaries at once than the table holds: those past it are not removed
}

void release(int slot) {
  if (slot >= 0) slots[static_cast<std::size_t>(slot)].state.store(Free);
}

void removeTemporaries(int signal) {
  for (auto& slot : slots)
    if (slot.state.load() == Ready) ::unlink(slot.name);
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

}  // namespace

void removeTemporariesOnSignals() {
  std::signal(SIGPIPE, SIG_IGN);
  for (const int s : {SIGINT, SIGTERM, SIGHUP}) {
    // a signal the process was started ignoring (nohup's SIGHUP, a background job's SIGINT) stays
    // ignored
    struct sigaction old {};
    if (::sigaction(s, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    std::signal(s, removeTemporaries);
  }
}

OutputFiles::OutputFiles(std::vector<fs::path> inputs) : inputs_(std::move(inputs)) {}

OutputFiles::~OutputFiles() { discard(); }

void OutputFiles::discard() {
  for (const auto& p : pending_) {
    ::unlink(p.temporary.c_str());
    release(p.slot);
  }
  pending_.clear();
}

void OutputFiles::check(const fs::path& target) const {
  const fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  struct stat s {};
  if (::stat(folder.c_str(), &s) != 0 || !S_ISDIR(s.st_mode))
    refuse(target, "no such folder '" + folder.string() + "'");
  // Root may write anywhere: the mode bits are the owner's intent, so they are honoured for
  // everyone, on the folder as on the file.
  if (!writable(folder, s)) refuse(target, "its folder '" + folder.string() + "' is read-only");
  if (target.filename().native().size() > kLongestName)
    refuse(target, "its name is longer than 255 bytes");
  if (::lstat(target.c_str(), &s) != 0) return;  // a new file
  if (S_ISLNK(s.st_mode))
    refuse(target, "it is a symbolic link (illum does not write through links)");
  if (S_ISDIR(s.st_mode)) refuse(target, "it is a directory");
  if (!S_ISREG(s.st_mode)) refuse(target, "it is not a regular file");
  for (const auto& input : inputs_) {
    std::error_code ec;
    if (fs::equivalent(target, input, ec))
      refuse(target, "it is one of the command's inputs ('" + input.string() + "')");
  }
  if (!writable(target, s)) refuse(target, "permission denied (the file is read-only)");
}

void OutputFiles::plan(const fs::path& target) {
  check(target);
  if (!planned_.insert(canonicalPath(target)).second) refuse(target, "it is named twice");
}

void OutputFiles::protect(const std::vector<fs::path>& inputs) {
  inputs_.insert(inputs_.end(), inputs.begin(), inputs.end());
  for (const auto& target : planned_) check(target);  // canonical: the same files
}

std::pair<int, fs::path> OutputFiles::create(const fs::path& target) {
  check(target);
  if (!written_.insert(canonicalPath(target)).second) refuse(target, "it is written twice");
  // .STEM.illum-XXXXXX.EXT, the stem shortened if the name would pass the longest a folder allows.
  const std::string extension = target.extension().string(), suffix = ".illum-XXXXXX" + extension;
  const std::string stem = target.stem().string().substr(0, kLongestName - 1 - suffix.size());
  std::string name = (target.parent_path() / ("." + stem + suffix)).string();
  const int fd = ::mkstemps(name.data(), static_cast<int>(extension.size()));
  if (fd < 0) refuse(target, std::strerror(errno));
  // mkstemp makes the file 0600; an output gets the usual mode for new files under the umask.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  pending_.push_back({name, target, claim(name)});
  return {fd, name};
}

fs::path OutputFiles::write(const fs::path& target, std::string_view bytes) {
  const auto [fd, temp] = create(target);
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      refuse(target, why);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) refuse(target, std::strerror(errno));
  return temp;
}

fs::path OutputFiles::reserve(const fs::path& target) {
  const auto [fd, temp] = create(target);
  ::close(fd);
  return temp;
}

void OutputFiles::commit() {
  // Every target again before any is replaced (one may have changed while the work ran), so a
  // refused one leaves the others as they were.
  for (const auto& p : pending_) check(p.target);
  std::size_t done = 0;
  try {
    for (; done < pending_.size(); ++done) {
      const Pending& p = pending_[done];
      if (::rename(p.temporary.c_str(), p.target.c_str()) != 0)
        refuse(p.target, std::strerror(errno));
      release(p.slot);
    }
  } catch (const Error&) {
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(done));
    throw;
  }
  pending_.clear();
}

}  // namespace illum
