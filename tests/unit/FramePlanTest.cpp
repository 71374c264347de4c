// The frame as data: every path's plan holds the rules, and a broken plan is refused when it is
// built.
#include "frame/FramePlan.hpp"
#include "render/FramePaths.hpp"
#include "scene/SceneFile.hpp"
#include "support/Models.hpp"
#include "util/Errors.hpp"

#include <gtest/gtest.h>
#include <algorithm>

namespace illum::test {
namespace {

// A pass that is only its declaration.
class DeclaredPass : public Pass {
public:
  DeclaredPass(const char* name, std::vector<std::string> reads, std::vector<std::string> writes,
               std::vector<std::string> creates)
      : name_(name),
        reads_(std::move(reads)),
        writes_(std::move(writes)),
        creates_(std::move(creates)) {}
  const char* name() const override { return name_; }
  void declare(const FrameSetup&, PassBuilder& io) const override {
    for (const auto& r : reads_) io.read(r);
    for (const auto& w : writes_) io.write(w);
    for (const auto& c : creates_) io.createTexture(c, GL_RGBA16F);
  }
  void execute(const FrameContext&) override {}

private:
  const char* name_;
  std::vector<std::string> reads_, writes_, creates_;
};

const ShadowLayout kNoShadows;

struct Plan {
  std::vector<std::unique_ptr<Pass>> passes;
  Plan& add(const char* name, std::vector<std::string> reads, std::vector<std::string> writes,
            std::vector<std::string> creates) {
    passes.push_back(std::make_unique<DeclaredPass>(name, std::move(reads), std::move(writes),
                                                    std::move(creates)));
    return *this;
  }
  FramePlan build(std::vector<std::string> outputs = {"ldr"}) const {
    const RenderSettings settings;
    const GBufferLayout layout =
        GBufferLayout::make(settings.normals, settings.positions, FrameNeeds::all());
    return FramePlan(passes, FrameSetup{settings, layout, kNoShadows},
                     {{"lights", {ResourceDesc::Kind::Imported, 0, 64}}}, outputs);
  }
};

std::vector<std::string> names(const FramePlan& plan) {
  std::vector<std::string> out;
  for (const auto& s : plan.steps()) out.push_back(s.pass->name());
  return out;
}

std::string planError(const Plan& plan) {
  try {
    plan.build();
  } catch (const std::logic_error& e) {
    return e.what();
  }
  return "";
}

TEST(FramePlanTest, AReadOfWhatNoEarlierPassMakesIsRefused) {
  const std::string e = planError(Plan().add("CullPass", {"tiles"}, {}, {"ldr"}));
  EXPECT_NE(e.find("CullPass uses 'tiles'"), std::string::npos) << e;
  // Order matters: the reader comes before the maker.
  const std::string late =
      planError(Plan().add("Reader", {"x"}, {}, {"ldr"}).add("Maker", {}, {}, {"x"}));
  EXPECT_NE(late.find("Reader uses 'x'"), std::string::npos) << late;
  const std::string write = planError(Plan().add("Changer", {}, {"hdr"}, {"ldr"}));
  EXPECT_NE(write.find("Changer uses 'hdr'"), std::string::npos) << write;
}

TEST(FramePlanTest, AResourceIsCreatedOnce) {
  const std::string e =
      planError(Plan().add("A", {}, {}, {"hdr"}).add("B", {"hdr"}, {}, {"hdr", "ldr"}));
  EXPECT_NE(e.find("B creates 'hdr'"), std::string::npos) << e;
  EXPECT_NE(planError(Plan().add("A", {}, {}, {"lights", "ldr"})).find("A creates 'lights'"),
            std::string::npos);
}

TEST(FramePlanTest, AnOutputNoPassMakesIsRefused) {
  EXPECT_THROW(Plan().add("A", {}, {}, {"hdr"}).build({"hdr", "ldr"}), std::logic_error);
}

TEST(FramePlanTest, APassWhoseResultsNobodyReadsIsDroppedWithThem) {
  Plan passes;  // the plan points at the passes: they outlive it
  const FramePlan plan = passes.add("Shadows", {"lights"}, {}, {"shadow"})
                             .add("Lighting", {"lights"}, {}, {"hdr"})
                             .add("Debug", {"hdr"}, {}, {"ldr"})
                             .build();
  EXPECT_EQ(names(plan), (std::vector<std::string>{"Lighting", "Debug"}));
  EXPECT_EQ(plan.dropped(), std::vector<std::string>{"Shadows"});
  EXPECT_EQ(plan.find("shadow"), nullptr);
  ASSERT_NE(plan.find("hdr"), nullptr);
  EXPECT_EQ(plan.find("hdr")->readers, std::vector<std::string>{"Debug"});
}

TEST(FramePlanTest, AKeptPassMakingWhatNobodyReadsIsRefused) {
  const std::string e = planError(Plan().add("A", {}, {}, {"ldr", "unread"}));
  EXPECT_NE(e.find("A creates 'unread', which nothing reads"), std::string::npos) << e;
}

// A pass that changes a resource needs the pass that made it, even when nothing else reads it.
TEST(FramePlanTest, AChangeKeepsTheResourcesMaker) {
  Plan passes;
  const FramePlan plan = passes.add("Maker", {}, {}, {"hdr"})
                             .add("Unrelated", {}, {}, {"other"})
                             .add("Changer", {}, {"hdr"}, {"ldr"})
                             .build({"ldr", "hdr"});
  EXPECT_EQ(names(plan), (std::vector<std::string>{"Maker", "Changer"}));
}

TEST(FramePlanTest, BytesAreWhatEachResourceCostsAtTheOutputSize) {
  Plan passes;
  const FramePlan plan =
      passes.add("A", {"lights"}, {}, {"hdr"}).add("B", {"hdr"}, {}, {"ldr"}).build();
  EXPECT_EQ(plan.find("hdr")->desc.size(10, 20), 10u * 20u * 8u);  // rgba16f
  EXPECT_EQ(plan.find("lights")->desc.size(10, 20), 64u);          // imported: its own size
  EXPECT_EQ(plan.frameBytes(10, 20), 2u * 10u * 20u * 8u);         // imports are not the frame's
}

// A texture's extent: a fraction of the output, a fixed size that no output changes, layers and
// cube faces, each counted in its bytes.
TEST(FramePlanTest, ATexturesExtentSetsItsBytes) {
  const auto bytes = [](GLenum format, const Extent& e, int w, int h) {
    return ResourceDesc{ResourceDesc::Kind::Texture, format, 0, e}.size(w, h);
  };
  EXPECT_EQ(bytes(GL_RGBA16F, Extent::fraction(0.5), 100, 41), 50u * 21u * 8u);  // rounded
  EXPECT_EQ(bytes(GL_RGBA16F, Extent::fraction(0.001), 100, 40), 8u);            // never below 1x1
  EXPECT_EQ(bytes(GL_DEPTH_COMPONENT32F, Extent::fixed(256, 128), 7, 9), 256u * 128u * 4u);
  EXPECT_EQ(bytes(GL_DEPTH_COMPONENT16, Extent::fixed(64, 64, 3), 7, 9), 64u * 64u * 2u * 3u);
  EXPECT_EQ(bytes(GL_DEPTH_COMPONENT32F, Extent::fixed(32, 32, 2, true), 7, 9),
            32u * 32u * 4u * 12u);
  EXPECT_EQ(Extent::fixed(2048, 2048, 4).describe(), "2048x2048x4");
  EXPECT_EQ(Extent::fixed(512, 512, 2, true).describe(), "512x512 cube x2");
  EXPECT_EQ(Extent::fraction(0.5).describe(), "0.5 output");
  EXPECT_EQ(Extent{}.describe(), "output");
}

// A pass reading a resource if present: a read where an earlier pass makes it (which that keeps),
// nothing where none does; and frame data is a resource that takes no memory.
class OptionalReader : public Pass {
public:
  const char* name() const override { return "Reader"; }
  void declare(const FrameSetup&, PassBuilder& io) const override {
    io.readIfPresent("bins");
    io.readIfPresent("bins.shape");
    io.createTexture("ldr", GL_RGBA8);
  }
  void execute(const FrameContext&) override {}
};
class DataMaker : public Pass {
public:
  const char* name() const override { return "Maker"; }
  void declare(const FrameSetup&, PassBuilder& io) const override {
    io.createBuffer("bins", 256);
    io.createData("bins.shape");
  }
  void execute(const FrameContext&) override {}
};

TEST(FramePlanTest, OptionalReadsAreReadsWherePresentAndNothingElsewhere) {
  Plan alone;
  alone.passes.push_back(std::make_unique<OptionalReader>());
  const FramePlan without = alone.build();
  ASSERT_EQ(without.steps().size(), 1u);
  EXPECT_TRUE(without.steps()[0].io.reads.empty());
  Plan both;
  both.passes.push_back(std::make_unique<DataMaker>());
  both.passes.push_back(std::make_unique<OptionalReader>());
  const FramePlan with = both.build();
  EXPECT_EQ(names(with), (std::vector<std::string>{"Maker", "Reader"}));
  EXPECT_EQ(with.steps()[1].io.reads, (std::vector<std::string>{"bins", "bins.shape"}));
  ASSERT_NE(with.find("bins.shape"), nullptr);
  EXPECT_EQ(with.find("bins.shape")->readers, std::vector<std::string>{"Reader"});
  EXPECT_EQ(with.frameBytes(64, 64), 256u + 64u * 64u * 4u);  // the data costs nothing
  // The reader before the maker: a pass-order mistake, refused rather than read as "absent".
  Plan reversed;
  reversed.passes.push_back(std::make_unique<OptionalReader>());
  reversed.passes.push_back(std::make_unique<DataMaker>());
  EXPECT_NE(
      planError(reversed).find("Reader reads 'bins' if present, but Maker creates it only later"),
      std::string::npos)
      << planError(reversed);
}

// Every frame that bins its lights gives the transparent pass the bins, and no other frame does:
// through optional reads, with no predicate shared between the pass and the frame's composition.
TEST(FramePlanTest, TheTransparentPassReadsTheBinsOfFramesThatHaveThem) {
  const Scene scene = loadScene(testData("gltf/LightsPunctualLamp/glTF/LightsPunctualLamp.gltf"),
                                {.pixels = false});
  for (const Lighting lighting :
       {Lighting::Volumes, Lighting::Fullscreen, Lighting::Tiled, Lighting::Clustered}) {
    RenderSettings s;
    s.lighting = lighting;
    const Frame frame = buildFrame(scene, s);
    const auto* shape = frame.plan.find(resource::kLightBinShape);
    const bool binned = lighting == Lighting::Tiled || lighting == Lighting::Clustered;
    ASSERT_EQ(shape != nullptr, binned) << toString(lighting);
    if (binned)
      EXPECT_NE(std::find(shape->readers.begin(), shape->readers.end(), "TransparentPass"),
                shape->readers.end());
  }
}

// Every path, technique, view and layout plans a valid frame (the rules above hold for each),
// delivers the 8-bit image, and makes the HDR target exactly when the view shows radiance.
TEST(FramePlanTest, EveryFrameTheEngineBuildsHoldsTheRules) {
  const Scene scene =
      loadScene(std::filesystem::path(ILLUM_SOURCE_DIR) / "samples/spot_and_sun.gltf");
  int frames = 0;
  for (const RenderPath path :
       {RenderPath::Deferred, RenderPath::Forward, RenderPath::Gouraud, RenderPath::GouraudFlat})
    for (const Lighting lighting : {Lighting::Auto, Lighting::Volumes, Lighting::Fullscreen,
                                    Lighting::Tiled, Lighting::Clustered})
      for (const View view :
           {View::Final, View::Albedo, View::Normal, View::Depth, View::Position, View::Material,
            View::Ambient, View::Diffuse, View::Specular, View::LightCount})
        for (const PositionEncoding positions :
             {PositionEncoding::Rgba32f, PositionEncoding::Depth24})
          for (const bool full : {false, true}) {
            RenderSettings s;
            s.path = path, s.lighting = lighting, s.view = view, s.positions = positions,
            s.fullGBuffer = full;
            // refused by Renderer::validate
            if (path != RenderPath::Deferred && s.gbufferView()) continue;
            SCOPED_TRACE(std::string(toString(path)) + " " + toString(lighting) + " " +
                         toString(view));
            const Frame frame = buildFrame(scene, s);
            ++frames;
            ASSERT_NE(frame.plan.find("ldr"), nullptr);
            const bool radiance = !s.gbufferView() || view == View::LightCount;
            EXPECT_EQ(frame.plan.find("hdr") != nullptr, radiance);
            EXPECT_EQ(frame.plan.dropped().empty(), radiance);
            for (const auto& c : frame.layout.channels)
              EXPECT_EQ(frame.plan.find(resource::gbuffer(c.name)) != nullptr,
                        path == RenderPath::Deferred);
          }
  EXPECT_EQ(frames, 5 * 10 * 2 * 2 + 3 * 5 * 4 * 2 * 2);
}

// Shadows are modelled only where a light casts: spot_and_sun's spot and sun get a ShadowPass, a
// map layer per cascade and one for the spot, and every lighting pass of every path reads them;
// `--shadows off`, a scene whose lights cast none and a G-buffer view have no shadow pass, map or
// variant.
TEST(FramePlanTest, ShadowsAreModelledOnlyWhereALightCasts) {
  const Scene scene =
      loadScene(std::filesystem::path(ILLUM_SOURCE_DIR) / "samples/spot_and_sun.gltf");
  for (const RenderPath path : {RenderPath::Deferred, RenderPath::Forward, RenderPath::Gouraud})
    for (const Lighting lighting :
         {Lighting::Volumes, Lighting::Fullscreen, Lighting::Tiled, Lighting::Clustered}) {
      RenderSettings s;
      s.path = path, s.lighting = lighting;
      const Frame frame = buildFrame(scene, s);
      ASSERT_EQ(names(frame.plan).front(), "ShadowPass");
      const auto* maps = frame.plan.find(resource::kShadowMaps);
      ASSERT_NE(maps, nullptr);
      EXPECT_EQ(maps->desc.extent, Extent::fixed(1024, 1024, 5));
      EXPECT_EQ(maps->desc.size(1280, 720), 1024u * 1024u * 4u * 5u);  // no output changes it
      EXPECT_TRUE(frame.variants.has("HAS_SHADOWS"));
      for (const auto& step : frame.plan.steps())
        if (std::find(step.io.reads.begin(), step.io.reads.end(), resource::kLights) !=
                step.io.reads.end() &&
            std::string(step.pass->name()) != "ShadowPass" &&
            std::string(step.pass->name()) != "LightBinPass")
          EXPECT_NE(std::find(step.io.reads.begin(), step.io.reads.end(), resource::kShadowMaps),
                    step.io.reads.end())
              << step.pass->name() << " shades without the shadow maps";
    }
  RenderSettings off;
  off.shadows.enabled = false;
  const Frame unshadowed = buildFrame(scene, off);
  EXPECT_EQ(unshadowed.plan.find(resource::kShadowMaps), nullptr);
  EXPECT_FALSE(unshadowed.variants.has("HAS_SHADOWS"));
  const Frame many = buildFrame(
      loadScene(std::filesystem::path(ILLUM_SOURCE_DIR) / "samples/many_lights.scene.json"), {});
  EXPECT_EQ(many.plan.find(resource::kShadowMaps), nullptr);
  RenderSettings albedo;
  albedo.view = View::Albedo;
  const Frame channel = buildFrame(scene, albedo);
  const auto& dropped = channel.plan.dropped();
  EXPECT_NE(std::find(dropped.begin(), dropped.end(), "ShadowPass"), dropped.end());
}

// A casting light past the bounds casts none, and says so; maps past their byte bound are refused.
TEST(FramePlanTest, CastingLightsAreBounded) {
  std::vector<Light> lights;
  for (int i = 0; i < 20; ++i) {
    SpotLight spot;
    spot.outerCone = 0.5f;
    Light l{"spot " + std::to_string(i), spot};
    l.castShadows = true;
    lights.push_back(l);
  }
  ShadowSettings settings;
  ShadowLayout layout = ShadowLayout::of(lights, settings);
  EXPECT_EQ(layout.casters.size(), static_cast<std::size_t>(ShadowLayout::kMaxCasters));
  ASSERT_EQ(layout.dropped.size(), 4u);
  EXPECT_NE(layout.dropped[0].find("light 'spot 16' casts no shadow"), std::string::npos);
  for (auto& l : lights) l.kind = PointLight{};  // a cube each: 6 layers
  layout = ShadowLayout::of(lights, settings);
  EXPECT_EQ(layout.layers, 60);
  EXPECT_EQ(layout.casters.back().firstLayer, 54);
  EXPECT_EQ(layout.dropped.size(), 10u);
  settings.enabled = false;
  EXPECT_TRUE(ShadowLayout::of(lights, settings).casters.empty());
  settings.enabled = true;
  settings.resolution = 8192;
  try {
    ShadowLayout::of(lights, settings);
    ADD_FAILURE() << "60 maps of 8192^2 were accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("over the limit of 1024 MiB"), std::string::npos);
  }
}

}  // namespace
}  // namespace illum::test
