#pragma once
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

}  // namespace illum
