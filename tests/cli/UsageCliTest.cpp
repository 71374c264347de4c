// The program's usage as a user meets it: every usage error exits 2 with a message that says what
// is wrong (and the nearest option for a misspelt one) and where the usage is, never the whole
// synopsis; and the synopsis docs/usage.md shows is --help's.
#include "support/Cli.hpp"
#include "support/Models.hpp"

#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace illum::test {
namespace {

const std::string kBox = quote(testData("gltf/Box/glTF/Box.gltf").string());

TEST(UsageCliTest, UsageErrorsExitTwoAndSayWhatIsWrong) {
  EXPECT_EQ(illum("").status, 2);
  EXPECT_EQ(illum("--help").status, 0);
  const std::pair<const char*, const char*> cases[] = {
      {"frobnicate", "unknown command"},
      {"render", "one SCENE"},
      {"render BOX", "needs -o"},
      {"render BOX -o out.jpg", ".png or .exr"},
      {"render BOX -o x.png --size 0x10", "--size"},
      {"render BOX -o x.png --size 640", "WxH"},
      {"render BOX -o x.png --path sideways", "--path must be deferred|forward"},
      {"render BOX -o x.png --model lambert", "--model"},
      {"render BOX -o x.png --view bogus", "--view must be"},
      {"render BOX -o x.png --tonemap filmic", "--tonemap"},
      {"render BOX -o x.png --exposure -1", "--exposure"},
      {"render BOX -o x.png --cutoff 0", "--cutoff"},
      {"render BOX -o x.png --ambient 1,2", "R,G,B"},
      {"render BOX -o x.png --context vulkan", "--context"},
      {"render BOX -o x.png --hdr rgb8", "--hdr must be rgba16f|rgba32f|r11g11b10f"},
      {"render BOX -o x.png --lighting forward+",
       "--lighting must be auto|volumes|fullscreen|tiled|clustered"},
      {"render BOX -o x.png --path forward --view normal", "needs --path deferred"},
      // options that would do nothing are refused, not ignored
      {"render BOX -o x.png --path forward --lighting tiled", "--lighting is for the G-buffer"},
      {"render BOX -o x.png --path gouraud --normals oct16", "--normals is for the G-buffer"},
      {"render BOX -o x.png --path gouraud-flat --full-gbuffer", "needs --path deferred"},
      {"render BOX -o x.png --fps 30", "--fps goes with --frames"},
      {"render BOX -o x.exr --view albedo", "write it to a .png"},
      {"render BOX -o x.png --size 32768x32768", "largest texture"},
      {"render BOX -o x.png --size 100000x100000",
       "--size width expects a whole number in [1, 65536]"},
      {"render BOX -o x.png --size 0x0",
       "--size width expects a whole number in [1, 65536], got '0'"},
      {"info", "one SCENE"},
      {"info BOX --bogus", "unknown option"},
      {"render BOX -o x.png --sise 3x3", "unknown option '--sise' (did you mean --size?)"},
      {"render BOX -o x.png --shadow-pfc 3", "(did you mean --shadow-pcf?)"},
  };
  for (const auto& [args, message] : cases) {
    std::string a = args;
    if (const auto pos = a.find("BOX"); pos != std::string::npos) a.replace(pos, 3, kBox);
    const Outcome r = illum(a + " ");
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
    // the error and where the usage is, not the whole synopsis
    EXPECT_EQ(r.output.find("usage:"), std::string::npos) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("illum --help prints the usage"), std::string::npos) << args;
  }
}

// docs/usage.md's synopsis is --help's, line for line, so that neither lists an option the other
// lacks.
TEST(UsageCliTest, TheDocsSynopsisIsTheHelp) {
  const Outcome help = illum("--help");
  ASSERT_EQ(help.status, 0);
  std::istringstream printed(help.output);
  std::string line, fromHelp, fromDocs;
  while (std::getline(printed, line))
    if (line.rfind("  ", 0) == 0) fromHelp += line.substr(2) + "\n";
  std::ifstream docs(std::filesystem::path(ILLUM_SOURCE_DIR) / "docs/usage.md");
  bool inside = false;
  while (std::getline(docs, line)) {
    if (line == "```") {
      if (inside) break;
      inside = true;
    } else if (inside) {
      fromDocs += line + "\n";
    }
  }
  EXPECT_GT(fromHelp.size(), 1000u);
  EXPECT_EQ(fromDocs, fromHelp);
}

}  // namespace
}  // namespace illum::test
