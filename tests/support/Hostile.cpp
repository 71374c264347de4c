#include "support/Hostile.hpp"

#include "support/Files.hpp"
#include "support/Models.hpp"

#include <unistd.h>
#include <zlib.h>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>

namespace illum::test {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const fs::path kDir = fs::path(ILLUM_TEST_OUTPUT) / "hostile";

std::string readAll(const fs::path& file) { return contents(file); }

// Written beside and renamed into place: ctest runs test processes side by side, and one must never
// read a file another is rewriting.
void writeAll(const fs::path& file, const std::string& bytes) {
  const fs::path temp = file.string() + ".tmp" + std::to_string(::getpid());
  std::ofstream(temp, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  fs::rename(temp, file);
}

void fill(std::string& buffer, std::size_t offset, std::size_t length, const void* value,
          std::size_t size) {
  for (std::size_t at = offset; at + size <= offset + length; at += size)
    std::memcpy(buffer.data() + at, value, size);
}

// Stands for [[[...]]] 100,000 deep, written into the text by mutatedBox (serialising that deep a
// value would overflow the test's own stack).
const std::string kDeep = "@deep-array@";
json nested() { return kDeep; }

constexpr std::size_t kPositions = 288;

// A PNG signature and IHDR chunk claiming width x height RGB8: all an image decoder reads for its
// size.
std::string pngHeader(std::uint32_t width, std::uint32_t height) {
  std::string png("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR", 16);
  for (std::uint32_t v : {width, height})
    for (int shift = 24; shift >= 0; shift -= 8) png += static_cast<char>((v >> shift) & 0xff);
  png += std::string("\x08\x02\0\0\0\0\0\0\0",
                     9);  // 8 bits, RGB, deflate, no filter, no interlace, CRC
  return png;
}  // BoxTextured0.bin: 24 x vec3 normals, then 24 x vec3 positions

}  // namespace

fs::path mutatedBox(const std::string& name, const std::function<void(json&)>& edit,
                    const std::function<void(std::string&)>& bytes) {
  const fs::path source = testData("gltf/BoxTextured/glTF");
  const fs::path dir = kDir / name;
  fs::create_directories(dir);
  json gltf = json::parse(readAll(source / "BoxTextured.gltf"));
  if (edit) edit(gltf);
  std::string buffer = readAll(source / "BoxTextured0.bin");
  if (bytes) bytes(buffer);
  writeAll(dir / "BoxTextured0.bin", buffer);
  writeAll(dir / "CesiumLogoFlat.png", readAll(source / "CesiumLogoFlat.png"));
  writeAll(dir / "huge.png", pngHeader(20000, 100));
  const fs::path file = dir / (name + ".gltf");
  std::string text = gltf.dump(1);
  if (const auto at = text.find("\"" + kDeep + "\""); at != std::string::npos)
    text.replace(at, kDeep.size() + 2, std::string(100000, '[') + std::string(100000, ']'));
  writeAll(file, text);
  return file;
}

namespace {

// Accessor `index` asks for `count` zeros (no bufferView: zero-filled, glTF 3.6.2.3).
std::function<void(json&)> zeroFilled(int index, std::uint64_t count) {
  return [=](json& j) {
    j["accessors"][index].erase("bufferView");
    j["accessors"][index].erase("byteOffset");  // zeros have no offset
    j["accessors"][index]["count"] = count;
  };
}

void withLight(json& j, const json& light) {
  j["extensionsUsed"] = {"KHR_lights_punctual"};
  j["extensions"]["KHR_lights_punctual"]["lights"] = {light};
  j["nodes"][1]["extensions"]["KHR_lights_punctual"]["light"] = 0;
}

}  // namespace

void withCamera(json& j, double znear, double zfar) {
  j["cameras"] = {{{"type", "perspective"},
                   {"perspective", {{"yfov", 0.8}, {"znear", znear}, {"zfar", zfar}}}}};
  j["nodes"].push_back({{"camera", 0}, {"translation", {0, 0, 5}}});
  j["scenes"][0]["nodes"].push_back(j["nodes"].size() - 1);
}

namespace {

HostileCase make(const std::string& name, const std::string& fault,
                 const std::function<void(json&)>& edit,
                 const std::function<void(std::string&)>& bytes = {}) {
  return {name, mutatedBox(name, edit, bytes), fault};
}

// The model's image replaced by `bytes`.
HostileCase withImage(const std::string& name, const std::string& fault, const std::string& bytes) {
  HostileCase c = make(name, fault, [](json& j) { j["images"][0]["uri"] = "image.bin"; });
  writeAll(c.file.parent_path() / "image.bin", bytes);
  return c;
}

// Little-endian 16-bit values, as TGA, BMP and GIF headers hold their sizes.
std::string le16(unsigned v) { return {static_cast<char>(v & 0xff), static_cast<char>(v >> 8)}; }

// Headers that claim 16384 x 16384 pixels over a few dozen bytes, in formats glTF does not allow.
std::string tgaHeader() {
  return std::string("\0\0\x02\0\0\0\0\0\0\0\0\0", 12) + le16(16384) + le16(16384) + "\x18\0";
}
std::string bmpHeader() {
  std::string h = "BM" + std::string(16, '\0') + le16(16384) + std::string(2, '\0') + le16(16384);
  return h + std::string(54 - h.size(), '\0');
}
std::string gifHeader() {
  return "GIF89a" + le16(16384) + le16(16384) + std::string(35 - 10, '\0');
}
// A PNG of width x height RGB8 whose IDAT holds `raw` deflated (rows the header need not back).
std::string pngWith(std::uint32_t width, std::uint32_t height, const std::string& raw) {
  auto chunk = [](const std::string& type, const std::string& data) {
    std::string c;
    for (int shift = 24; shift >= 0; shift -= 8)
      c += static_cast<char>((data.size() >> shift) & 0xff);
    const std::string body = type + data;
    const auto crc =
        crc32(0, reinterpret_cast<const Bytef*>(body.data()), static_cast<uInt>(body.size()));
    c += body;
    for (int shift = 24; shift >= 0; shift -= 8) c += static_cast<char>((crc >> shift) & 0xff);
    return c;
  };
  std::string packed(compressBound(static_cast<uLong>(raw.size())), '\0');
  uLongf size = static_cast<uLongf>(packed.size());
  compress(reinterpret_cast<Bytef*>(packed.data()), &size,
           reinterpret_cast<const Bytef*>(raw.data()), static_cast<uLong>(raw.size()));
  packed.resize(size);
  return pngHeader(width, height) + chunk("IDAT", packed) + chunk("IEND", "");
}

// A baseline JPEG frame header (SOF0) claiming 16384 x 16384 YCbCr 4:2:0, padded to 694 bytes.
std::string lyingJpeg() {
  std::string j("\xff\xd8\xff\xc0\0\x11\x08\x40\0\x40\0\x03\x01\x22\0\x02\x11\x01\x03\x11\x01", 21);
  return j + std::string(694 - 2 - j.size(), '\0') + "\xff\xd9";
}

HostileCase raw(const std::string& name, const std::string& extension, const std::string& contents,
                const std::string& fault) {
  fs::create_directories(kDir / name);
  const fs::path file = kDir / name / (name + extension);
  writeAll(file, contents);
  return {name, file, fault};
}

}  // namespace

fs::path hostileBase() { return mutatedBox("original", {}); }

const std::vector<HostileCase>& hostileGltfCases() {
  static const std::vector<HostileCase> cases = [] {
    const std::string gltf = readAll(testData("gltf/BoxTextured/glTF/BoxTextured.gltf"));
    const std::string glb = readAll(testData("gltf/Box/glTF-Binary/Box.glb"));
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const std::uint16_t far = 60000;
    return std::vector<HostileCase>{
        raw("empty", ".gltf", "", "the file is empty"),
        raw("truncated-json", ".gltf", gltf.substr(0, gltf.size() / 2), "parse error"),
        raw("truncated-glb", ".glb", glb.substr(0, glb.size() * 3 / 5), "Invalid glTF binary"),
        raw("not-json", ".gltf", std::string("\x89PNG\r\n\x1a\n\0\0garbage", 18), "parse error"),
        make("short-buffer", "buffer", {}, [](std::string& b) { b.resize(400); }),
        make("missing-buffer", "nowhere.bin",
             [](json& j) { j["buffers"][0]["uri"] = "nowhere.bin"; }),
        make("garbage-data-uri", "Failed to decode",
             [](json& j) { j["buffers"][0]["uri"] = "data:application/octet-stream;base64,!!!"; }),
        make("missing-image", "nowhere.png': no such file",
             [](json& j) { j["images"][0]["uri"] = "nowhere.png"; }),
        make("accessor-past-its-view", "do not fit in bufferView",
             [](json& j) { j["accessors"][0]["count"] = 1000; }),
        make("huge-count", "more would pass the limit of 16777216",
             [](json& j) { j["accessors"][0]["count"] = 4294967295u; }),
        make("negative-count", "accessors[0].count",
             [](json& j) { j["accessors"][0]["count"] = -1; }),
        make("view-past-its-buffer", "bufferView",
             [](json& j) { j["bufferViews"][0]["byteOffset"] = 1000000000; }),
        make("float-indices", "indices",
             [](json& j) { j["accessors"][0]["componentType"] = 5126; }),
        make("indices-out-of-range", "out-of-range indices", {},
             [&](std::string& b) { fill(b, 768, 72, &far, sizeof far); }),
        make("nan-positions", "non-finite positions", {},
             [&](std::string& b) { fill(b, kPositions, 288, &nan, sizeof nan); }),
        make("bad-mesh-index", "mesh", [](json& j) { j["nodes"][1]["mesh"] = 7; }),
        // Bombs: a few hundred bytes that ask for gigabytes, refused from the counts before
        // allocating.
        make("deep-extras", "nested deeper than 64",
             [](json& j) { j["asset"]["extras"] = nested(); }),
        make("deep-material-extras", "nested deeper than 64",
             [](json& j) { j["materials"][0]["extras"] = nested(); }),
        make("zero-filled-accessor", "limit of 16777216", zeroFilled(2, 1u << 26)),
        make("sparse-accessor", "limit of 16777216",
             [](json& j) {
               zeroFilled(2, 1u << 28)(j);
               j["accessors"][2]["sparse"] = {
                   {"count", 1},
                   {"indices", {{"bufferView", 0}, {"componentType", 5123}}},
                   {"values", {{"bufferView", 0}}}};
             }),
        make("huge-image", "over the limit of 16384 texels a side",
             [](json& j) { j["images"][0]["uri"] = "huge.png"; }),
        // Files outside the model's folder.
        make("absolute-uri", "buffers uri '/etc/passwd' is not a path relative to the glTF file",
             [](json& j) { j["buffers"][0]["uri"] = "/etc/passwd"; }),
        make("file-scheme-uri", "images uri 'file:///etc/passwd' is not a path relative",
             [](json& j) { j["images"][0]["uri"] = "file:///etc/passwd"; }),
        make("climbing-uri", "/proc, not a scene's",
             [](json& j) {
               j["images"][0]["uri"] =
                   "../../../../../../../../../../../../../../proc/self/environ";
             }),
        make("buffer-size-mismatch", "but its buffer's byteLength is 60",
             [](json& j) {
               j["buffers"][0]["byteLength"] = 60;
               j["bufferViews"] = json::array();  // no view may reach past the 60 bytes either
             }),
        // Indices past int range wrap in tinygltf (2^32 + 1 becomes 1).
        make("wrapping-mesh-index", "nodes[1].mesh must be an integer in [0, 2147483647]",
             [](json& j) { j["nodes"][1]["mesh"] = 4294967297u; }),
        make("wrapping-mode", "mode must be an integer",
             [](json& j) { j["meshes"][0]["primitives"][0]["mode"] = 4294967296u; }),
        make("wrapping-material", "material must be an integer",
             [](json& j) { j["meshes"][0]["primitives"][0]["material"] = 4294967296u; }),
        make("wrapping-accessor", "attributes must be an object whose values",
             [](json& j) {
               j["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 4294967298u;
             }),
        make("wrapping-scene", "scene must be an integer",
             [](json& j) { j["scene"] = 4294967296u; }),
        make("wrapping-light", "KHR_lights_punctual.light must be an integer",
             [](json& j) {
               withLight(j, {{"type", "point"}});
               j["nodes"][1]["extensions"]["KHR_lights_punctual"]["light"] = 4294967296u;
             }),
        // KHR_lights_punctual properties of the wrong type would become defaults.
        make("light-intensity-string", "lights[0].intensity must be a number",
             [](json& j) {
               withLight(j, {{"type", "point"}, {"intensity", "20"}});
             }),
        make("light-colour-name", "lights[0].color must be an array of 3 numbers",
             [](json& j) {
               withLight(j, {{"type", "point"}, {"color", "red"}});
             }),
        make("light-casts-string", "extras.illum.castShadows must be true or false",
             [](json& j) {
               withLight(j, {{"type", "point"}, {"extras", {{"illum", {{"castShadows", "yes"}}}}}});
             }),
        make("light-colour-two", "lights[0].color must be an array of 3 numbers",
             [](json& j) {
               withLight(j, {{"type", "point"}, {"color", {1, 1}}});
             }),
        make("light-cone-string", "spot.outerConeAngle must be a number",
             [](json& j) {
               withLight(j, {{"type", "spot"}, {"spot", {{"outerConeAngle", "0.5"}}}});
             }),
        make("light-type-number", "lights[0].type must be one of directional point spot",
             [](json& j) {
               withLight(j, {{"type", 3}});
             }),
        make("translation-two", "nodes[1].translation must be an array of 3 numbers",
             [](json& j) {
               j["nodes"][1]["translation"] = {1, 2};
             }),
        // Cameras: a near plane with no depth precision left; values finite in double, degenerate
        // in float.
        make("camera-znear", "znear must be in [1e-6, 1e6]",
             [](json& j) { withCamera(j, 1e-8, 100.0); }),
        make("camera-yfov", "yfov must be in [1e-4, 3.14]",
             [](json& j) {
               withCamera(j, 0.1, 100.0);
               j["cameras"][0]["perspective"]["yfov"] = 1e-50;
             }),
        make("camera-zero-scale", "the camera has no direction",
             [](json& j) {
               withCamera(j, 0.1, 100.0);
               j["nodes"].back()["scale"] = {0, 0, 0};
             }),
        make("matrix-overflow", "node 0: its transform is not finite in single precision",
             [](json& j) { j["nodes"][0]["matrix"][0] = 1e308; }),
        // Counts and references checked before anything is read or reaches the GL.
        make("normal-count-bomb", "NORMAL has a different count than POSITION",
             zeroFilled(1, 1u << 28)),
        make("texcoord-count-bomb", "TEXCOORD_0 has a different count than POSITION",
             zeroFilled(3, 1u << 28)),
        make("sampler-wrap", "samplers[0].wrapS: 12345 is not a glTF sampler value",
             [](json& j) { j["samplers"][0]["wrapS"] = 12345; }),
        make("sampler-filter", "samplers[0].magFilter: 9984 is not a glTF sampler value",
             [](json& j) { j["samplers"][0]["magFilter"] = 9984; }),
        make("missing-sampler", "refers to sampler 5, which does not exist",
             [](json& j) { j["textures"][0]["sampler"] = 5; }),
        make("missing-normal-texture", "texture 7 does not exist",
             [](json& j) {
               j["materials"][0]["normalTexture"] = {{"index", 7}};
             }),
        make("missing-skin", "node 1 refers to a missing skin",
             [](json& j) { j["nodes"][1]["skin"] = 0; }),
        make("node-light-not-object", "nodes[1].extensions.KHR_lights_punctual must be an object",
             [](json& j) {
               withLight(j, {{"type", "point"}});
               j["nodes"][1]["extensions"]["KHR_lights_punctual"] = "x";
             }),
        make("asset-version-number", "asset.version must be a string",
             [](json& j) { j["asset"]["version"] = 2; }),
        // Image headers that lie, and formats glTF does not allow (they took 14-33 s and 2.6 GB).
        withImage("image-tga",
                  "image 0: neither PNG nor JPEG (a TGA has no signature): glTF 2.0 "
                  "images are PNG or JPEG",
                  tgaHeader()),
        withImage("image-bmp", "image 0: a BMP: glTF 2.0 images are PNG or JPEG", bmpHeader()),
        withImage("image-gif", "image 0: a GIF: glTF 2.0 images are PNG or JPEG", gifHeader()),
        withImage("image-lying-jpeg",
                  "image 0: its JPEG header claims 16384x16384 pixels, which take at least 786432 "
                  "bytes of image data encoded; the image has 0",
                  lyingJpeg()),
        withImage("image-lying-png",
                  "image 0: its PNG header claims 16000x16000 pixels, which take at least",
                  pngHeader(16000, 16000)),
        withImage("image-huge-png", "image 0: it is 30000x30000, over the limit of 16384 texels",
                  pngHeader(30000, 30000)),
        withImage("image-cut-png", "a PNG whose IHDR header is missing or cut short",
                  pngHeader(64, 64).substr(0, 20)),
        // Decompression bombs and padding: what counts is the image data, not the file's size.
        withImage("image-png-bomb",
                  "image 0: its PNG data is not valid zlib, or inflates past the 4 "
                  "bytes its 1x1 pixels take",
                  pngWith(1, 1, std::string(1 << 20, '\0'))),
        // Found by fuzzing: stb_image allocated an IDAT's claimed 2 GB before reading it.
        withImage("image-png-chunk-past-end",
                  "image 0: a PNG whose 'IDAT' chunk claims 2147483647 bytes, past the end of its",
                  pngHeader(64, 64) + std::string("\x7f\xff\xff\xffIDAT\x78\x01", 10)),
        withImage(
            "image-padded-png",
            "its PNG header claims 4096x4096 pixels, which take at least 48774 bytes of image "
            "data encoded; the image has 0",
            pngHeader(4096, 4096) + std::string("\0\x01\x86\xa0tEXt", 8) +
                std::string(100000, 'x') + "crc!"),
        withImage(
            "image-padded-jpeg",
            "its JPEG header claims 8192x8192 pixels, which take at least 131072 bytes of "
            "image data encoded; the image has 0",
            std::string("\xff\xd8\xff\xc0\0\x0b\x08\x20\0\x20\0\x01\x01\x11\0", 15) +
                [] {
                  std::string com;
                  for (int i = 0; i < 3; ++i)
                    com += std::string("\xff\xfe\xff\xff", 4) + std::string(65533, 'c');
                  return com;
                }() +
                "\xff\xd9"),
        make("image-mime-gif", "image 0: its mimeType is 'image/gif'",
             [](json& j) { j["images"][0]["mimeType"] = "image/gif"; }),
        make("light-type-case", "lights[0].type must be one of directional point spot, not 'Point'",
             [](json& j) {
               withLight(j, {{"type", "Point"}});
             }),
        make("accessor-offset-zeros", "accessors[2].byteOffset needs a bufferView",
             [](json& j) {
               j["accessors"][2].erase("bufferView");
               j["accessors"][2]["byteOffset"] = 12;
             }),
        make("image-data-uri-path", "images uri 'data:/../red.png' is not a data URI illum decodes",
             [](json& j) { j["images"][0]["uri"] = "data:/../red.png"; }),
        make("image-data-uri-gif", "is not a data URI illum decodes",
             [](json& j) { j["images"][0]["uri"] = "data:image/gif;base64,R0lGODlh"; }),
        // Zeros that no file pays for: six attributes of 2^24 with no bufferView took 2.7 GB.
        make("zero-filled-attributes",
             "(no bufferView: zeros): 201326592 more would pass the limit of 67108864",
             [](json& j) {
               for (int a : {1, 2, 3}) zeroFilled(a, 1u << 24)(j);
             }),
        // Input that glTF defines otherwise, once read as a default without a word.
        make("extension-number",
             "materials[0].pbrMetallicRoughness.baseColorTexture.extensions."
             "'KHR_texture_transform' must be an object",
             [](json& j) {
               j["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["extensions"] = {
                   {"KHR_texture_transform", 5}};
             }),
        make("material-extension-number",
             "materials[0].extensions.'KHR_materials_emissive_strength' must be an object",
             [](json& j) {
               j["materials"][0]["extensions"] = {{"KHR_materials_emissive_strength", 5}};
             }),
        make("alpha-mode-case",
             "materials[0].alphaMode must be one of OPAQUE MASK BLEND, not 'blend'",
             [](json& j) { j["materials"][0]["alphaMode"] = "blend"; }),
        make("alpha-cutoff-negative", "materials[0].alphaCutoff must be a number >= 0",
             [](json& j) { j["materials"][0]["alphaCutoff"] = -1; }),
        make("light-range-zero", "lights[0].range must be a number > 0",
             [](json& j) {
               withLight(j, {{"type", "point"}, {"range", 0}});
             }),
        make("sparse-count-wrap", "sparse.count must be an integer in [0, 2147483647]",
             [](json& j) {
               j["accessors"][2]["sparse"] = {
                   {"count", 4294967297u},
                   {"indices", {{"bufferView", 0}, {"componentType", 5123}}},
                   {"values", {{"bufferView", 0}}}};
             }),
        make("color-not-normalized",
             "COLOR_0 (accessor 4) must be VEC3 or VEC4 of floats or of normalized unsigned bytes",
             [](json& j) {
               j["accessors"].push_back(
                   {{"bufferView", 0}, {"componentType", 5121}, {"count", 24}, {"type", "VEC4"}});
               j["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] = 4;
             }),
        make("matrix-last-row", "nodes[0].matrix must be an affine TRS transform",
             [](json& j) { j["nodes"][0]["matrix"][15] = 0; }),
        raw("number-overflow", ".gltf",
            R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [1e309]}]})",
            "not valid JSON: number overflow"),
    };
  }();
  return cases;
}

}  // namespace illum::test
