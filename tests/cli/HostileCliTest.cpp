// The program as an attacker and a careless user run it: output files that must not be written
// (links, read-only files, the scene's own inputs, directories), paths a shell must never see, work
// that fails half way, absurd numbers, and names and files of every kind.
#include "image/Image.hpp"
#include "support/Cli.hpp"
#include "support/Files.hpp"
#include "support/Hostile.hpp"
#include "support/Models.hpp"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

namespace illum::test {
namespace {

namespace fs = std::filesystem;

const std::string kBox = quote(testData("gltf/Box/glTF/Box.gltf").string());
const std::string kSample = quote(sample("spot_and_sun.gltf").string());
const std::string kSamples = " --samples " + quote(std::string(ILLUM_SOURCE_DIR) + "/samples");
const std::string kTinyBench =
    " --techniques forward --lights 2 --sizes 16x16 --frames 1 --warmup 0";

fs::path scratch(const std::string& name) { return freshFolder(fs::path("hostile-cli") / name); }

void write(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
}

// Every file under `dir`, for "nothing else was written".
std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    names.push_back(e.path().lexically_relative(dir).string());
  std::sort(names.begin(), names.end());
  return names;
}

bool says(const Outcome& r, const std::string& text) {
  return r.output.find(text) != std::string::npos;
}

// The plot script ran through std::system with the paths pasted in: a quote in a name ran a
// command.
TEST(HostileCliTest, OutputPathsNeverReachAShell) {
  const auto dir = scratch("shell");
  const std::string json = "it's.json", plot = "p'; touch PWNED; echo '.png";
  const Outcome r = run("cd " + quote(dir.string()) + " && " + ILLUM_BINARY + " 2>&1 bench " +
                        kSample + " --json " + quote(json) + " --plot " + quote(plot) + kTinyBench);
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir / "PWNED"));
  EXPECT_TRUE(fs::exists(dir / json));
  EXPECT_GT(readPng(dir / plot).width, 100);
  EXPECT_EQ(listing(dir), (std::vector<std::string>{json, plot}));
}

// The old temporary name (OUT.png.partial.png) was predictable and opened through a link: a link
// planted there by another user made root overwrite the link's target.
TEST(HostileCliTest, OutputsNeverFollowOrReplaceSymbolicLinks) {
  const auto dir = scratch("links");
  write(dir / "victim", "precious");
  fs::create_symlink(dir / "victim", dir / "out.png.partial.png");
  fs::create_symlink(dir / "victim", dir / "link.png");
  Outcome r = illum("render " + kBox + " --size 8x8 -o " + quote((dir / "out.png").string()));
  ASSERT_EQ(r.status, 0) << r.output;
  r = illum("render " + kBox + " --size 8x8 -o " + quote((dir / "link.png").string()));
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(says(r, "link.png': it is a symbolic link")) << r.output;
  EXPECT_EQ(contents(dir / "victim"), "precious");
  EXPECT_TRUE(fs::is_symlink(dir / "link.png"));
  EXPECT_EQ(listing(dir), (std::vector<std::string>{"link.png", "out.png", "out.png.partial.png",
                                                    "victim"}));  // no temporary left
}

TEST(HostileCliTest, ReadOnlyFilesAndDirectoriesAreNotReplaced) {
  const auto dir = scratch("readonly");
  write(dir / "kept.png", "mine");
  fs::permissions(dir / "kept.png",
                  fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  Outcome r = illum("render " + kBox + " --size 8x8 -o " + quote((dir / "kept.png").string()));
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(says(r, "kept.png': permission denied (the file is read-only)")) << r.output;
  EXPECT_EQ(contents(dir / "kept.png"), "mine");
  EXPECT_EQ(fs::status(dir / "kept.png").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  fs::create_directories(dir / "folder.png");
  r = illum("render " + kBox + " --size 8x8 -o " + quote((dir / "folder.png").string()));
  EXPECT_EQ(r.status, 1);
  // was "cannot write 'dir.png': Success"
  EXPECT_TRUE(says(r, "folder.png': it is a directory")) << r.output;
}

// -o naming a texture of the scene replaced the texture with the render.
TEST(HostileCliTest, AnOutputNeverReplacesOneOfTheScenesInputs) {
  const auto model = hostileBase();
  const auto texture = model.parent_path() / "CesiumLogoFlat.png";
  fs::permissions(texture, fs::perms::owner_write,
                  fs::perm_options::add);  // writable: only being an input protects it
  const std::string before = contents(texture);
  Outcome r =
      illum("render " + quote(model.string()) + " --size 8x8 -o " + quote(texture.string()));
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(says(r, "CesiumLogoFlat.png': it is one of the command's inputs")) << r.output;
  EXPECT_EQ(contents(texture), before);
  // Through a scene file, and through another spelling of the same file.
  write(model.parent_path() / "box.scene.json", R"({"objects": [{"gltf": "original.gltf"}]})");
  r = illum("render " + quote((model.parent_path() / "box.scene.json").string()) +
            " --size 8x8 -o " + quote((model.parent_path() / "." / "CesiumLogoFlat.png").string()));
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(says(r, "one of the command's inputs")) << r.output;
  EXPECT_EQ(contents(texture), before);
}

// Every output path is checked before the work; a failure removes what was written.
TEST(HostileCliTest, AFailedCommandLeavesNoPartialOutput) {
  const auto dir = scratch("partial");
  fs::create_directories(dir / "seq_0002.png");  // the third frame cannot be written
  Outcome r =
      illum("render " + kBox + " --size 8x8 --frames 3 -o " + quote((dir / "seq.png").string()));
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(says(r, "seq_0002.png': it is a directory")) << r.output;
  EXPECT_EQ(listing(dir), std::vector<std::string>{"seq_0002.png"});
  // bench: an impossible --md or --json fails before any configuration runs, and leaves no JSON.
  r = illum("bench " + kSample + " --json " + quote((dir / "b.json").string()) +
            " --md /nonexistent/x.md" + kTinyBench);
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(says(r, "cannot write '/nonexistent/x.md': no such folder")) << r.output;
  r = illum("bench " + kSample +
            " --json /nonexistent/dir/b.json --lights 1,2,4,8,16,32,64,128 --frames 10000");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(says(r, "cannot write '/nonexistent/dir/b.json': no such folder")) << r.output;
  EXPECT_EQ(listing(dir), std::vector<std::string>{"seq_0002.png"});
  // report: report.md cannot be written after 30 images were; none of them stays, nor their folder.
  fs::create_directories(dir / "report.md");
  r = illum("report " + quote(dir.string()) + " --samples " +
            quote(std::string(ILLUM_SOURCE_DIR) + "/samples"));
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(says(r, "report.md': it is a directory")) << r.output;
  EXPECT_EQ(listing(dir), (std::vector<std::string>{"report.md", "seq_0002.png"}));
}

// view --screenshot is an output like render -o: checked first, .png or .exr, and .exr is radiance.
TEST(HostileCliTest, ScreenshotsAreCheckedAndExrHoldsRadiance) {
  const auto dir = scratch("screenshot");
  for (const char* name : {"shot.jpg", "shot.tif", "shot"}) {
    const Outcome r =
        illum("view " + kSample + " --frames 1 --screenshot " + quote((dir / name).string()));
    EXPECT_EQ(r.status, 2) << name;
    EXPECT_TRUE(says(r, "--screenshot must name a .png or .exr file")) << r.output;
  }
  Outcome r = illum("view " + kSample + " --frames 1 --screenshot /nonexistent/shot.png");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(says(r, "no such folder")) << r.output;  // before any window opened
  const auto shot = dir / "shot.exr", rendered = dir / "render.exr";
  r = run(kDriverLeaksIgnored + "xvfb-run -a -s '-screen 0 640x480x24' " + ILLUM_BINARY + " view " +
          kSample + " --size 32x24 --frames 2 --exposure 0.25 --screenshot " +
          quote(shot.string()) + " 2>&1");
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_EQ(illum("render " + kSample + " --size 32x24 -o " + quote(rendered.string())).status, 0);
  auto pixels = [](const fs::path& file) {
    auto in = OIIO::ImageInput::open(file.string());
    std::vector<float> v(static_cast<std::size_t>(in->spec().image_pixels()) *
                         in->spec().nchannels);
    in->read_image(0, 0, 0, in->spec().nchannels, OIIO::TypeDesc::FLOAT, v.data());
    return v;
  };
  const auto a = pixels(shot), b = pixels(rendered);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_GT(*std::max_element(a.begin(), a.end()),
            1.0f);  // radiance, not 8-bit values, and not exposed
  for (std::size_t i = 0; i < a.size(); ++i)
    ASSERT_NEAR(a[i], b[i], 1e-2f * std::max(1.0f, b[i])) << i;
}

// Each rendered black or ran a wrong count before: every number is parsed whole and checked against
// the range its option states.
TEST(HostileCliTest, NumbersOutsideTheirRangeAreUsageErrors) {
  const std::pair<std::string, std::string> cases[] = {
      {"render BOX -o x.png --time 1e38",
       "--time expects a number in [-1000000000, 1000000000], got '1e38'"},
      {"render BOX -o x.png --fps 1e-45", "--fps expects a number in [0.001, 10000], got '1e-45'"},
      {"render BOX -o x.png --frames 1.9",
       "--frames expects a whole number in [1, 100000], got '1.9'"},
      {"render BOX -o x.png --exposure 1e30",
       "--exposure expects `auto` or a number in [0, 1000000], got '1e30'"},
      {"render BOX -o x.png --size 160x90junk",
       "--size height expects a whole number in [1, 65536], got '90junk'"},
      {"view BOX --frames 1.9", "--frames expects a whole number in [1, 1000000], got '1.9'"},
      {"view BOX --time 1e38", "--time expects a number in [-1000000000, 1000000000]"},
      {"bench BOX --json x.json --lights 1e9",
       "--lights expects a whole number in [1, 65536], got '1e9'"},
      {"bench BOX --json x.json --lights 16abc",
       "--lights expects a whole number in [1, 65536], got '16abc'"},
      {"bench BOX --json x.json --lights 1000000000",
       "--lights expects a whole number in [1, 65536]"},
      {"bench BOX --json x.json --sizes 160x90junk",
       "--sizes height expects a whole number in [1, 65536], got '90junk'"},
      {"bench BOX --json x.json --frames 1.9",
       "--frames expects a whole number in [1, 10000], got '1.9'"},
      {"bench BOX --json x.json --cutoffs 1/0",
       "--cutoffs expects a number in [1e-09, 1000000000], got '0'"},
      {"bench BOX --json x.json --plot p.jpg", "--plot must name a .png file"},
  };
  for (auto [args, message] : cases) {
    args.replace(args.find("BOX"), 3, kBox);
    const Outcome r = illum(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
    EXPECT_TRUE(says(r, message)) << args << "\n" << r.output;
  }
}

// `info` described the deferred frame whatever the scene file's "path" said.
TEST(HostileCliTest, InfoListsThePassesOfTheScenesOwnPath) {
  const auto dir = scratch("info");
  write(
      dir / "g.scene.json",
      R"({"path": "gouraud", "objects": [{"shape": "box"}], "lights": [{"type": "point", "position": [0, 2, 2]}]})");
  const Outcome r = illum("info " + quote((dir / "g.scene.json").string()) + " --json");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["frame"]["path"], "gouraud");
  const auto& passes = j["frame"]["graph"]["passes"];
  ASSERT_EQ(passes.size(), 2u);
  EXPECT_EQ(passes[0]["name"], "ForwardGouraudPass");
  EXPECT_EQ(passes[1]["name"], "ToneMapPass");
}

// A file name that is not UTF-8 made `info --json` die with a raw nlohmann exception.
TEST(HostileCliTest, NamesThatAreNotUtf8StayValidJson) {
  const auto dir = scratch("names");
  const fs::path box = testData("gltf/Box/glTF");
  fs::copy_file(box / "Box0.bin", dir / "Box0.bin");
  fs::copy_file(box / "Box.gltf", dir / "bo\xff\xfex.gltf");
  const Outcome r = illum("info " + quote((dir / "bo\xff\xfex.gltf").string()) + " --json");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_NE(j["file"].get<std::string>().find("bo\xef\xbf\xbd\xef\xbf\xbdx.gltf"),
            std::string::npos);  // U+FFFD each
}

// A FIFO as the scene blocked forever; a directory gave "basic_filebuf::underflow" and no name.
TEST(HostileCliTest, ScenesThatAreNotRegularFilesFailFast) {
  const auto dir = scratch("special");
  ASSERT_EQ(::mkfifo((dir / "fifo.gltf").c_str(), 0600), 0);
  fs::create_directories(dir / "folder.scene.json");
  Outcome r = run("timeout 60 " + std::string(ILLUM_BINARY) + " 2>&1 info " +
                  quote((dir / "fifo.gltf").string()));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(says(r, "fifo.gltf': not a regular file")) << r.output;
  r = illum("render " + quote((dir / "folder.scene.json").string()) + " -o " +
            quote((dir / "x.png").string()));
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(says(r, "folder.scene.json': is a directory")) << r.output;
}

// A glTF whose buffer lies beside its folder renders by default; a scene file that names its model
// by an absolute path needs --unconfined.
TEST(HostileCliTest, RelativePathsLoadAndAbsoluteOnesNeedUnconfined) {
  hostileBase();
  const auto model = mutatedBox("cli-outside", [](nlohmann::json& j) {
    j["buffers"][0]["uri"] = "../original/BoxTextured0.bin";
  });
  const auto png = out("unconfined.png");
  Outcome r = illum("render " + quote(model.string()) + " --size 8x8 -o " + quote(png.string()));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(png));
  const auto scene = model.parent_path() / "absolute.scene.json";
  std::ofstream(scene) << nlohmann::json{{"objects", {{{"gltf", fs::absolute(model).string()}}}}};
  fs::remove(png);
  r = illum("render " + quote(scene.string()) + " --size 8x8 -o " + quote(png.string()));
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(says(r, "is an absolute path")) << r.output;
  r = illum("render " + quote(scene.string()) + " --size 8x8 --unconfined -o " +
            quote(png.string()));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(png));
}

// A scene file named without a folder ("tp3.scene.json" from samples/) found none of its glTF
// files.
TEST(HostileCliTest, ASceneFileNamedWithoutAFolderLoads) {
  const Outcome r = run("cd " + quote(std::string(ILLUM_SOURCE_DIR) + "/samples") + " && " +
                        ILLUM_BINARY + " 2>&1 info tp3.scene.json");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(says(r, "tp3.scene.json")) << r.output;
}

// Two outputs naming one file: one silently replaced the other.
TEST(HostileCliTest, OneFileNamedAsTwoOutputsIsRefused) {
  const auto dir = scratch("twice");
  const std::string json = quote((dir / "b.json").string());
  Outcome r = illum("bench " + kSample + " --json " + json + " --md " +
                    quote((dir / "." / "b.json").string()) + kTinyBench);
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(says(r, "it is named twice")) << r.output;
  EXPECT_TRUE(listing(dir).empty());
}

// Long names (a valid 254-byte name failed after the render: the temporary name was longer), and
// names with control characters, which reach the log escaped.
TEST(HostileCliTest, LongAndOddOutputNamesAreWrittenAndLoggedSafely) {
  const auto dir = scratch("names-out");
  const auto longest = dir / (std::string(251, 'x') + ".png");
  Outcome r = illum("render " + kBox + " --size 8x8 -o " + quote(longest.string()));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(longest));
  r = illum("render " + kBox + " --size 8x8 -o " +
            quote((dir / (std::string(252, 'x') + ".png")).string()));
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(says(r, "its name is longer than 255 bytes")) << r.output;
  r = illum("render " + kBox + " --size 8x8 -o " + quote((dir / "new\nline\x1b[31m.png").string()));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(says(r, "new\\x0aline\\x1b[31m.png")) << r.output;
  EXPECT_TRUE(fs::exists(dir / "new\nline\x1b[31m.png"));
  EXPECT_EQ(illum("report ''").status, 2);
  EXPECT_EQ(illum("bench " + kBox + " --json x.json --lights 2,").status, 2);
}

// Mode bits are honoured on folders as on files, root included: a folder with no write bit is the
// owner's "nothing new here" (root wrote into a mode-555 folder).
TEST(HostileCliTest, ReadOnlyFoldersAreNotWrittenInto) {
  const auto dir = scratch("readonly-folder");
  fs::create_directories(dir / "locked");
  fs::permissions(dir / "locked", fs::perms::owner_read | fs::perms::owner_exec |
                                      fs::perms::group_read | fs::perms::group_exec |
                                      fs::perms::others_read | fs::perms::others_exec);
  Outcome r = illum("render " + kBox + " --size 8x8 -o " + quote((dir / "locked/x.png").string()));
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(says(r, "x.png': its folder '" + (dir / "locked").string() + "' is read-only"))
      << r.output;
  r = illum("report " + quote((dir / "locked/out").string()) + kSamples);
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(says(r, "locked' is read-only")) << r.output;
  fs::permissions(dir / "locked", fs::perms::owner_write, fs::perm_options::add);
  EXPECT_TRUE(fs::is_empty(dir / "locked"));
}

// `ln -s nowhere out; illum report out` removed the user's link after "File exists"; so did a
// dangling link above the folder asked for.
TEST(HostileCliTest, TheReportLeavesADanglingLinkAndSaysItDangles) {
  const auto dir = scratch("report-link");
  fs::create_symlink("nowhere", dir / "out");
  Outcome r = illum("report " + quote((dir / "out").string()) + kSamples);
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(says(r, "out' is a symbolic link to 'nowhere', which does not exist")) << r.output;
  EXPECT_TRUE(fs::is_symlink(dir / "out"));
  r = illum("report " + quote((dir / "out/sub").string()) + kSamples);
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(says(r, "is a symbolic link to 'nowhere'")) << r.output;
  EXPECT_TRUE(fs::is_symlink(dir / "out"));
  EXPECT_EQ(listing(dir), std::vector<std::string>{"out"});
}

// With --samples inside the report's own folder, an image of the report replaced a texture a scene
// of the report reads (render and bench refuse that; so does report, and it leaves nothing).
TEST(HostileCliTest, TheReportNeverReplacesAFileItReads) {
  const auto dir = scratch("report-inputs"), samples = dir / "report";
  fs::copy(std::string(ILLUM_SOURCE_DIR) + "/samples", samples, fs::copy_options::recursive);
  const fs::path box = testData("gltf/BoxTextured/glTF");
  fs::copy_file(box / "BoxTextured0.bin", samples / "BoxTextured0.bin");
  fs::copy_file(box / "CesiumLogoFlat.png", samples / "sun_05_0.png");  // the t = 5 sun's image
  auto gltf = nlohmann::json::parse(contents(box / "BoxTextured.gltf"));
  gltf["images"][0]["uri"] = "sun_05_0.png";
  write(samples / "box.gltf", gltf.dump());
  auto sun = nlohmann::json::parse(contents(samples / "sun.scene.json"));
  sun["objects"].push_back({{"gltf", "box.gltf"}});
  write(samples / "sun.scene.json", sun.dump());
  const std::string texture = contents(samples / "sun_05_0.png");
  const auto before = listing(dir);
  const Outcome r =
      illum("report " + quote(dir.string()) + " --samples " + quote(samples.string()));
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(says(r, "sun_05_0.png': it is one of the command's inputs")) << r.output;
  EXPECT_EQ(contents(samples / "sun_05_0.png"), texture);
  EXPECT_EQ(listing(dir), before);
}

// `info` printed names from the file raw: an ESC, CR or BEL reached the terminal.
TEST(HostileCliTest, InfoEscapesControlCharactersInNames) {
  const auto file = mutatedBox(
      "info-names", [](nlohmann::json& j) { j["materials"][0]["name"] = "evil\x1b[2J\r\x07name"; });
  const Outcome r = illum("info " + quote(file.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(says(r, "evil\\x1b[2J\\x0d\\x07name")) << r.output;
  EXPECT_EQ(r.output.find('\x1b'), std::string::npos);
  EXPECT_EQ(r.output.find('\r'), std::string::npos);
}

// 2,500 textures of one 1024^2 PNG took 80 s and 7.5 GB before "out of memory": the image is
// decoded, stored and uploaded once, well inside a 3 GB address space.
TEST(HostileCliTest, TexturesSharingAnImageCostItOnce) {
#ifdef __SANITIZE_ADDRESS__
  GTEST_SKIP() << "AddressSanitizer reserves more address space than the limit leaves";
#endif
  const auto file = mutatedBox("shared-image-cli", [](nlohmann::json& j) {
    j["images"][0]["uri"] = "big.png";
    for (int i = 0; i < 2500; ++i) j["textures"].push_back({{"source", 0}});
    j["materials"][0]["emissiveTexture"] = {{"index", 2000}};
  });
  LdrImage big{1024, 1024, std::vector<std::uint8_t>(1024 * 1024 * 3)};
  for (std::size_t i = 0; i < big.rgb.size(); ++i)
    big.rgb[i] = static_cast<std::uint8_t>(i / 3 % 251);
  write(file.parent_path() / "big.png", encodePng(big));
  const auto png = out("shared-image.png");
  const Outcome r = run("ulimit -v 3000000; " + std::string(ILLUM_BINARY) + " 2>&1 render " +
                        quote(file.string()) + " --size 16x16 -o " + quote(png.string()));
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(png));
}

// std::bad_alloc reached the user bare. A scene within every bound (four 1024-ring spheres, 745 MB
// here) under an 800 MB address-space limit (the libraries take about 600 MB of it) runs out of
// memory.
TEST(HostileCliTest, RunningOutOfMemoryIsAnErrorNotACrash) {
#ifdef __SANITIZE_ADDRESS__
  GTEST_SKIP() << "AddressSanitizer reserves more address space than the limit leaves";
#endif
  const auto dir = scratch("memory");
  std::string objects;
  for (int i = 0; i < 4; ++i)
    objects += std::string(i ? ", " : "") + R"({"shape": "sphere", "rings": 1024})";
  write(dir / "big.scene.json", R"({"objects": [)" + objects + "]}");
  const Outcome r = run("ulimit -v 800000; " + std::string(ILLUM_BINARY) + " 2>&1 info " +
                        quote((dir / "big.scene.json").string()));
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_TRUE(says(r, "out of memory running 'info'")) << r.output;
}

}  // namespace
}  // namespace illum::test
