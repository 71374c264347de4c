#pragma once
#include <stdexcept>
#include <string>

namespace illum {

// Anything the user can fix in their input or environment: reported as "illum: error: ...", exit 1.
struct Error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A malformed command line: reported with the usage hint, exit 2.
struct UsageError : Error {
  using Error::Error;
};

}  // namespace illum
