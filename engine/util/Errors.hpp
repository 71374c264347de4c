#pragma once
#include "util/Printable.hpp"

#include <stdexcept>
#include <string>

namespace illum {

// Anything the user can fix in their input or environment: reported as "illum: error: ...", exit 1.
// Its message is printable(): what a file or the user wrote cannot inject control characters.
struct Error : std::runtime_error {
  explicit Error(const std::string& message) : std::runtime_error(printable(message)) {}
};

// A malformed command line: reported with the usage hint, exit 2.
struct UsageError : Error {
  using Error::Error;
};

}  // namespace illum
