#include "support/Cli.hpp"

#include <sys/wait.h>
#include <array>
#include <cstdio>

namespace illum::test {

std::string quote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

Outcome run(const std::string& command) {
  FILE* pipe = popen(command.c_str(), "r");
  Outcome run{-1, ""};
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) run.output += buffer.data();
  const int status = pclose(pipe);
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return run;
}

Outcome illum(const std::string& args) { return run(std::string(ILLUM_BINARY) + " 2>&1 " + args); }

std::filesystem::path out(const std::string& name) {
  const auto dir = std::filesystem::path(ILLUM_TEST_OUTPUT) / "cli";
  std::filesystem::create_directories(dir);
  std::filesystem::remove(dir / name);
  return dir / name;
}

}  // namespace illum::test
