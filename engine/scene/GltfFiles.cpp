#include "scene/GltfFiles.hpp"

#include "image/EncodedImage.hpp"
#include "scene/InputFile.hpp"
#include "util/Errors.hpp"
#include "util/Paths.hpp"

#include <tiny_gltf.h>
#include <algorithm>
#include <cstring>

namespace illum {

namespace {

namespace fs = std::filesystem;

// tinygltf's decoding of a URI into a file name (its dlib::urldecode: %XX and '+').
std::string decodeUri(const std::string& uri) {
  std::string out;
  auto hex = [](char c) {
    return c >= '0' && c <= '9'   ? c - '0'
           : c >= 'a' && c <= 'f' ? c - 'a' + 10
           : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                  : 0;
  };
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '+')
      out += ' ';
    else if (uri[i] == '%' && i + 2 < uri.size())
      out += static_cast<char>(hex(uri[i + 1]) << 4 | hex(uri[i + 2])), i += 2;
    else
      out += uri[i];
  }
  return out;
}

// A data URI that tinygltf decodes in place; any other "data:..." it would read as a file name.
bool isDataUri(const std::string& uri, bool image) {
  const std::vector<std::string> media =
      image ? std::vector<std::string>{"image/png", "image/jpeg"}
            : std::vector<std::string>{"application/octet-stream", "application/gltf-buffer"};
  return std::any_of(media.begin(), media.end(), [&](const std::string& m) {
    return uri.rfind("data:" + m + ";base64,", 0) == 0;
  });
}

// Every file "exists": readFile then says why one cannot be read (missing, outside the folder, too
// large), and tinygltf never falls back to looking for it in the working folder.
bool fileExists(const std::string&, void*) { return true; }

std::string expandPath(const std::string& path, void*) { return path; }

// Reads the file the URI names, after problem() (and the byte budget) allowed it: the file checked,
// with dot segments resolved as RFC 3986 resolves them, is the file opened.
bool readFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
              void* user) {
  auto& files = *static_cast<GltfFiles*>(user);
  std::uint64_t size = 0;
  std::string problem = files.problem(path, size);
  try {
    if (problem.empty()) {
      files.budget().bytes(size, "'" + path + "'");
      const std::string bytes = readInputFile(canonicalPath(path), size);
      out->assign(bytes.begin(), bytes.end());
    }
  } catch (const std::exception& e) {
    problem = e.what();
  }
  if (!problem.empty()) return files.refuse(problem, err);
  files.inputs().push_back(canonicalPath(path));
  return true;
}

bool refuseWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "illum never writes through the glTF loader\n";
  return false;
}

// The image's header, checked (PNG or JPEG, its size, data that can hold it) and charged to the
// budget; the encoded bytes are kept, decoded later and only if a material reads the image
// (convertTextures). tinygltf never decodes an image itself.
bool loadImage(tinygltf::Image* image, int index, std::string* err, std::string*, int, int,
               const unsigned char* bytes, int size, void* user) {
  auto& files = *static_cast<GltfFiles*>(user);
  const std::string what = "image " + std::to_string(index);
  if (!files.sampled(index)) return true;  // never read, so neither judged nor kept
  try {
    if (const std::string mime = files.mimeType(index);
        !mime.empty() && mime != "image/png" && mime != "image/jpeg")
      throw Error("its mimeType is " + excerpt(mime) +
                  "; glTF 2.0 images are image/png or image/jpeg");
    const std::span<const std::uint8_t> data(bytes, static_cast<std::size_t>(std::max(size, 0)));
    const ImageHeader header = readImageHeader(data, limits::kTextureSide);
    if (files.firstUse(index))
      files.budget().texels(
          static_cast<std::uint64_t>(header.width) * static_cast<std::uint64_t>(header.height),
          what + " texels");
    image->image.assign(data.begin(), data.end());
    image->width = header.width, image->height = header.height;
    image->component = header.channels, image->bits = 8;
    image->as_is = true;
    return true;
  } catch (const std::exception& e) {
    const std::string why = e.what();
    return files.refuse(why.rfind(what, 0) == 0 ? why : what + ": " + why, err);
  }
}

}  // namespace

GltfFiles::GltfFiles(const fs::path& gltf, const nlohmann::json& root, SceneBudget& budget,
                     std::vector<fs::path>& inputs)
    : folder_(canonicalPath(gltf).parent_path()), budget_(budget), inputs_(inputs) {
  if (!root.is_object()) return;
  if (root.contains("images") && root["images"].is_array())
    for (const auto& image : root["images"]) {
      auto text = [&](const char* key) {
        return image.is_object() && image.contains(key) && image[key].is_string()
                   ? image[key].get<std::string>()
                   : std::string();
      };
      imageUris_.push_back(text("uri"));
      mimeTypes_.push_back(text("mimeType"));
    }
  sampled_.resize(imageUris_.size());
  if (root.contains("textures") && root["textures"].is_array())
    for (const auto& t : root["textures"])
      if (t.is_object() && t.contains("source") && t["source"].is_number_unsigned() &&
          t["source"].get<std::uint64_t>() < sampled_.size())
        sampled_[t["source"].get<std::size_t>()] = true;
  // A URI is relative to the glTF file (RFC 3986): tinygltf would join an absolute path or another
  // scheme to the folder; say what it is instead.
  for (const char* array : {"buffers", "images"})
    if (root.contains(array) && root[array].is_array())
      for (const auto& item : root[array]) {
        const std::string uri = item.is_object() && item.contains("uri") && item["uri"].is_string()
                                    ? item["uri"].get<std::string>()
                                    : "";
        const auto colon = uri.find(':'), slash = uri.find('/');
        if (uri.rfind("data:", 0) == 0 && !isDataUri(uri, array == std::string("images")))
          throw Error(std::string(array) + " uri " + excerpt(uri) +
                      " is not a data URI illum decodes (data:MEDIA;base64, with MEDIA " +
                      (array == std::string("images") ? "image/png or image/jpeg"
                                                      : "application/octet-stream or "
                                                        "application/gltf-buffer") +
                      ")");
        if (uri.rfind("data:", 0) != 0 &&
            (uri.starts_with('/') || (colon != std::string::npos && colon < slash)))
          throw Error(std::string(array) + " uri " + excerpt(uri) +
                      " is not a path relative to the glTF file (illum reads only those)");
      }
  if (!root.contains("buffers") || !root["buffers"].is_array()) return;
  for (const auto& buffer : root["buffers"]) {
    if (!buffer.is_object() || !buffer.contains("uri") || !buffer["uri"].is_string() ||
        !buffer.contains("byteLength") || !buffer["byteLength"].is_number_unsigned())
      continue;
    const std::string uri = buffer["uri"].get<std::string>();
    if (uri.rfind("data:", 0) == 0) continue;
    bufferBytes_[canonicalPath(folder_ / decodeUri(uri))] =
        buffer["byteLength"].get<std::uint64_t>();
  }
}

std::string GltfFiles::problem(const std::string& path, std::uint64_t& size) const {
  if (path.find('\0') != std::string::npos)
    return "a URI decodes to a path holding a NUL byte ('" + path.substr(0, path.find('\0')) +
           "...')";
  const fs::path file = canonicalPath(path);
  std::string why = inputFileProblem(file, limits::kFileBytes, size);
  if (why.empty()) {
    const auto it = bufferBytes_.find(file);
    if (it != bufferBytes_.end() && it->second != size)
      why = std::to_string(size) + " bytes, but its buffer's byteLength is " +
            std::to_string(it->second);
  }
  return why.empty() ? why : "cannot read '" + path + "': " + why;
}

bool GltfFiles::firstUse(int index) {
  const auto i = static_cast<std::size_t>(index);
  return i >= imageUris_.size() || imageUris_[i].empty() ||
         chargedUris_.insert(imageUris_[i]).second;
}

bool GltfFiles::refuse(const std::string& why, std::string* err) {
  if (err) *err += why + "\n";
  if (refusal_.empty()) refusal_ = why;
  return false;
}

void GltfFiles::install(tinygltf::TinyGLTF& loader) {
  loader.SetFsCallbacks({&fileExists, &expandPath, &readFile, &refuseWrite, this});
  loader.SetImageLoader(&loadImage, this);
}

std::string gltfJson(const std::string& bytes, bool binary) {
  if (!binary) return bytes;
  // GLB: 12-byte header, then chunk 0 = {uint32 length, uint32 type 'JSON', data}.
  if (bytes.size() < 20) return {};
  std::uint32_t length = 0, type = 0;
  std::memcpy(&length, bytes.data() + 12, 4);
  std::memcpy(&type, bytes.data() + 16, 4);
  if (type != 0x4E4F534A || length > bytes.size() - 20) return {};
  return bytes.substr(20, length);
}

}  // namespace illum
