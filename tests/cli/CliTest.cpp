// The `illum` program as a user runs it: exit codes (0 ok, 1 error, 2 usage), messages that name
// the problem, outputs that exist only on success, and both headless contexts.
#include "image/Image.hpp"
#include "support/Cli.hpp"
#include "support/Files.hpp"
#include "support/Hostile.hpp"
#include "support/ImageCompare.hpp"
#include "support/Models.hpp"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>
#include <regex>

namespace illum::test {
namespace {

const std::string kBox = quote(testData("gltf/Box/glTF/Box.gltf").string());
const std::string kSample = quote(sample("spot_and_sun.gltf").string());

TEST(CliTest, BadInputExitsOneNamingTheFileAndLeavesNoOutput) {
  // a missing scene is named once
  const Outcome missing = illum("render " + out("tp3.scene.jsn").string() + " -o x.png");
  EXPECT_EQ(missing.status, 1);
  EXPECT_EQ(missing.output.find("tp3.scene.jsn"), missing.output.rfind("tp3.scene.jsn"))
      << missing.output;
  const auto png = out("never.png");
  Outcome r = illum("render /nonexistent/scene.gltf -o " + png.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("/nonexistent/scene.gltf"), std::string::npos) << r.output;
  const auto broken = quote(testData("broken/assimp/wrongTypes/badArray.gltf").string());
  r = illum("render " + broken + " -o " + png.string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("badArray.gltf: meshes[0].primitives"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(png));
  // An output folder that does not exist: an error, and no stray partial file.
  r = illum("render " + kBox + " -o /nonexistent/dir/out.png --size 8x8");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("/nonexistent/dir/out.png"), std::string::npos) << r.output;
}

// Every generated bad file (HostileInputTest) through the program: exit 1, the file named, no
// image.
TEST(CliTest, GeneratedBadFilesExitOneAndWriteNothing) {
  for (const HostileCase& c : hostileGltfCases()) {
    const auto png = out("hostile.png");
    const Outcome r =
        illum("render " + quote(c.file.string()) + " -o " + png.string() + " --size 16x16");
    EXPECT_EQ(r.status, 1) << c.name << "\n" << r.output;
    EXPECT_NE(r.output.find(c.file.filename().string()), std::string::npos) << c.name << "\n"
                                                                            << r.output;
    EXPECT_FALSE(std::filesystem::exists(png)) << c.name;
  }
}

// Render targets the GL cannot allocate (here under a 6 GB address-space limit: 16384x16384 needs
// 14 GiB) are an error that names the size, not a crash.
TEST(CliTest, TargetsTooLargeForMemoryAreAnError) {
#ifdef __SANITIZE_ADDRESS__
  GTEST_SKIP() << "AddressSanitizer reserves more address space than the limit leaves";
#endif
  const auto png = out("huge.png");
  const Outcome r = run("ulimit -v 6000000; " + std::string(ILLUM_BINARY) + " 2>&1 render " + kBox +
                        " -o " + png.string() + " --size 16384x16384");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("cannot make the 16384x16384 frame resources"), std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(png));
}

TEST(CliTest, RendersPngOfTheRequestedSize) {
  const auto png = out("sample.png");
  const Outcome r = illum("render " + kSample + " -o " + png.string() + " --size 96x64");
  ASSERT_EQ(r.status, 0) << r.output;
  const LdrImage image = readPng(png);
  EXPECT_EQ(image.width, 96);
  EXPECT_EQ(image.height, 64);
  EXPECT_GT(*std::max_element(image.rgb.begin(), image.rgb.end()), 150);
  for (const auto& entry : std::filesystem::directory_iterator(png.parent_path()))
    // no temporary file left
    EXPECT_EQ(entry.path().string().find(".illum-"), std::string::npos) << entry.path();
  // Extensions in any case: OUT.PNG is a PNG, OUT.Exr an EXR.
  const auto upper = out("upper.PNG"), mixed = out("mixed.Exr");
  for (const auto& file : {upper, mixed})
    ASSERT_EQ(illum("render " + kSample + " -o " + file.string() + " --size 24x16").status, 0)
        << file;
  EXPECT_EQ(readPng(upper).width, 24);
  EXPECT_GT(std::filesystem::file_size(mixed), 0u);
}

TEST(CliTest, ExrHoldsLinearRadianceBeforeExposureAndToneMapping) {
  const auto exr = out("sample.exr"), dim = out("dim.png"), bright = out("bright.png");
  ASSERT_EQ(
      illum("render " + kSample + " -o " + exr.string() + " --size 48x32 --exposure 4").status, 0);
  ASSERT_EQ(
      illum("render " + kSample + " -o " + dim.string() + " --size 48x32 --exposure 0.25").status,
      0);
  ASSERT_EQ(
      illum("render " + kSample + " -o " + bright.string() + " --size 48x32 --exposure 4").status,
      0);
  auto in = OIIO::ImageInput::open(exr.string());
  ASSERT_TRUE(in);
  std::vector<float> pixels(48 * 32 * in->spec().nchannels);
  ASSERT_TRUE(in->read_image(0, 0, 0, in->spec().nchannels, OIIO::TypeDesc::FLOAT, pixels.data()));
  const float peak = *std::max_element(pixels.begin(), pixels.end());
  EXPECT_GT(peak, 1.0f);  // HDR: not clamped to the 8-bit range
  for (float v : pixels) ASSERT_TRUE(std::isfinite(v));
  // Exposure changes the PNG but not the EXR: the linear value at the centre, through the sRGB
  // curve at exposure 0.25, is what the dim PNG holds.
  const LdrImage d = readPng(dim);
  const int c = (16 * 48 + 24);
  const float linear = std::min(1.0f, 0.25f * pixels[c * in->spec().nchannels]);
  const float srgb =
      linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
  EXPECT_NEAR(d.rgb[c * 3], 255.0f * srgb, 1.5f);
  EXPECT_GT(readPng(bright).rgb[c * 3], d.rgb[c * 3]);
}

TEST(CliTest, EglAndOsmesaRenderTheSameImage) {
  const auto a = out("osmesa.png"), b = out("egl.png");
  ASSERT_EQ(
      illum("render " + kSample + " -o " + a.string() + " --size 96x64 --context osmesa").status,
      0);
  const Outcome r = run(kDriverLeaksIgnored + ILLUM_BINARY + " 2>&1 render " + kSample + " -o " +
                        b.string() + " --size 96x64 --context egl");
  ASSERT_EQ(r.status, 0) << r.output;
  const Difference d = compare(readPng(a), readPng(b), 1);
  EXPECT_LE(d.fractionOver, 0.001) << "max " << d.maxAbs;
}

TEST(CliTest, ReportWritesEveryImageItLists) {
  const auto dir = std::filesystem::path(ILLUM_TEST_OUTPUT) / "report";
  std::filesystem::remove_all(dir);
  const Outcome r = illum("report " + dir.string() + " --samples " +
                          quote(std::string(ILLUM_SOURCE_DIR) + "/samples"));
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(dir / "report.md");
  const std::string md((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::size_t images = 0;
  for (std::size_t pos = 0; (pos = md.find("](report/", pos)) != std::string::npos; ++pos) {
    const std::string link = md.substr(pos + 2, md.find(')', pos) - pos - 2);
    const LdrImage image = readPng(dir / link);
    EXPECT_EQ(image.width, 256) << link;
    ++images;
  }
  EXPECT_GE(images, 30u);
  for (const char* section :
       {"## 1.", "## 2.", "## 3.", "## 4.", "## 5.", "## 6.", "normal matrix"})
    EXPECT_NE(md.find(section), std::string::npos) << section;
  EXPECT_EQ(md.find("nan"), std::string::npos);
  EXPECT_EQ(illum("report " + dir.string() + " --samples /nonexistent").status, 1);
}

// The window path under Xvfb: what `illum view` shows is what `illum render` writes, for a static
// scene, for one with orbiting lights at a fixed time, and for a sun at its scene file's "time".
// Both are llvmpipe (GLX and OSMesa builds), which round a channel at most one 8-bit level apart
// (measured: max 1, on both scenes).
TEST(CliTest, ViewerShowsWhatRenderWrites) {
  for (const std::string& args : {quote(sample("tp3.scene.json").string()),
                                  quote(sample("many_lights.scene.json").string()) + " --time 2.5",
                                  quote(sample("sun.scene.json").string())}) {
    const auto shot = out("view.png"), rendered = out("render.png");
    // an X authority file of its own: see ViewerPanelTest's ViewCommand
    const auto authority = out("xauthority-viewer");
    const Outcome v =
        run(kDriverLeaksIgnored + "xvfb-run -a -f " + authority.string() +
            " -s '-screen 0 1024x768x24' " + std::string(ILLUM_BINARY) + " view " + args +
            " --size 160x120 --frames 3 --screenshot " + shot.string() + " 2>&1");
    std::filesystem::remove(authority);
    ASSERT_EQ(v.status, 0) << v.output;
    ASSERT_EQ(illum("render " + args + " --size 160x120 -o " + rendered.string()).status, 0);
    const LdrImage a = readPng(shot), b = readPng(rendered);
    ASSERT_EQ(a.width, 160);
    ASSERT_EQ(a.height, 120);
    const Difference d = compare(a, b, 1);
    EXPECT_LE(d.maxAbs, 1.0) << args << ": max " << d.maxAbs << "; " << writeDiff(a, b, "viewer");
    EXPECT_GT(*std::max_element(a.rgb.begin(), a.rgb.end()), 100);
  }
  EXPECT_EQ(illum("view " + kSample + " --screenshot x.png").status,
            2);  // a screenshot needs --frames
}

TEST(CliTest, RenderWritesATimedSequence) {
  const auto first = out("day_0000.png"), last = out("day_0003.png");
  const Outcome r = illum("render " + quote(sample("sun.scene.json").string()) + " -o " +
                          out("day.png").string() + " --size 48x32 --frames 4 --fps 0.2 --time 2");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(first));
  EXPECT_TRUE(std::filesystem::exists(last));
  // 2 s (morning) and 17 s (night, period 20): the night frame is darker.
  auto mean = [](const LdrImage& i) {
    return std::accumulate(i.rgb.begin(), i.rgb.end(), 0.0) / i.rgb.size();
  };
  EXPECT_GT(mean(readPng(first)), 2.0 * mean(readPng(last)));
  EXPECT_EQ(illum("render " + kBox + " -o x.png --frames 0").status, 2);
  // Without --time a sequence starts where the scene file's "time" (5 s, noon) poses one frame.
  const auto noon = out("noon.png"), from = out("from.png"), fromFirst = out("from_0000.png");
  ASSERT_EQ(illum("render " + quote(sample("sun.scene.json").string()) + " -o " + noon.string() +
                  " --size 48x32")
                .status,
            0);
  ASSERT_EQ(illum("render " + quote(sample("sun.scene.json").string()) + " -o " + from.string() +
                  " --size 48x32 --frames 2 --fps 1000")
                .status,
            0);
  EXPECT_EQ(compare(readPng(noon), readPng(fromFirst), 0).maxAbs, 0.0);
}

// A tiny sweep writes the documented schema; the reference configuration measured against itself
// has no error; the techniques' pixel-light pairs order as their culling promises.
TEST(CliTest, BenchWritesItsSchema) {
  const auto json = out("bench.json"), md = out("bench.md"), plot = out("bench.png");
  const Outcome r = illum(
      "bench " + kSample + " --json " + json.string() + " --md " + md.string() + " --plot " +
      plot.string() +
      " --lights 4,32 --sizes 96x64 --frames 2 --warmup 1 --cutoffs 1/256,1/4096 --hdrs rgba16f");
  ASSERT_EQ(r.status, 0) << r.output;
  // each progress line names the value of the knob the sweep varies
  const Outcome hdrs = illum("bench " + kSample + " --json " + out("hdrs.json").string() +
                             " --techniques deferred-volumes --sizes 16x16 --frames 1 --warmup 0"
                             " --hdrs rgba16f,r11g11b10f");
  ASSERT_EQ(hdrs.status, 0) << hdrs.output;
  EXPECT_NE(hdrs.output.find(" hdr rgba16f: "), std::string::npos) << hdrs.output;
  EXPECT_NE(hdrs.output.find(" hdr r11g11b10f: "), std::string::npos) << hdrs.output;
  // Configurations interleave over rounds: every one runs in round 1 before any in round 2, and
  // round 2 starts one further on.
  const Outcome rounds = illum("bench " + kSample + " --json " + out("rounds.json").string() +
                               " --techniques forward,deferred-volumes,gouraud --sizes 16x16"
                               " --frames 4 --warmup 0 --rounds 2");
  ASSERT_EQ(rounds.status, 0) << rounds.output;
  std::vector<std::string> order;
  const std::regex line("round ([12])/2: ([a-z-]+) ");
  for (auto it = std::sregex_iterator(rounds.output.begin(), rounds.output.end(), line);
       it != std::sregex_iterator(); ++it)
    order.push_back((*it)[1].str() + " " + (*it)[2].str());
  EXPECT_EQ(order, (std::vector<std::string>{"1 forward", "1 deferred-volumes", "1 gouraud",
                                             "2 deferred-volumes", "2 gouraud", "2 forward"}))
      << rounds.output;
  std::ifstream in(json);
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["schema"], "illum-bench/1");
  EXPECT_GT(readPng(plot).width, 100);
  EXPECT_FALSE(j["renderer"].get<std::string>().empty());
  ASSERT_EQ(j["results"].size(), 2u * 8u * 2u);  // light counts x techniques x cutoffs
  std::map<std::string, double> pairs, lit;
  for (const auto& e : j["results"]) {
    for (const char* key : {"technique", "width", "height", "lights", "cutoff", "frame_ms",
                            "passes_ms", "target_bytes", "error"})
      ASSERT_TRUE(e.contains(key)) << key;
    EXPECT_GT(e["frame_ms"]["median"].get<double>(), 0.0);
    EXPECT_LE(e["frame_ms"]["median"].get<double>(), e["frame_ms"]["max"].get<double>());
    EXPECT_LE(e["frame_ms"]["min"].get<double>(), e["frame_ms"]["median"].get<double>());
    EXPECT_EQ(e["frame_ms"]["rounds"].size(), 2u);  // --frames 2: two rounds of the default three
    EXPECT_GE(e["frame_ms"]["spread"].get<double>(), 0.0);
    if (e["technique"] == "default") EXPECT_EQ(e["lighting"], "volumes");  // a few lights: volumes
    if (e["technique"] == "reference") {
      EXPECT_EQ(e["error"]["hdr"]["max"], 0.0);
      EXPECT_EQ(e["error"]["ldr_fraction_over_1"], 0.0);
    }
    if (e["lights"] == 32 && e["cutoff"] == 1.0 / 256 && !e["pixel_light_pairs"].is_null()) {
      pairs[e["technique"]] = e["pixel_light_pairs"].get<double>();
      lit[e["technique"]] = e["pixel_light_pairs_lit"].get<double>();
    }
  }
  // Which pixels a light reaches is the scene's, not the technique's: a culling that dropped a
  // light where it reaches would count fewer.
  EXPECT_GT(lit["deferred-fullscreen"], 0.0);
  EXPECT_LT(lit["deferred-fullscreen"], pairs["deferred-fullscreen"]);
  for (const char* t : {"deferred-volumes", "deferred-tiled", "deferred-clustered", "forward"}) {
    EXPECT_EQ(lit[t], lit["deferred-fullscreen"]) << t;
    EXPECT_LE(lit[t], pairs[t]) << t;
  }
  EXPECT_LT(pairs["deferred-volumes"],
            pairs["deferred-fullscreen"] / 4);  // volumes shade a fraction
  EXPECT_LT(pairs["deferred-tiled"], pairs["deferred-fullscreen"]);
  EXPECT_EQ(pairs["forward"], pairs["deferred-fullscreen"]);  // every light at every covered pixel
  EXPECT_EQ(illum("bench " + kSample + " --json x.json --techniques warp").status, 2);
  // The GPU clock path (timer queries) runs here too; llvmpipe's readings are low but present.
  const Outcome t =
      illum("bench " + kSample + " --json " + json.string() +
            " --techniques deferred-tiled --lights 4 --sizes 32x32 --frames 1 --clock timer");
  ASSERT_EQ(t.status, 0) << t.output;
  std::ifstream again(json);
  const auto timed = nlohmann::json::parse(again);
  EXPECT_NE(timed["clock"].get<std::string>().find("GL_TIME_ELAPSED"), std::string::npos);
  EXPECT_TRUE(timed["results"][0]["passes_ms"].contains("TiledLightingPass"));
}

// An anti-aliasing sweep: every technique but the reference at each point of the cross product,
// each measured against K = 8 (the reference frame's), so the error falls with K; FXAA's entries
// time its pass.
TEST(CliTest, BenchMeasuresAntiAliasingAgainstKEight) {
  const auto json = out("aa.json");
  const Outcome r = illum("bench " + kSample + " --json " + json.string() +
                          " --techniques forward,reference --sizes 48x32 --frames 1 --warmup 0"
                          " --supersamples 1,2 --edge-filters none,fxaa");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find(" supersample 2 edge-filter fxaa: "), std::string::npos) << r.output;
  std::ifstream in(json);
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["reference"]["supersample"], 8);
  ASSERT_EQ(j["results"].size(), 4u + 1u);  // the reference once: one exact sample a pixel
  std::map<std::pair<int, std::string>, double> psnr;
  for (const auto& e : j["results"]) {
    if (e["technique"] == "reference") {
      EXPECT_EQ(e["supersample"], 1);
      continue;
    }
    psnr[{e["supersample"].get<int>(), e["edge_filter"].get<std::string>()}] =
        e["error"]["ldr"]["psnr_db"].get<double>();
    EXPECT_EQ(e["passes_ms"].contains("EdgeFilterPass"), e["edge_filter"] == "fxaa");
  }
  const auto at = [&](int k, const char* filter) { return psnr[{k, filter}]; };
  EXPECT_GT(at(2, "none"), at(1, "none") + 3.0);
  EXPECT_GT(at(1, "fxaa"), at(1, "none"));
}

// --camera N draws from the file's camera N (Cameras.gltf: a perspective and an orthographic one),
// 0 is the default, info lists them, and one past the last is a usage error naming the range.
TEST(CliTest, CameraPicksOneOfTheFilesCameras) {
  const std::string file = quote(testData("gltf/Cameras/glTF-Embedded/Cameras.gltf").string());
  const auto first = out("camera-default.png"), zero = out("camera-0.png"),
             one = out("camera-1.png");
  for (const auto& [args, png] :
       {std::pair{std::string(""), first}, {" --camera 0", zero}, {" --camera 1", one}})
    ASSERT_EQ(illum("render " + file + " -o " + png.string() + " --size 64x48" + args).status, 0)
        << args;
  EXPECT_EQ(readPng(first).rgb, readPng(zero).rgb);
  EXPECT_NE(readPng(zero).rgb, readPng(one).rgb) << "the orthographic camera draws the same";
  const Outcome info = illum("info " + file);
  EXPECT_NE(info.output.find("--camera 1: orthographic, ymag 1"), std::string::npos) << info.output;
  const Outcome past =
      illum("render " + file + " -o " + out("camera-2.png").string() + " --camera 2");
  EXPECT_EQ(past.status, 2);
  EXPECT_NE(past.output.find("--camera 2: "), std::string::npos) << past.output;
  EXPECT_NE(past.output.find("cameras 0 to 1"), std::string::npos) << past.output;
  EXPECT_FALSE(std::filesystem::exists(out("camera-2.png")));
}

TEST(CliTest, InfoReportsTheSceneAndWhatTheFrameNeeds) {
  Outcome r = illum("info " + kBox + " --json");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["triangles"], 12);
  // Box: derived specular (no ks given) but no ka and no emission, so 4 channels of the full 6.
  EXPECT_EQ(j["frame"]["gbuffer"].size(), 4u);
  EXPECT_EQ(j["frame"]["fullGbufferBytesPerPixel"], 56);  // oct16 normals: 4 bytes
  EXPECT_EQ(j["frame"]["gbufferBytesPerPixel"], 40);
  r = illum("info " +
            quote(testData("gltf/LightsPunctualLamp/glTF/LightsPunctualLamp.gltf").string()) +
            " --json 2>/dev/null");
  const auto lamp = nlohmann::json::parse(r.output);
  EXPECT_EQ(lamp["lights"]["point"], 5);
  EXPECT_EQ(lamp["frame"]["lightDraws"]["spheres"], 5);
  r = illum("info " + quote(sample("many_lights.scene.json").string()) + " --json");
  const auto many = nlohmann::json::parse(r.output);
  EXPECT_EQ(many["lights"]["point"], 400);
  // the default for hundreds of lights: tiles, from the coarse light bins
  EXPECT_EQ(many["frame"]["graph"]["passes"][1]["name"], "LightBinPass");
  EXPECT_EQ(many["frame"]["graph"]["passes"][2]["name"], "TiledLightingPass");
  EXPECT_EQ(j["frame"]["graph"]["passes"][1]["name"], "LightingPass");
  r = illum("info " + kSample);
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("0 point, 1 spot, 1 directional"), std::string::npos) << r.output;
  // what moves is listed: the animations as --animation names them, the skins, the morph targets
  const std::string skin =
      quote(testData("gltf/SimpleSkin/glTF-Embedded/SimpleSkin.gltf").string());
  r = illum("info " + skin);
  EXPECT_NE(r.output.find("animations 1 (--animation NAME|INDEX|all|none)"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("0 animation 0: 5.5 s, 1 channels (1 rotation) on 1 nodes, plays"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("skin 0: 2 joints"), std::string::npos) << r.output;
  r = illum("info " + skin + " --json --animation none 2>/dev/null");
  const auto motion = nlohmann::json::parse(r.output);
  EXPECT_EQ(motion["skins"][0]["joints"], 2) << r.output;
  EXPECT_EQ(motion["animations"][0]["plays"], false) << r.output;
  const std::string morph =
      quote(testData("gltf/SimpleMorph/glTF-Embedded/SimpleMorph.gltf").string());
  r = illum("info " + morph + " --json 2>/dev/null");
  EXPECT_EQ(nlohmann::json::parse(r.output)["morphTargets"][0]["targets"], 2) << r.output;
  // A glTF camera on an animated node: each frame of a sequence is drawn from where the node takes
  // it, the frame at 1 s the single render at --time 1.
  nlohmann::json rigged = nlohmann::json::parse(
      std::ifstream(testData("gltf/RiggedSimple/glTF-Embedded/RiggedSimple.gltf")));
  rigged["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}}};
  rigged["nodes"].push_back({{"translation", {0.0, -8.0, 0.0}},
                             {"rotation", {0.7071068, 0, 0, 0.7071068}},
                             {"camera", 0}});
  rigged["nodes"][4]["children"] = {rigged["nodes"].size() - 1};
  const auto moving = freshFolder("cli-moving-camera");
  std::ofstream(moving / "camera.gltf") << rigged.dump();
  const std::string camera = quote((moving / "camera.gltf").string());
  r = illum("render " + camera + " --size 64x48 --frames 2 --fps 1 -o " +
            quote((moving / "seq.png").string()));
  ASSERT_EQ(r.status, 0) << r.output;
  r = illum("render " + camera + " --size 64x48 --time 1 -o " +
            quote((moving / "one.png").string()));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(compare(readPng(moving / "seq_0001.png"), readPng(moving / "one.png"), 0).maxAbs, 0.0);
  EXPECT_GT(
      compare(readPng(moving / "seq_0000.png"), readPng(moving / "seq_0001.png"), 2).fractionOver,
      0.01);
  r = illum("render " + skin + " --animation Walk -o " +
            quote((freshFolder("cli-animation") / "x.png").string()));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(
      r.output.find("--animation 'Walk': no animation of that name or index (0 'animation 0'"),
      std::string::npos)
      << r.output;
}

// A glTF file without lights (most of them) is lit by the default light, named in the log and in
// info; --no-default-light leaves it to its ambient term.
TEST(CliTest, AFileWithoutLightsGetsTheDefaultLightUnlessTurnedOff) {
  Outcome r = illum("info " + kBox + " --json 2>/dev/null");
  ASSERT_EQ(r.status, 0) << r.output;
  auto j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["lights"]["directional"], 1);
  EXPECT_EQ(j["lights"]["default"], true);
  r = illum("info " + kBox + " --json --no-default-light 2>/dev/null");
  j = nlohmann::json::parse(r.output);
  EXPECT_EQ(j["lights"]["directional"], 0);
  EXPECT_EQ(j["lights"]["default"], false);
  const auto lit = out("default_light.png"), unlit = out("no_default_light.png");
  r = illum("render " + kBox + " -o " + lit.string() + " --size 64x48");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("default light"), std::string::npos) << r.output;
  r = illum("render " + kBox + " -o " + unlit.string() + " --size 64x48 --no-default-light");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("no lights"), std::string::npos) << r.output;
  const LdrImage a = readPng(lit), b = readPng(unlit);
  long sumLit = 0, sumUnlit = 0;
  for (std::size_t i = 0; i < a.rgb.size(); ++i) sumLit += a.rgb[i], sumUnlit += b.rgb[i];
  // pbr (the Box names no model): about 1/pi of the light, still far above the ambient alone
  EXPECT_GT(sumLit, 2 * sumUnlit) << "the default light must light the box";
}

// The frame graph at the output size: every resource's bytes, who makes and reads it, and what is
// not run.
TEST(CliTest, InfoPrintsTheFrameGraphWithItsBytes) {
  Outcome r = illum("info " + kBox + " --size 100x50 --json");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto graph = nlohmann::json::parse(r.output)["frame"]["graph"];
  std::map<std::string, nlohmann::json> resources;
  std::size_t frameBytes = 0;
  for (const auto& res : graph["resources"]) {
    resources[res["name"]] = res;
    if (res["kind"] != "imported") frameBytes += res["bytes"].get<std::size_t>();
  }
  EXPECT_EQ(resources["gbuffer.albedo"]["bytes"], 100 * 50 * 8);  // rgba16
  EXPECT_EQ(resources["depth"]["bytes"], 100 * 50 * 4);
  EXPECT_EQ(resources["ldr"]["bytes"], 100 * 50 * 4);
  EXPECT_EQ(resources["hdr"]["createdBy"], "LightingPass");
  EXPECT_EQ(resources["hdr"]["readBy"], nlohmann::json({"ToneMapPass"}));
  EXPECT_EQ(resources["lights"]["createdBy"], "imported");
  EXPECT_EQ(graph["frameBytes"], frameBytes);
  EXPECT_TRUE(graph["dropped"].empty());

  // A G-buffer view reads no radiance: the lighting pass is not run and no HDR target is made.
  r = illum("info " + kBox + " --view albedo --json");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto albedo = nlohmann::json::parse(r.output)["frame"]["graph"];
  EXPECT_EQ(albedo["dropped"], nlohmann::json({"LightingPass"}));
  for (const auto& res : albedo["resources"]) EXPECT_NE(res["name"], "hdr");
  ASSERT_EQ(albedo["passes"].size(), 2u);
  EXPECT_EQ(albedo["passes"][1]["name"], "DebugViewPass");

  r = illum("info " + kBox + " --size 100x50");
  EXPECT_NE(r.output.find("hdr              rgba16f"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("LightingPass -> ToneMapPass"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace illum::test
