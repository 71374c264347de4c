// The program's usage as a user meets it: every usage error exits 2 with a message that says what
// is wrong (and the nearest option for a misspelt one) and where the usage is, never the whole
// synopsis; and the synopsis and tables docs/usage.md shows are the program's own.
#include "support/Cli.hpp"
#include "support/Models.hpp"

#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <set>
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
      {"render BOX -o x.png --hdr rgb8", "--hdr must be auto|rgba16f|rgba32f|r11g11b10f"},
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

// docs/usage.md's synopsis and option tables are what the program prints (tools/make-usage.sh
// writes them): the block after each `<!-- illum ARGS -->` is `illum ARGS`'s output, so that
// neither lists an option, a choice or a default the other lacks. Every command has its table
// there.
TEST(UsageCliTest, TheDocsSynopsisAndTablesAreTheProgramsOwn) {
  std::ifstream docs(std::filesystem::path(ILLUM_SOURCE_DIR) / "docs/usage.md");
  std::vector<std::string> lines;
  for (std::string line; std::getline(docs, line);) lines.push_back(line);
  const std::string marker = "<!-- illum ";
  std::set<std::string> tables;
  int synopses = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].rfind(marker, 0) != 0) continue;
    const std::string args = lines[i].substr(marker.size(), lines[i].size() - marker.size() - 4);
    const Outcome printed = illum(args);
    ASSERT_EQ(printed.status, 0) << args;
    std::string fromDocs, fromProgram;
    std::istringstream out(printed.output);
    if (lines[i + 1] == "```") {  // the synopsis, without "usage:" and the indent
      ++synopses;
      for (std::size_t j = i + 2; j < lines.size() && lines[j] != "```"; ++j)
        fromDocs += lines[j] + "\n";
      for (std::string line; std::getline(out, line);)
        if (line.rfind("  ", 0) == 0) fromProgram += line.substr(2) + "\n";
      EXPECT_GT(fromProgram.size(), 1000u);
    } else {
      tables.insert(args);
      for (std::size_t j = i + 1; j < lines.size() && lines[j].rfind("|", 0) == 0; ++j)
        fromDocs += lines[j] + "\n";
      fromProgram = printed.output;
    }
    EXPECT_EQ(fromDocs, fromProgram)
        << "docs/usage.md differs from illum " << args << ": run tools/make-usage.sh";
  }
  EXPECT_EQ(synopses, 1);
  for (const char* command : {"render", "view", "info", "bench", "report"})
    EXPECT_TRUE(tables.count(std::string("help ") + command + " --markdown")) << command;
}

// `illum help COMMAND` and `illum COMMAND --help` print every option the command accepts, each of
// which parses (a row the parser did not know would be an unknown option).
TEST(UsageCliTest, HelpListsEachCommandsOptions) {
  const Outcome render = illum("render --help");
  ASSERT_EQ(render.status, 0) << render.output;
  EXPECT_EQ(render.output, illum("help render").output);
  for (const char* option :
       {"--size WxH", "--shadow-pcf 1|3|5", "--fps F", "-o OUT.png|OUT.exr", "(default: 1280x720)"})
    EXPECT_NE(render.output.find(option), std::string::npos) << option;
  const Outcome view = illum("help view");
  EXPECT_NE(view.output.find("--screenshot-ui OUT.png"), std::string::npos);
  EXPECT_NE(view.output.find("frame options of render"), std::string::npos);
  EXPECT_EQ(illum("help frobnicate").status, 2);
  EXPECT_EQ(illum("help render extra").status, 2);
}

}  // namespace
}  // namespace illum::test
