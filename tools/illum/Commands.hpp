#pragma once
#include <string>
#include <vector>

namespace illum::cli {

// Each returns the process exit code; errors are thrown (Error: 1, UsageError: 2) and reported by
// main.
int renderCommand(const std::vector<std::string>& args);
int infoCommand(const std::vector<std::string>& args);
int reportCommand(const std::vector<std::string>& args);
int viewCommand(const std::vector<std::string>& args);
int benchCommand(const std::vector<std::string>& args);

}  // namespace illum::cli
