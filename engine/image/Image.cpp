#include "image/Image.hpp"

#include "util/Errors.hpp"

#include <OpenImageIO/imageio.h>
#include <cmath>

namespace illum {

namespace {

template <class T>
void write(const Image<T>& image, const std::filesystem::path& file, OIIO::TypeDesc pixelType, OIIO::TypeDesc fileType) {
  const std::filesystem::path temp = file.string() + ".partial" + file.extension().string();
  auto out = OIIO::ImageOutput::create(file.string());
  if (!out) throw Error("cannot write '" + file.string() + "': no image writer for " + file.extension().string());
  OIIO::ImageSpec spec(image.width, image.height, 3, fileType);
  if (!out->open(temp.string(), spec) || !out->write_image(pixelType, image.rgb.data()) || !out->close()) {
    const std::string why = out->geterror();
    std::error_code ec;
    std::filesystem::remove(temp, ec);
    throw Error("cannot write '" + file.string() + "': " + why);
  }
  std::error_code ec;
  std::filesystem::rename(temp, file, ec);
  if (ec) {
    std::filesystem::remove(temp, ec);
    throw Error("cannot write '" + file.string() + "': " + ec.message());
  }
}

}  // namespace

void writePng(const LdrImage& image, const std::filesystem::path& file) {
  write(image, file, OIIO::TypeDesc::UINT8, OIIO::TypeDesc::UINT8);
}

void writeExr(const HdrImage& image, const std::filesystem::path& file) {
  HdrImage clean = image;
  for (float& v : clean.rgb) v = std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 65504.0f);  // half's largest
  write(clean, file, OIIO::TypeDesc::FLOAT, OIIO::TypeDesc::HALF);
}

LdrImage readPng(const std::filesystem::path& file) {
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) throw Error("cannot read '" + file.string() + "': " + OIIO::geterror());
  const auto& spec = in->spec();
  LdrImage image{spec.width, spec.height, {}};
  std::vector<std::uint8_t> all(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, all.data()))
    throw Error("cannot read '" + file.string() + "': " + in->geterror());
  image.rgb.resize(static_cast<std::size_t>(spec.width) * spec.height * 3);
  for (std::size_t i = 0; i < image.rgb.size() / 3; ++i)
    for (int c = 0; c < 3; ++c) image.rgb[i * 3 + c] = all[i * spec.nchannels + std::min(c, spec.nchannels - 1)];
  return image;
}

}  // namespace illum
