// The viewer's panel under Xvfb, driven by synthetic input (`--input`): it draws in its rectangle
// only, hides with F1 and --no-ui, its thumbnails, combos and sliders change the frame as the
// command-line options do, and the scene file and the shaders reload when they change on disk
// (a broken edit keeps the last good scene and says what is wrong).
#include "image/Image.hpp"
#include "support/Cli.hpp"
#include "support/Files.hpp"
#include "support/ImageCompare.hpp"
#include "support/Models.hpp"

#include <gtest/gtest.h>
#include <unistd.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>
#include <regex>
#include <thread>

namespace illum::test {
namespace {

namespace fs = std::filesystem;

const std::string kScene = quote(sample("spots.scene.json").string());
constexpr int kWidth = 640, kHeight = 400;
const std::string kSize = " --size " + std::to_string(kWidth) + "x" + std::to_string(kHeight);

// xvfb-run with an X authority file of its own (-f): without one it makes a temporary folder, and
// when removing that fails at exit (seen once in CI) it exits 5 in place of the viewer's status.
struct ViewCommand {
  fs::path authority;  // removed with the command
  std::string line;
  explicit ViewCommand(const std::string& args) {
    static std::atomic<int> runs{0};
    authority = out("xauthority-" + std::to_string(::getpid()) + "-" + std::to_string(runs++));
    line = kDriverLeaksIgnored + "xvfb-run -a -f " + authority.string() +
           " -s '-screen 0 1024x768x24' " + std::string(ILLUM_BINARY) + " view " + args +
           " --verbose";
  }
  ~ViewCommand() { fs::remove(authority); }
};
Outcome view(const std::string& args) { return run(ViewCommand(args).line + " 2>&1"); }

fs::path script(const std::string& name, const std::string& events) {
  const fs::path file = out(name);
  std::ofstream(file) << events;
  return file;
}

LdrImage rendered(const std::string& args, const std::string& name) {
  const fs::path file = out(name);
  const Outcome r = illum("render " + args + " -o " + file.string());
  EXPECT_EQ(r.status, 0) << r.output;
  return readPng(file);
}

// The largest and the mean difference of two images' channels in the columns [x0, x1).
struct Columns {
  int max = 0;
  double mean = 0.0;
};
Columns differences(const LdrImage& a, const LdrImage& b, int x0, int x1) {
  Columns d;
  for (int y = 0; y < a.height; ++y)
    for (int x = x0; x < x1; ++x)
      for (int c = 0; c < 3; ++c) {
        const std::size_t i = (static_cast<std::size_t>(y) * a.width + x) * 3 + c;
        const int e = std::abs(int(a.rgb[i]) - int(b.rgb[i]));
        d.max = std::max(d.max, e), d.mean += e;
      }
  d.mean /= 3.0 * a.height * (x1 - x0);
  return d;
}
int maxDifference(const LdrImage& a, const LdrImage& b, int x0, int x1) {
  return differences(a, b, x0, x1).max;
}
double meanDifference(const LdrImage& a, const LdrImage& b, int x0, int x1) {
  return differences(a, b, x0, x1).mean;
}

// The panel's right edge, as the viewer logs it.
int panelRight(const std::string& log) {
  std::smatch m;
  if (!std::regex_search(log, m, std::regex("panel: x in \\[0, ([0-9]+)\\)"))) return -1;
  return std::stoi(m[1]);
}

TEST(ViewerPanelTest, DrawsInItsRectangleOnlyAndHidesWithF1AndNoUi) {
  const auto ui = out("panel-ui.png"), plain = out("panel-plain.png");
  const Outcome v = view(kScene + kSize + " --frames 3 --screenshot-ui " + ui.string() +
                         " --screenshot " + plain.string());
  ASSERT_EQ(v.status, 0) << v.output;
  // 640 wide: the panel's narrowest, 240 px, not a fixed 360 over more than half the window
  const int right = panelRight(v.output);
  ASSERT_EQ(right, 240) << v.output;
  const LdrImage withPanel = readPng(ui), render = rendered(kScene + kSize, "panel-render.png");
  EXPECT_LE(maxDifference(withPanel, render, right, kWidth), 1) << "the panel drew outside itself";
  EXPECT_GT(meanDifference(withPanel, render, 0, right), 10.0) << "no panel drawn";
  // --screenshot leaves the panel out
  EXPECT_LE(maxDifference(readPng(plain), render, 0, kWidth), 1);

  const auto hidden = out("panel-hidden.png"), toggled = out("panel-f1.png");
  ASSERT_EQ(view(kScene + kSize + " --frames 3 --no-ui --screenshot-ui " + hidden.string()).status,
            0);
  EXPECT_LE(maxDifference(readPng(hidden), render, 0, kWidth), 1) << "--no-ui";
  const fs::path f1 = script("f1.input", "1 key F1\n");
  ASSERT_EQ(view(kScene + kSize + " --frames 3 --input " + f1.string() + " --screenshot-ui " +
                 toggled.string())
                .status,
            0);
  EXPECT_LE(maxDifference(readPng(toggled), render, 0, kWidth), 1) << "F1";
}

// The panel takes a share of the window, 360 px of 1280, and its right edge drags it wider; it
// draws nowhere else.
TEST(ViewerPanelTest, ThePanelTakesAShareOfTheWindowAndItsEdgeDrags) {
  const std::string size = " --size 1280x240";
  const auto ui = out("panel-wide.png");
  const Outcome v = view(kScene + size + " --frames 12 --input " +
                         script("edge.input", "2 drag panel-edge 100\n").string() +
                         " --screenshot-ui " + ui.string());
  ASSERT_EQ(v.status, 0) << v.output;
  EXPECT_NE(v.output.find("panel: x in [0, 360)"), std::string::npos) << v.output;
  const int right = panelRight(v.output.substr(v.output.rfind("panel: x in")));
  EXPECT_EQ(right, 460) << v.output;
  const LdrImage withPanel = readPng(ui), render = rendered(kScene + size, "panel-wide-render.png");
  EXPECT_LE(maxDifference(withPanel, render, right, 1280), 1) << "the panel drew outside itself";
  EXPECT_GT(meanDifference(withPanel, render, 360, right), 10.0) << "not drawn where it grew";
}

// Each input changes the image as the option does, panel left out of the comparison.
TEST(ViewerPanelTest, ThumbnailsCombosAndSlidersChangeTheFrameAsTheirOptions) {
  struct Case {
    const char* name;
    std::string events, options;
  };
  const Case cases[] = {
      {"thumbnail", "2 click thumbnail:normal\n", " --view normal"},
      {"combo", "2 click --tonemap\n6 click --tonemap=aces\n", " --tonemap aces"},
      {"toggle back", "2 click thumbnail:depth\n6 click thumbnail:depth\n", ""},
      {"auto exposure", "2 click --exposure=auto\n", " --exposure auto"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const auto shot = out("input.png");
    const Outcome v =
        view(kScene + kSize + " --frames 10 --input " + script("case.input", c.events).string() +
             " --screenshot " + shot.string());
    ASSERT_EQ(v.status, 0) << v.output;
    const LdrImage a = readPng(shot), b = rendered(kScene + kSize + c.options, "input-render.png");
    EXPECT_LE(maxDifference(a, b, 0, kWidth), 1) << writeDiff(a, b, "viewer-input");
    if (!c.options.empty())
      EXPECT_GT(meanDifference(a, rendered(kScene + kSize, "input-plain.png"), 0, kWidth), 1.0);
  }
  // A slider dragged: the value it reached is logged as the option that gives the same frame. The
  // exposure drags in stops, 50 px one stop (a linear slider went from 1 to 11.6 in 10 px).
  const auto shot = out("drag.png");
  const Outcome v = view(kScene + kSize + " --frames 10 --input " +
                         script("drag.input", "2 drag --exposure 50\n").string() +
                         " --screenshot " + shot.string());
  ASSERT_EQ(v.status, 0) << v.output;
  std::string exposure;
  const std::regex change("panel: --exposure ([0-9.e+-]+)");
  for (auto it = std::sregex_iterator(v.output.begin(), v.output.end(), change);
       it != std::sregex_iterator(); ++it)
    exposure = (*it)[1];
  ASSERT_FALSE(exposure.empty()) << v.output;
  EXPECT_GT(std::stod(exposure), 1.7) << "a drag to the right raises the exposure";
  EXPECT_LT(std::stod(exposure), 2.01) << "more than a stop in 50 px";
  EXPECT_LE(maxDifference(readPng(shot),
                          rendered(kScene + kSize + " --exposure " + exposure, "drag-render.png"),
                          0, kWidth),
            1);
}

// The Lights section is below the fold: scrolled to, a light selected and its intensity dragged.
TEST(ViewerPanelTest, AScrolledToLightIsEdited) {
  const auto shot = out("light-edit.png");
  const Outcome v =
      view(kScene + kSize + " --frames 16 --input " +
           script("light.input", "2 scroll -30\n5 click light:2\n8 drag intensity 60\n").string() +
           " --screenshot " + shot.string());
  ASSERT_EQ(v.status, 0) << v.output;
  EXPECT_GT(meanDifference(readPng(shot), rendered(kScene + kSize, "light-plain.png"), 0, kWidth),
            0.5)
      << "the dragged intensity changed nothing";
  // Hidden, the panel has no widgets to click.
  const Outcome hidden = view(kScene + kSize + " --no-ui --frames 4 --input " +
                              script("hidden.input", "1 click thumbnail:normal\n").string());
  EXPECT_EQ(hidden.status, 1);
  EXPECT_NE(hidden.output.find("no widget 'thumbnail:normal'"), std::string::npos) << hidden.output;
}

// The Time section: the animation combo plays what --animation names, and the timeline scrubs the
// clock (a scripted run's clock stands still at --time, so only the panel moves it).
TEST(ViewerPanelTest, TheTimeSectionPicksAndScrubsTheAnimations) {
  const std::string rigged =
      quote(testData("gltf/RiggedSimple/glTF-Embedded/RiggedSimple.gltf").string()) + " --time 1" +
      kSize;
  const auto shot = out("animation-none.png");
  Outcome v =
      view(rigged + " --frames 16 --input " +
           script("animation.input", "2 scroll -30\n5 click animation\n9 click animation=none\n")
               .string() +
           " --screenshot " + shot.string());
  ASSERT_EQ(v.status, 0) << v.output;
  const LdrImage none = readPng(shot);
  EXPECT_LE(maxDifference(none, rendered(rigged + " --animation none", "animation-none-render.png"),
                          0, kWidth),
            1);
  const LdrImage bent = rendered(rigged, "animation-bent.png");
  EXPECT_GT(meanDifference(none, bent, 0, kWidth), 0.5) << "none is the rest pose, not t = 1";
  const auto scrubbed = out("animation-scrubbed.png");
  v = view(rigged + " --frames 16 --input " +
           script("timeline.input", "2 scroll -30\n5 drag timeline -40\n").string() +
           " --screenshot " + scrubbed.string());
  ASSERT_EQ(v.status, 0) << v.output;
  EXPECT_GT(meanDifference(readPng(scrubbed), bent, 0, kWidth), 0.5)
      << "the timeline moved nothing";
}

TEST(ViewerPanelTest, BadInputScriptsAndScreenshotsAreRefused) {
  EXPECT_EQ(view(kScene + " --frames 2 --input /no/such.input").status, 1);
  const Outcome v = view(kScene + " --frames 3 --input " +
                         script("bad.input", "1 click thumbnail:nothing\n").string());
  EXPECT_EQ(v.status, 1);
  EXPECT_NE(v.output.find("no widget 'thumbnail:nothing'"), std::string::npos) << v.output;
  EXPECT_EQ(illum("view " + kScene + " --frames 2 --screenshot-ui x.exr").status, 2);
  EXPECT_EQ(illum("view " + kScene + " --screenshot-ui x.png").status, 2);
  EXPECT_EQ(illum("view " + kScene + " --shaders /no/such/folder").status, 2);
  // Values at the edge of an option's range show in the panel like any other (a denormal cutoff).
  const Outcome tiny = view(kScene + " --size 96x64 --frames 2 --cutoff 1e-40 --exposure 1e-41");
  EXPECT_EQ(tiny.status, 0) << tiny.output;
}

// A viewer run in the background, its log in a file, while the test edits what it watches.
struct Running {
  ViewCommand command;
  fs::path log;
  std::future<Outcome> done;
  Running(const std::string& args, const std::string& name) : command(args), log(out(name)) {
    done = std::async(std::launch::async,
                      [cmd = command.line + " > " + log.string() + " 2>&1"] { return run(cmd); });
  }
  // Waits until the log says `what` (or the viewer ends).
  bool waitFor(const std::string& what) {
    for (int i = 0; i < 6000; ++i) {
      if (contents(log).find(what) != std::string::npos) return true;
      if (done.wait_for(std::chrono::milliseconds(10)) == std::future_status::ready)
        return contents(log).find(what) != std::string::npos;
    }
    return false;
  }
};

void write(const fs::path& file, const std::string& text) {
  const fs::path temporary = file.string() + ".new";  // as editors save: a new file renamed over
  std::ofstream(temporary) << text;
  fs::rename(temporary, file);
}

TEST(ViewerPanelTest, AnEditedSceneFileReloadsAndABrokenEditKeepsTheLastGoodScene) {
  const fs::path dir = freshFolder("cli/reload"), scene = dir / "lamp.scene.json";
  const auto sceneWith = [](const std::string& intensity) {
    return R"({"camera": {"position": [0, 2, 4]}, "objects": [{"shape": "box"}],
               "lights": [{"type": "point", "position": [1, 2, 2], "intensity": )" +
           intensity + "}]}";
  };
  write(scene, sceneWith("2"));
  // Frame 1 waits, the window running, until the test has made its edits.
  const auto shot = out("reload.png"), edited = out("reload.flag");
  Running viewer(quote(scene.string()) + " --size 64x48 --no-ui --frames 4 --input " +
                     script("reload.input", "1 wait " + edited.string()).string() +
                     " --screenshot " + shot.string(),
                 "reload.log");
  ASSERT_TRUE(viewer.waitFor("watching")) << contents(viewer.log);
  write(scene, sceneWith("\"bright\""));
  ASSERT_TRUE(viewer.waitFor("the last good scene keeps running")) << contents(viewer.log);
  const std::string log = contents(viewer.log);
  EXPECT_NE(log.find("lamp.scene.json"), std::string::npos) << log;
  EXPECT_NE(log.find("intensity"), std::string::npos) << log;
  EXPECT_NE(log.find("expected a number"), std::string::npos) << log;
  write(scene, sceneWith("8"));
  EXPECT_TRUE(viewer.waitFor("lamp.scene.json: reloaded")) << contents(viewer.log);
  std::ofstream(edited) << "done";
  const Outcome end = viewer.done.get();
  ASSERT_EQ(end.status, 0) << contents(viewer.log);
  const std::string size = " --size 64x48";
  const LdrImage last = readPng(shot),
                 brighter = rendered(quote(scene.string()) + size, "reload-render.png");
  EXPECT_LE(maxDifference(last, brighter, 0, 64), 1) << "the edit was not what the viewer showed";
  write(scene, sceneWith("2"));
  EXPECT_GT(meanDifference(last, rendered(quote(scene.string()) + size, "reload-old.png"), 0, 64),
            1.0);
}

// A reload's error wraps at the panel's edge, where it was cut after the panel's width: the error's
// colour covers several lines of text at the top of the panel.
TEST(ViewerPanelTest, AReloadErrorWrapsInThePanel) {
  const fs::path dir = freshFolder("cli/reload-wrap"), scene = dir / "wrapped.scene.json";
  write(scene, R"({"objects": [{"shape": "box"}], "lights": [{"type": "point"}]})");
  const auto shot = out("reload-wrap.png"), edited = out("reload-wrap.flag");
  Running viewer(quote(scene.string()) + kSize + " --frames 4 --input " +
                     script("reload-wrap.input", "1 wait " + edited.string()).string() +
                     " --screenshot-ui " + shot.string(),
                 "reload-wrap.log");
  ASSERT_TRUE(viewer.waitFor("watching")) << contents(viewer.log);
  write(scene,
        R"({"objects": [{"shape": "box"}], "lights": [{"type": "point", "intensity": "x"}]})");
  ASSERT_TRUE(viewer.waitFor("the last good scene keeps running")) << contents(viewer.log);
  std::ofstream(edited) << "done";
  const Outcome end = viewer.done.get();
  ASSERT_EQ(end.status, 0) << contents(viewer.log);
  const LdrImage ui = readPng(shot);
  const int right = panelRight(contents(viewer.log));
  int rows =
      0;  // rows of the panel's top 200 in the error's colour (1, 0.4, 0.3) over the dark panel
  for (int y = 0; y < 200; ++y)
    for (int x = 0; x < right; ++x) {
      const std::size_t i = (static_cast<std::size_t>(y) * ui.width + x) * 3;
      const int r = ui.rgb[i], g = ui.rgb[i + 1], b = ui.rgb[i + 2];
      if (r > 150 && g > r * 3 / 10 && g < r / 2 && b > r / 5 && b < r * 2 / 5) {
        ++rows;
        break;
      }
    }
  EXPECT_GT(rows, 30) << "the error is not wrapped onto several lines";
}

// Shaders read from --shaders DIR reload when one changes: a broken edit names the file and keeps
// the frame running; the mended file builds the frame again.
// --screenshot and --screenshot-ui are one transaction, and never an input: ui.png turning into a
// directory during the run left s.png behind; --input events.png --screenshot events.png wrote the
// screenshot over the script.
TEST(ViewerPanelTest, TheViewersOutputsAreOneTransactionAndNeverAnInput) {
  const fs::path dir = freshFolder("cli/view-outputs");
  const auto shot = dir / "s.png", ui = dir / "ui.png", go = dir / "go";
  Running viewer(kScene + " --size 64x48 --frames 3 --input " +
                     script("outputs.input", "1 wait " + go.string()).string() + " --screenshot " +
                     shot.string() + " --screenshot-ui " + ui.string(),
                 "outputs.log");
  ASSERT_TRUE(viewer.waitFor("watching")) << contents(viewer.log);
  fs::create_directories(ui);
  std::ofstream(go) << "go";
  const Outcome end = viewer.done.get();
  EXPECT_EQ(end.status, 1) << contents(viewer.log);
  EXPECT_NE(contents(viewer.log).find("ui.png': it is a directory"), std::string::npos)
      << contents(viewer.log);
  EXPECT_FALSE(fs::exists(shot));
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir)) left.push_back(e.path().filename().string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"go", "ui.png"}));  // no temporary either
  // --screenshot's target turned into a directory on a frame where F12 was also pressed: F12's
  // failure was taken for --screenshot's (shown, exit 0).
  fs::remove_all(ui);
  fs::remove(go);
  Running f12(kScene + " --size 64x48 --frames 3 --input " +
                  script("f12.input", "1 wait " + go.string() + "\n2 key F12").string() +
                  " --screenshot " + shot.string(),
              "f12.log");
  ASSERT_TRUE(f12.waitFor("watching")) << contents(f12.log);
  fs::create_directories(shot);
  std::ofstream(go) << "go";
  EXPECT_EQ(f12.done.get().status, 1) << contents(f12.log);
  EXPECT_NE(contents(f12.log).find("s.png': it is a directory"), std::string::npos)
      << contents(f12.log);
  std::smatch taken;  // F12's own screenshot, in the working folder
  const std::string log = contents(f12.log);
  if (std::regex_search(log, taken, std::regex("screenshot -> (illum-screenshot-[0-9]+\\.png)")))
    fs::remove(taken[1].str());
  const fs::path events = script("events.png", "0 key F1\n");
  const Outcome same = illum("view " + kScene + " --frames 1 --input " + events.string() +
                             " --screenshot " + events.string());
  EXPECT_EQ(same.status, 1);
  EXPECT_NE(same.output.find("events.png': it is one of the command's inputs"), std::string::npos)
      << same.output;
  EXPECT_EQ(contents(events), "0 key F1\n");
}

TEST(ViewerPanelTest, EditedShadersReload) {
  const fs::path dir = freshFolder("cli/shaders");
  fs::copy(fs::path(ILLUM_SOURCE_DIR) / "shaders", dir, fs::copy_options::recursive);
  const fs::path tonemap = dir / "tonemap.frag";
  const std::string original = contents(tonemap);
  // The frames wait at 1 (the broken edit) and 3 (after toon, key 5, needed programs the frame
  // had not built yet: they come from the sources it was built from, not from the broken file).
  const auto shot = out("shaders.png"), broken = out("shaders-broken.flag"),
             mended = out("shaders-mended.flag");
  const fs::path events =
      script("shaders.input", "1 wait " + broken.string() + "\n2 key 5\n3 wait " + mended.string());
  Running viewer(kScene + " --size 64x48 --no-ui --frames 6 --shaders " + quote(dir.string()) +
                     " --input " + events.string() + " --screenshot " + shot.string(),
                 "shaders.log");
  ASSERT_TRUE(viewer.waitFor("watching")) << contents(viewer.log);
  write(tonemap, original + "\nthis is no GLSL\n");
  ASSERT_TRUE(viewer.waitFor("the last good scene keeps running")) << contents(viewer.log);
  EXPECT_NE(contents(viewer.log).find("tonemap.frag"), std::string::npos) << contents(viewer.log);
  std::ofstream(broken) << "seen";
  ASSERT_TRUE(viewer.waitFor("waits for " + mended.string())) << contents(viewer.log);
  write(tonemap, original);
  EXPECT_TRUE(viewer.waitFor("shaders reloaded")) << contents(viewer.log);
  std::ofstream(mended) << "done";
  ASSERT_EQ(viewer.done.get().status, 0) << contents(viewer.log);
  EXPECT_LE(
      maxDifference(readPng(shot),
                    rendered(kScene + " --size 64x48 --model toon", "shaders-render.png"), 0, 64),
      1);
}

// Ctrl+S writes a scene file beside the scene that renders what the viewer showed (the camera
// flown, a light moved); a dropped file opens in its place.
TEST(ViewerPanelTest, CtrlSSavesTheSceneAndADroppedFileOpens) {
  const fs::path dir = freshFolder("cli/save");
  const fs::path scene = dir / "spots.scene.json", dropped = dir / "spot_and_sun.gltf";
  fs::copy_file(sample("spots.scene.json"), scene);
  fs::copy_file(sample("spot_and_sun.gltf"), dropped);
  const std::string size = " --size 96x64";
  const auto shown = out("saved-shown.png");
  const fs::path edits =
      script("save.input", "1 key W\n1 key Tab\n1 key Right\n1 key Up\n2 key Ctrl+S\n");
  Outcome v = view(quote(scene.string()) + size + " --no-ui --frames 4 --input " + edits.string() +
                   " --screenshot " + shown.string());
  ASSERT_EQ(v.status, 0) << v.output;
  const fs::path saved = dir / "spots.view-000.scene.json";
  ASSERT_TRUE(fs::exists(saved)) << v.output;
  const LdrImage before = rendered(quote(scene.string()) + size, "unsaved.png"),
                 after = rendered(quote(saved.string()) + size, "saved.png");
  EXPECT_LE(maxDifference(readPng(shown), after, 0, 96), 2)
      << "the saved scene is not what was shown";
  EXPECT_GT(meanDifference(before, after, 0, 96), 1.0) << "the edits did not change the frame";

  const auto shot = out("dropped.png");
  v = view(quote(scene.string()) + size + " --frames 4 --input " +
           script("drop.input", "1 drop " + dropped.string() + "\n").string() + " --screenshot " +
           shot.string());
  ASSERT_EQ(v.status, 0) << v.output;
  EXPECT_NE(v.output.find("spot_and_sun.gltf: opened"), std::string::npos) << v.output;
  EXPECT_LE(maxDifference(readPng(shot),
                          rendered(quote(dropped.string()) + size, "dropped-render.png"), 0, 96),
            1);
  v = view(quote(scene.string()) + size + " --frames 3 --input " +
           script("drop-bad.input", "1 drop " + edits.string() + "\n").string());
  EXPECT_EQ(v.status, 0) << v.output;
  EXPECT_NE(v.output.find("not a scene"), std::string::npos) << v.output;
}

}  // namespace
}  // namespace illum::test
