#pragma once
#include <filesystem>
#include <string>

namespace illum::test {

// The `illum` program run as a user runs it, through a shell.
struct Outcome {
  int status;          // the exit status, or 128 + the signal
  std::string output;  // stdout and stderr together
};

std::string quote(const std::string& s);  // one shell word, whatever `s` holds
Outcome run(const std::string& command);
// `illum ARGS`; stderr joins stdout first, so an argument list may still send it elsewhere.
Outcome illum(const std::string& args);

// For the EGL and GLX (window) contexts: Mesa loads its DRI driver with dlopen and unloads it at
// exit, leaving allocations that LeakSanitizer cannot attribute to any module (so no suppression
// matches). Leak checking stays on for every other run; elsewhere than a sanitizer build the
// variable is unused.
inline const std::string kDriverLeaksIgnored = "ASAN_OPTIONS=detect_leaks=0 ";

// NAME in the CLI tests' output folder, removed if it exists.
std::filesystem::path out(const std::string& name);

}  // namespace illum::test
