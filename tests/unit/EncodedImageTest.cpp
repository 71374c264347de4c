// The image header checks (engine/image/EncodedImage): what glTF allows is read with the size its
// data decodes to, and what lies is refused before anything is allocated. The fuzzer's seeds in
// tests/fuzz/corpus-image (the lying headers of issue 21, and the fuzzer's findings: PNG chunks
// whose length runs past the file, for which stb_image allocated 2 GB) are refused or decode to
// their header's size.
#include "image/EncodedImage.hpp"
#include "image/Image.hpp"
#include "support/Files.hpp"
#include "support/Models.hpp"
#include "util/Errors.hpp"

#include <gtest/gtest.h>
#include <filesystem>

namespace illum::test {
namespace {

std::span<const std::uint8_t> bytesOf(const std::string& s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

std::string refusal(const std::string& bytes) {
  try {
    readImageHeader(bytesOf(bytes), 16384);
  } catch (const Error& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(EncodedImageTest, PngAndJpegAreReadWithTheSizeTheyDecodeTo) {
  LdrImage image{37, 21, std::vector<std::uint8_t>(37 * 21 * 3)};
  for (std::size_t i = 0; i < image.rgb.size(); ++i)
    image.rgb[i] = static_cast<std::uint8_t>(i * 7);
  const std::string png = encodePng(image);
  const ImageHeader h = readImageHeader(bytesOf(png), 16384);
  EXPECT_EQ(h.format, "PNG");
  EXPECT_EQ(h.width, 37);
  EXPECT_EQ(h.height, 21);
  const auto rgba = decodeRgba8(bytesOf(png));
  ASSERT_EQ(rgba.size(), 37u * 21u * 4u);
  EXPECT_EQ(rgba[4 * 5 + 1], image.rgb[3 * 5 + 1]);
  EXPECT_EQ(rgba[4 * 5 + 3], 255);  // no alpha: opaque
  const std::string jpeg =
      contents(testData("gltf/LightsPunctualLamp/glTF/material0_basecolor.jpeg"));
  const ImageHeader j = readImageHeader(bytesOf(jpeg), 16384);
  EXPECT_EQ(j.format, "JPEG");
  EXPECT_EQ(decodeRgba8(bytesOf(jpeg)).size(),
            static_cast<std::size_t>(j.width) * static_cast<std::size_t>(j.height) * 4);
  // The side limit is the caller's, said as a size.
  EXPECT_THROW(readImageHeader(bytesOf(png), 36), Error);
}

TEST(EncodedImageTest, HeadersTheDataCannotHoldAreRefused) {
  const std::string png = contents(std::filesystem::path(ILLUM_SOURCE_DIR) /
                                   "tests/fuzz/corpus-image/png-header-only-16000.png");
  EXPECT_NE(refusal(png).find("claims 16000x16000 pixels, which take at least 744201 bytes"),
            std::string::npos)
      << refusal(png);
  // A JPEG cut before its frame header, and one whose markers stop making sense.
  EXPECT_NE(refusal(std::string("\xff\xd8\xff\xe0\x00\x10JFIF", 10)).find("cut short"),
            std::string::npos);
  EXPECT_NE(refusal(std::string("\xff\xd8\xff\xe0\x00\x04\x00\x00\x12\x34\x00\x00", 12))
                .find("markers are malformed"),
            std::string::npos);
}

TEST(EncodedImageTest, TheFuzzSeedsAreRefusedOrDecodeToTheirHeadersSize) {
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(ILLUM_SOURCE_DIR) /
                                                           "tests/fuzz/corpus-image")) {
    SCOPED_TRACE(e.path().filename().string());
    ++files;
    const std::string bytes = contents(e.path());
    try {
      const ImageHeader h = readImageHeader(bytesOf(bytes), 16384);
      const auto rgba = decodeRgba8(bytesOf(bytes));
      EXPECT_EQ(rgba.size(),
                static_cast<std::size_t>(h.width) * static_cast<std::size_t>(h.height) * 4);
    } catch (const Error& err) {
      EXPECT_GT(std::string(err.what()).size(), 10u);
    }
  }
  EXPECT_GE(files, 8);
}

}  // namespace
}  // namespace illum::test
