#include "Arguments.hpp"
#include "util/Errors.hpp"

#include <gtest/gtest.h>

namespace illum::cli {
namespace {

TEST(ArgumentsTest, ParsesValuesFlagsAndPositionals) {
  const Arguments a(
      {"scene.gltf", "--size", "640x480", "--ambient", "0.1,0.2,0.3", "--json", "--cutoff", "0.01"},
      {"--size", "--ambient", "--cutoff"}, {"--json"});
  EXPECT_EQ(a.positional(), std::vector<std::string>{"scene.gltf"});
  EXPECT_EQ(*a.size("--size"), std::make_pair(640, 480));
  EXPECT_EQ(*a.triple("--ambient", 0.0, 1.0), glm::vec3(0.1f, 0.2f, 0.3f));
  EXPECT_FLOAT_EQ(*a.number("--cutoff", 0.0, 1.0), 0.01f);
  EXPECT_TRUE(a.flag("--json"));
  EXPECT_FALSE(a.value("--missing"));
}

TEST(ArgumentsTest, MalformedValuesAreUsageErrors) {
  const std::vector<std::string> valued = {"--size", "--ambient", "--exposure"};
  EXPECT_THROW(Arguments({"--bogus"}, valued, {}), UsageError);
  EXPECT_THROW(Arguments({"--size"}, valued, {}), UsageError);
  EXPECT_THROW(Arguments({"--size", "1x1", "--size", "2x2"}, valued, {}), UsageError);
  EXPECT_THROW(Arguments({"--size", "640"}, valued, {}).size("--size"), UsageError);
  EXPECT_THROW(Arguments({"--size", "64x4.5"}, valued, {}).size("--size"), UsageError);
  EXPECT_THROW(Arguments({"--ambient", "1,2"}, valued, {}).triple("--ambient", 0.0, 1.0),
               UsageError);
  EXPECT_THROW(Arguments({"--exposure", "nan"}, valued, {}).number("--exposure", 0.0, 1e6),
               UsageError);
  EXPECT_THROW(Arguments({"--exposure", "1e999"}, valued, {}).number("--exposure", 0.0, 1e6),
               UsageError);
}

}  // namespace
}  // namespace illum::cli
