#include "scene/InputFile.hpp"

#include "util/Errors.hpp"
#include "util/Paths.hpp"

#include <fstream>

namespace illum {

std::string inputFileProblem(const std::filesystem::path& file, std::uint64_t maxBytes,
                             std::uint64_t& size) {
  // the system would cut it there
  if (file.native().find('\0') != std::string::npos) return "the path holds a NUL byte";
  // Files of the system's own trees read as regular files (/proc's have size 0) but are no scene's.
  const std::filesystem::path real = canonicalPath(file);
  for (const char* system : {"/proc", "/sys", "/dev"})
    if (isInside(real, system)) return std::string("a file of ") + system + ", not a scene's";
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (!std::filesystem::exists(status)) return "no such file";
  if (std::filesystem::is_directory(status)) return "is a directory";
  if (!std::filesystem::is_regular_file(status)) return "not a regular file";
  size = std::filesystem::file_size(file, ec);
  if (ec) return ec.message();
  if (size > maxBytes)
    return std::to_string(size) + " bytes, over the limit of " + std::to_string(maxBytes) +
           " for one file";
  return {};
}

std::string readInputFile(const std::filesystem::path& file, std::uint64_t maxBytes) {
  std::uint64_t size = 0;
  if (const std::string problem = inputFileProblem(file, maxBytes, size); !problem.empty())
    throw Error("cannot read '" + file.string() + "': " + problem);
  std::ifstream in(file, std::ios::binary);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (!in || in.gcount() != static_cast<std::streamsize>(size))
    throw Error("cannot read '" + file.string() + "'");
  return bytes;
}

}  // namespace illum
