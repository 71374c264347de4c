#include "image/Image.hpp"

#include "util/Errors.hpp"
#include "util/OutputFiles.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <cmath>

namespace illum {

namespace {

// Encodes in memory: OutputFiles alone creates files, so none is ever opened by name through a
// link.
template <class T>
std::string encode(const Image<T>& image, const char* format, OIIO::TypeDesc pixelType,
                   OIIO::TypeDesc fileType) {
  std::vector<unsigned char> bytes;
  OIIO::Filesystem::IOVecOutput memory(bytes);
  auto out = OIIO::ImageOutput::create(format);
  if (!out) throw Error(std::string("no image writer for ") + format);
  out->set_ioproxy(&memory);
  OIIO::ImageSpec spec(image.width, image.height, 3, fileType);
  if (!out->open(format, spec) || !out->write_image(pixelType, image.rgb.data()) || !out->close())
    throw Error(std::string("cannot encode the image as ") + format + ": " + out->geterror());
  return {bytes.begin(), bytes.end()};
}

}  // namespace

std::string encodePng(const LdrImage& image) {
  return encode(image, "png", OIIO::TypeDesc::UINT8, OIIO::TypeDesc::UINT8);
}

std::string encodeExr(const HdrImage& image) {
  HdrImage clean = image;
  for (float& v : clean.rgb)
    v = std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 65504.0f);  // half's largest
  return encode(clean, "exr", OIIO::TypeDesc::FLOAT, OIIO::TypeDesc::HALF);
}

void writePng(const LdrImage& image, const std::filesystem::path& file) {
  OutputFiles out;
  out.write(file, encodePng(image));
  out.commit();
}

LdrImage readPng(const std::filesystem::path& file) {
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) throw Error("cannot read '" + file.string() + "': " + OIIO::geterror());
  const auto& spec = in->spec();
  LdrImage image{spec.width, spec.height, {}};
  std::vector<std::uint8_t> all(static_cast<std::size_t>(spec.width) * spec.height *
                                spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, all.data()))
    throw Error("cannot read '" + file.string() + "': " + in->geterror());
  image.rgb.resize(static_cast<std::size_t>(spec.width) * spec.height * 3);
  for (std::size_t i = 0; i < image.rgb.size() / 3; ++i)
    for (int c = 0; c < 3; ++c)
      image.rgb[i * 3 + c] = all[i * spec.nchannels + std::min(c, spec.nchannels - 1)];
  return image;
}

}  // namespace illum
