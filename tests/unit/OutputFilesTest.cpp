// OutputFiles, the one way illum writes a file: checked targets, exclusive temporary files beside
// them, and a commit that renames them all, or nothing left at all.
#include "support/Files.hpp"
#include "util/Errors.hpp"
#include "util/OutputFiles.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>
#include <csignal>
#include <fstream>

namespace illum {
namespace {

namespace fs = std::filesystem;

using test::contents;

fs::path folder(const std::string& name) {
  return test::freshFolder(fs::path("output-files") / name);
}

std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
}

TEST(OutputFilesTest, NothingAppearsUntilCommitAndNothingStaysWithoutIt) {
  const auto dir = folder("commit");
  {
    OutputFiles out;
    out.write(dir / "a.png", "A");
    out.write(dir / "b.json", "B");
    EXPECT_FALSE(fs::exists(dir / "a.png"));
    EXPECT_EQ(entries(dir), 2u);  // the two temporary files
  }
  EXPECT_EQ(entries(dir), 0u);  // dropped without a commit
  OutputFiles out;
  out.write(dir / "a.png", "A");
  out.commit();
  EXPECT_EQ(contents(dir / "a.png"), "A");
  EXPECT_EQ(entries(dir), 1u);
  const mode_t mask = ::umask(0);
  ::umask(mask);
  EXPECT_EQ(fs::status(dir / "a.png").permissions() & fs::perms::all,
            static_cast<fs::perms>(0666 & ~mask));
}

// A process stopped by a signal while its outputs are half done leaves none of them: the handler
// removes the temporaries, then the signal ends the process as it would have. A committed file
// stays, and SIGPIPE (a log pipe that closed) does not end it at all.
TEST(OutputFilesTest, ASignalLeavesNoTemporaryBehind) {
  for (const int signal : {SIGINT, SIGTERM, SIGHUP}) {
    const auto dir = folder("signal-" + std::to_string(signal));
    EXPECT_EXIT(
        {
          removeTemporariesOnSignals();
          OutputFiles done;
          done.write(dir / "done.png", "D");
          done.commit();
          OutputFiles out;
          out.write(dir / "a.png", "A");
          out.reserve(dir / "b.png");
          std::raise(SIGPIPE);
          std::raise(signal);
        },
        testing::KilledBySignal(signal), "");
    EXPECT_EQ(entries(dir), 1u) << "signal " << signal;
    EXPECT_EQ(contents(dir / "done.png"), "D");
  }
}

// A signal the process was started ignoring (nohup's SIGHUP) stays ignored.
TEST(OutputFilesTest, AnIgnoredSignalStaysIgnored) {
  EXPECT_EXIT(
      {
        std::signal(SIGHUP, SIG_IGN);
        removeTemporariesOnSignals();
        std::raise(SIGHUP);
        ::_exit(3);  // no atexit handlers in a forked child
      },
      testing::ExitedWithCode(3), "");
}

TEST(OutputFilesTest, TemporaryNamesAreFreshAndLinksAreNeverFollowed) {
  const auto dir = folder("links");
  std::ofstream(dir / "victim") << "precious";
  // Every predictable name a temporary file could have had, planted as a link.
  for (const char* name : {"out.png.partial.png", ".out.png", "out.partial.png"})
    fs::create_symlink(dir / "victim", dir / name);
  OutputFiles out;
  const auto temp = out.write(dir / "out.png", "new");
  EXPECT_EQ(temp.parent_path(), dir);
  EXPECT_FALSE(fs::is_symlink(temp));
  out.commit();
  EXPECT_EQ(contents(dir / "out.png"), "new");
  EXPECT_EQ(contents(dir / "victim"), "precious");
  fs::create_symlink(dir / "victim", dir / "link.png");
  EXPECT_THROW(OutputFiles().check(dir / "link.png"), Error);
}

TEST(OutputFilesTest, RefusesWhatMustNotBeReplaced) {
  const auto dir = folder("refused");
  std::ofstream(dir / "input.png") << "input";
  std::ofstream(dir / "locked.png") << "locked";
  fs::permissions(dir / "locked.png", fs::perms::owner_read);
  fs::create_directories(dir / "dir.png");
  const OutputFiles out({dir / "input.png"});
  auto why = [&](const fs::path& target) {
    try {
      out.check(target);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("(allowed)");
  };
  EXPECT_NE(why(dir / "input.png").find("one of the command's inputs"), std::string::npos);
  EXPECT_NE(why(dir / "sub" / ".." / "input.png").find("no such folder"), std::string::npos);
  EXPECT_NE(why(dir / "." / "input.png").find("one of the command's inputs"), std::string::npos);
  EXPECT_NE(why(dir / "locked.png").find("permission denied"), std::string::npos);
  EXPECT_NE(why(dir / "dir.png").find("it is a directory"), std::string::npos);
  EXPECT_NE(why("/nonexistent/x.png").find("no such folder '/nonexistent'"), std::string::npos);
  EXPECT_EQ(why(dir / "new.png"), "(allowed)");
  EXPECT_EQ(contents(dir / "input.png"), "input");
}

}  // namespace
}  // namespace illum
