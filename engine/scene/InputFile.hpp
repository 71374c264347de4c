#pragma once
#include "util/Errors.hpp"

#include <cstdint>
#include <filesystem>
#include <string>

namespace illum {

// The bytes of a file the scene reads. Refused before reading, with an Error naming the file:
// anything but a regular file (a directory, a FIFO that would block forever, a device), and a file
// larger than `maxBytes` (its size is known without reading it).
std::string readInputFile(const std::filesystem::path& file, std::uint64_t maxBytes);

// Why `file` cannot be read as an input (as above), or empty when it can; `size` gets its size.
std::string inputFileProblem(const std::filesystem::path& file, std::uint64_t maxBytes,
                             std::uint64_t& size);

// A problem met loading `file`, as an Error that names the file once: prefixed with it, unless it
// is the file's own "cannot read 'FILE'" (a file it reads, a buffer or an image, is named after
// it).
inline Error errorOf(const std::filesystem::path& file, const std::string& what) {
  return Error(what.rfind("cannot read '" + file.string() + "'", 0) == 0
                   ? what
                   : file.string() + ": " + what);
}

}  // namespace illum
