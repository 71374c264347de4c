#pragma once
#include "Arguments.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace illum::cli {

// Every command's options as one table. The parser accepts what a command's rows list, `--help`
// prints the synopsis made from them, `illum help COMMAND` their meanings and defaults, and
// docs/usage.md's tables are their Markdown (tools/make-usage.sh writes them; a test compares), so
// none of the four can drift from the others.
struct OptionHelp {
  std::string name;  // "--size"; an operand ("SCENE") when it has no leading '-'
  // The value's placeholder ("WxH"); empty for a flag, and for a frame option whose choices
  // (FrameOptions.cpp) are its values.
  std::string value;
  std::string meaning;   // Markdown
  std::string fallback;  // the default, Markdown; empty where there is none
  bool required = false;
};

struct CommandHelp {
  std::string name;     // "render"
  std::string summary;  // one line
  // The frame options (what a frame looks like) are one command's rows, taken by others too.
  enum class Frame { None, Owns, Shares } frame;
  std::vector<OptionHelp> options;  // its own, in the synopsis's order
};

// The rows as written (OptionRows.cpp): the frame options in the synopsis's order, their choices
// still to fill in from FrameOptions.cpp; and each command's own.
std::vector<OptionHelp> frameOptionRows();
std::vector<CommandHelp> commandRows();

const std::vector<CommandHelp>& commandHelp();
const CommandHelp& commandHelp(std::string_view command);  // throws UsageError for an unknown one
// The options `render`, `view` and `info` share, with each frame option's values filled in.
const std::vector<OptionHelp>& frameOptionHelp();

// `args` parsed against the command's rows (and the frame options where it takes them).
Arguments parseArguments(const std::vector<std::string>& args, const CommandHelp& command);

std::string synopsis();                            // `illum --help`
std::string help(const CommandHelp& command);      // `illum help COMMAND`: every row, as text
std::string markdown(const CommandHelp& command);  // the same as docs/usage.md's table

}  // namespace illum::cli
