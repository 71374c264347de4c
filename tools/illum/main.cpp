// illum: a deferred-shading mini engine. `illum render`, `illum info`; `illum --help` for the
// synopsis, `illum help COMMAND` for a command's options.
#include "Commands.hpp"
#include "Usage.hpp"
#include "util/Errors.hpp"
#include "util/Log.hpp"
#include "util/OutputFiles.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <vector>

namespace {

bool asksForHelp(const std::string& arg) { return arg == "--help" || arg == "-h"; }

// `illum help [COMMAND] [--markdown]`: the synopsis, or a command's options as text or as the table
// docs/usage.md shows.
int helpCommand(const std::vector<std::string>& args) {
  const bool md = args.size() == 2 && args[1] == "--markdown";
  if (args.size() > (md ? 2u : 1u)) throw illum::UsageError("help takes one COMMAND [--markdown]");
  if (args.empty()) {
    std::fputs(illum::cli::synopsis().c_str(), stdout);
    return 0;
  }
  const auto& command = illum::cli::commandHelp(args[0]);
  std::fputs((md ? illum::cli::markdown(command) : illum::cli::help(command)).c_str(), stdout);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  illum::removeTemporariesOnSignals();
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::fputs(illum::cli::synopsis().c_str(), stderr);
    return 2;
  }
  const std::string command = asksForHelp(args[0]) ? "help" : args[0];
  args.erase(args.begin());
  try {
    // `illum render --help` is `illum help render`
    if (command != "help" && std::any_of(args.begin(), args.end(), asksForHelp))
      return helpCommand({command});
    if (command == "help") return helpCommand(args);
    if (command == "render") return illum::cli::renderCommand(args);
    if (command == "info") return illum::cli::infoCommand(args);
    if (command == "report") return illum::cli::reportCommand(args);
    if (command == "view") return illum::cli::viewCommand(args);
    if (command == "bench") return illum::cli::benchCommand(args);
    throw illum::UsageError("unknown command " + illum::excerpt(command));
  } catch (const illum::UsageError& e) {
    illum::log::error("{}", e.what());
    std::fputs("illum --help prints the usage\n", stderr);
    return 2;
  } catch (const std::bad_alloc&) {
    illum::log::error(
        "out of memory running '{}' (the scene or the --size is too large for this machine)",
        command);
    return 1;
  } catch (const std::exception& e) {
    illum::log::error("{}", e.what());
    return 1;
  }
}
