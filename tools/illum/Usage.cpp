#include "Usage.hpp"

#include "FrameOptions.hpp"
#include "util/Errors.hpp"

#include <algorithm>
#include <stdexcept>

namespace illum::cli {

namespace {

bool isOperand(const OptionHelp& row) { return row.name.empty() || row.name[0] != '-'; }

// The command whose rows hold the frame options.
const std::string& frameOwner() {
  static const std::string owner = [] {
    for (const auto& command : commandHelp())
      if (command.frame == CommandHelp::Frame::Owns) return command.name;
    throw std::logic_error("no command owns the frame options");
  }();
  return owner;
}

std::string join(const std::vector<std::string>& words, const std::string& separator) {
  std::string all;
  for (const auto& w : words) all += (all.empty() ? "" : separator) + w;
  return all;
}

// What the command line shows of a row: "SCENE", "-o OUT.png", "[--size WxH]", "[--verbose]".
std::string synopsisEntry(const OptionHelp& row) {
  const std::string text = row.value.empty() ? row.name : row.name + " " + row.value;
  return row.required ? text : "[" + text + "]";
}

// Markdown as plain text: links keep their text, code loses its backticks.
std::string plain(const std::string& markdown) {
  std::string text;
  for (std::size_t i = 0; i < markdown.size(); ++i) {
    const std::size_t close = markdown[i] == '[' ? markdown.find("](", i) : std::string::npos;
    const std::size_t end = close == std::string::npos ? close : markdown.find(')', close);
    if (end != std::string::npos) {  // [text](target): the text
      text += markdown.substr(i + 1, close - i - 1);
      i = end;
    } else if (markdown[i] != '`') {
      text += markdown[i];
    }
  }
  return text;
}

// `words` filled into lines of at most `width` characters, each after `indent`.
std::string wrap(const std::vector<std::string>& words, const std::string& first,
                 const std::string& indent, std::size_t width) {
  std::string out, line = first;
  bool empty = true;
  for (const auto& w : words) {
    if (!empty && line.size() + 1 + w.size() > width) {
      out += line + "\n";
      line = indent;
      empty = true;
    }
    line += (empty ? "" : " ") + w;
    empty = false;
  }
  return out + line + "\n";
}

std::vector<std::string> wordsOf(const std::string& text) {
  std::vector<std::string> words;
  std::size_t start = 0;
  while (start < text.size()) {
    const auto end = std::min(text.find(' ', start), text.size());
    if (end > start) words.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return words;
}

// The rows a command lists: operands and required options first, then the frame options where it
// owns them, then the rest of its own.
std::vector<OptionHelp> listed(const CommandHelp& command) {
  std::vector<OptionHelp> rows;
  for (const auto& row : command.options)
    if (row.required) rows.push_back(row);
  if (command.frame == CommandHelp::Frame::Owns)
    rows.insert(rows.end(), frameOptionHelp().begin(), frameOptionHelp().end());
  for (const auto& row : command.options)
    if (!row.required) rows.push_back(row);
  return rows;
}

}  // namespace

const std::vector<OptionHelp>& frameOptionHelp() {
  static const std::vector<OptionHelp> rows = [] {
    std::vector<OptionHelp> rows = frameOptionRows();
    for (const auto& option : frameOptions()) {
      const auto row = std::find_if(rows.begin(), rows.end(),
                                    [&](const OptionHelp& r) { return r.name == option.option; });
      if (row == rows.end())
        throw std::logic_error(std::string("no help for the frame option ") + option.option);
      if (option.kind == FrameOption::Kind::Choice) row->value = join(option.choices, "|");
    }
    return rows;
  }();
  return rows;
}

const std::vector<CommandHelp>& commandHelp() {
  static const std::vector<CommandHelp> commands = commandRows();
  return commands;
}

const CommandHelp& commandHelp(std::string_view name) {
  for (const auto& command : commandHelp())
    if (command.name == name) return command;
  throw UsageError("unknown command " + excerpt(std::string(name)));
}

Arguments parseArguments(const std::vector<std::string>& args, const CommandHelp& command) {
  std::vector<std::string> valued, flags;
  std::vector<OptionHelp> rows = listed(command);
  if (command.frame == CommandHelp::Frame::Shares)
    rows.insert(rows.end(), frameOptionHelp().begin(), frameOptionHelp().end());
  for (const auto& row : rows)
    if (!isOperand(row)) (row.value.empty() ? flags : valued).push_back(row.name);
  return Arguments(args, valued, flags);
}

std::string synopsis() {
  std::string out = "usage:\n";
  for (const auto& command : commandHelp()) {
    // An entry is never split across lines: "[--frames N]" stays whole.
    std::vector<std::string> entries;
    for (const auto& row : listed(command)) {
      entries.push_back(synopsisEntry(row));
      if (command.frame == CommandHelp::Frame::Shares && row.name == "SCENE")
        entries.push_back("[the frame options of " + frameOwner() + "]");
    }
    const std::string first = "  illum " + command.name + " ";
    out += wrap(entries, first, std::string(first.size(), ' '), 112);
  }
  return out +
         "SCENE is a glTF 2.0 file (.gltf, .glb) or a scene file (.scene.json). illum help COMMAND\n"
         "says what each option of a command does. Exit status: 0 success, 1 error, 2 usage error.\n";
}

std::string help(const CommandHelp& command) {
  std::string out = "illum " + command.name + ": " + plain(command.summary) + "\n";
  if (command.frame == CommandHelp::Frame::Shares)
    out += "  and the frame options of " + frameOwner() + " (illum help " + frameOwner() + ")\n";
  for (const auto& row : listed(command)) {
    out += "  " + (row.value.empty() ? row.name : row.name + " " + row.value) + "\n";
    std::string meaning = plain(row.meaning);
    if (!row.fallback.empty()) meaning += " (default: " + plain(row.fallback) + ")";
    out += wrap(wordsOf(meaning), "      ", "      ", 100);
  }
  return out;
}

std::string markdown(const CommandHelp& command) {
  std::string out = "| option | meaning | default |\n|---|---|---|\n";
  for (const auto& row : listed(command)) {
    std::string name = row.value.empty() ? row.name : row.name + " " + row.value;
    std::string value;
    for (char c : name) value += c == '|' ? std::string("\\|") : std::string(1, c);
    out += "| `" + value + "` | " + row.meaning + (row.fallback.empty() ? " |" : " | ") +
           row.fallback + " |\n";
  }
  return out;
}

}  // namespace illum::cli
