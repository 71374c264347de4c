// glTF animation on the CPU: each interpolation mode against values computed by hand, the clock
// every clip repeats on, posed bounds that hold every posed vertex, and hostile animation data
// refused by name (or, for weights that sum to 0, the documented fallback).
#include "scene/Animation.hpp"
#include "scene/GltfLoader.hpp"
#include "scene/PrimitiveBuilder.hpp"
#include "support/Files.hpp"
#include "support/Models.hpp"
#include "support/Skinning.hpp"
#include "util/Errors.hpp"

#include <gtest/gtest.h>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

namespace illum::test {
namespace {

using nlohmann::json;

Sampler sampler(Interpolation mode, std::vector<float> times, std::vector<float> values,
                int width) {
  Sampler s;
  s.interpolation = mode;
  s.times = std::move(times);
  s.values = std::move(values);
  s.width = width;
  return s;
}

std::vector<double> at(const Sampler& s, double t, bool rotation = false) {
  std::vector<double> out(static_cast<std::size_t>(s.width));
  s.sample(t, rotation, out.data());
  return out;
}

TEST(AnimationTest, StepHoldsEachKeyUntilTheNext) {
  const Sampler s =
      sampler(Interpolation::Step, {0.0f, 1.0f, 2.0f}, {1, 0, 0, 2, 0, 0, 3, 0, 0}, 3);
  EXPECT_EQ(at(s, 0.99)[0], 1.0);
  EXPECT_EQ(at(s, 1.0)[0], 2.0);
  EXPECT_EQ(at(s, 1.5)[0], 2.0);
  EXPECT_EQ(at(s, 7.0)[0], 3.0);   // after the last key: the last
  EXPECT_EQ(at(s, -1.0)[0], 1.0);  // before the first: the first
}

TEST(AnimationTest, LinearInterpolatesTranslations) {
  const Sampler s = sampler(Interpolation::Linear, {1.0f, 3.0f}, {0, 0, 0, 2, 4, 6}, 3);
  const auto v = at(s, 1.5);  // a quarter of the way
  EXPECT_DOUBLE_EQ(v[0], 0.5);
  EXPECT_DOUBLE_EQ(v[1], 1.0);
  EXPECT_DOUBLE_EQ(v[2], 1.5);
}

TEST(AnimationTest, LinearRotationsSlerpAlongTheShorterArc) {
  const float h = static_cast<float>(std::sqrt(0.5));
  // identity to 90 degrees about z; the second written negated, the same rotation the long way
  for (const float sign : {1.0f, -1.0f}) {
    const Sampler s =
        sampler(Interpolation::Linear, {0.0f, 1.0f}, {0, 0, 0, 1, 0, 0, sign * h, sign * h}, 4);
    const auto q = at(s, 1.0 / 3.0, true);  // 30 degrees: slerp, not the normalised lerp's 29.4
    const double half = std::numbers::pi / 12.0;
    EXPECT_NEAR(q[2], std::sin(half), 1e-6) << sign;
    EXPECT_NEAR(q[3], std::cos(half), 1e-6) << sign;
    EXPECT_NEAR(q[0], 0.0, 1e-12);
  }
}

// glTF 2.0 Appendix C by hand: p(s) = (2s³-3s²+1)v0 + td(s³-2s²+s)b0 + (-2s³+3s²)v1 + td(s³-s²)a1.
TEST(AnimationTest, CubicSplineFollowsTheHermiteForm) {
  // keys at 0 and 2 (td = 2): v0 = 0 leaving with slope b0 = 1, v1 = 0 arriving with a1 = 0
  const Sampler s = sampler(Interpolation::CubicSpline, {0.0f, 2.0f}, {9, 0, 1, 0, 0, 9}, 1);
  EXPECT_NEAR(at(s, 1.0)[0], 2.0 * (0.125 - 0.5 + 0.5), 1e-12);           // s = 0.5
  EXPECT_NEAR(at(s, 0.5)[0], 2.0 * (1.0 / 64 - 2.0 / 16 + 0.25), 1e-12);  // s = 0.25
  EXPECT_EQ(at(s, 2.0)[0], 0.0);  // the in-tangent 9 of key 0 and out-tangent 9 of key 1 unused
}

TEST(AnimationTest, ACubicSplineRotationIsNormalised) {
  const float h = static_cast<float>(std::sqrt(0.5));
  // identity to 90 degrees about z, zero tangents: at s = 0.25 the blend is 0.84375 and 0.15625
  const Sampler s =
      sampler(Interpolation::CubicSpline, {0.0f, 1.0f}, {0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0,  //
                                                         0, 0, 0, 0, 0, 0, h, h, 0, 0, 0, 0},
              4);
  const auto q = at(s, 0.25, true);
  const double z = 0.15625 * std::sqrt(0.5), w = 0.84375 + 0.15625 * std::sqrt(0.5);
  const double n = std::sqrt(z * z + w * w);
  EXPECT_NEAR(q[2], z / n, 1e-7);
  EXPECT_NEAR(q[3], w / n, 1e-7);
}

TEST(AnimationTest, ClipsRepeatOverTheirDurationFromZero) {
  Scene scene = loadGltf(testData("gltf/BoxAnimated/glTF-Embedded/BoxAnimated.gltf"));
  ASSERT_EQ(scene.animation.clips.size(), 1u);
  const double d = scene.animation.clips[0].duration;
  EXPECT_NEAR(d, 3.708, 1e-3);  // its longest channel (the other ends at 2.5 s)
  const auto pose = [&](double t) {
    animate(scene, static_cast<float>(t));
    std::vector<glm::mat4> worlds;
    for (const auto& i : scene.instances) worlds.push_back(i.world);
    return worlds;
  };
  const auto early = pose(0.7);
  EXPECT_NE(early, pose(1.9));  // it moves
  for (const double t : {0.7 + d, 0.7 - d, 0.7 + 5 * d}) {
    const auto again = pose(t);
    for (std::size_t i = 0; i < early.size(); ++i)
      for (int c = 0; c < 16; ++c)
        EXPECT_NEAR(again[i][c / 4][c % 4], early[i][c / 4][c % 4], 1e-4) << t;
  }
}

TEST(AnimationTest, TheAnimationOptionChoosesWhatPlays) {
  std::vector<Clip> clips(3);
  clips[0].name = "Survey", clips[1].name = "Walk", clips[2].name = "Run";
  EXPECT_EQ(chooseClips(clips, "all"), (std::vector<bool>{true, true, true}));
  EXPECT_EQ(chooseClips(clips, "none"), (std::vector<bool>{false, false, false}));
  EXPECT_EQ(chooseClips(clips, "Walk"), (std::vector<bool>{false, true, false}));
  EXPECT_EQ(chooseClips(clips, "2"), (std::vector<bool>{false, false, true}));
  clips[0].name = "2";  // an index wins over a name: the panel picks clips by index
  EXPECT_EQ(chooseClips(clips, "2"), (std::vector<bool>{false, false, true}));
  try {
    chooseClips(clips, "Jump");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("1 'Walk'"), std::string::npos) << e.what();
  }
}

// Every vertex the double reference poses lies within the bounds the pose gives the instance, so
// framing, light volumes and transparency order see the mesh where it is drawn.
TEST(AnimationTest, PosedBoundsHoldEveryPosedVertex) {
  for (const char* file : {"gltf/RiggedSimple/glTF-Embedded/RiggedSimple.gltf",
                           "gltf/SimpleSkin/glTF-Embedded/SimpleSkin.gltf",
                           "gltf/SimpleMorph/glTF-Embedded/SimpleMorph.gltf"}) {
    Scene scene = loadGltf(testData(file));
    for (const double t : {0.0, 0.4, 1.0, 1.7, 3.3}) {
      animate(scene, static_cast<float>(t));
      const Scene reference = referencePosed(scene, t);
      for (std::size_t i = 0; i < scene.instances.size(); ++i) {
        const MeshInstance& instance = scene.instances[i];
        ASSERT_TRUE(instance.pose) << file;
        const Bounds& b = instance.pose->bounds;
        const float slack = 1e-4f * (1.0f + b.radius());
        for (const auto& p :
             reference.meshes[static_cast<std::size_t>(reference.instances[i].mesh)].primitives)
          for (const Vertex& v : p.vertices)
            EXPECT_TRUE(glm::all(glm::greaterThanEqual(v.position, b.min - slack)) &&
                        glm::all(glm::lessThanEqual(v.position, b.max + slack)))
                << file << " at t " << t;
      }
    }
  }
}

TEST(AnimationTest, RiggedSimpleBends) {
  Scene scene = loadGltf(testData("gltf/RiggedSimple/glTF-Embedded/RiggedSimple.gltf"));
  ASSERT_EQ(scene.hierarchy.skins.size(), 1u);
  EXPECT_EQ(scene.hierarchy.skins[0].joints.size(), 2u);
  const Scene rest = referencePosed(scene, 0.0), bent = referencePosed(scene, 1.0);
  double moved = 0.0;
  const auto& a = rest.meshes.back().primitives[0].vertices;
  const auto& b = bent.meshes.back().primitives[0].vertices;
  for (std::size_t v = 0; v < a.size(); ++v)
    moved = std::max(moved, double(glm::length(a[v].position - b[v].position)));
  EXPECT_GT(moved, 0.5);  // its top swings by about a unit
}

// Hostile animation data: RiggedSimple or SimpleMorph with one edit, and the fault the error names.
std::filesystem::path edited(const std::string& name, const char* model,
                             const std::function<void(json&)>& edit) {
  json j = json::parse(std::ifstream(testData(model)));
  edit(j);
  const auto file = freshFolder("animation-" + name) / (name + ".gltf");
  std::ofstream(file) << j.dump();
  return file;
}

// An accessor of floats in a buffer of its own (a data URI), for keyframes a test writes.
int floats(json& j, const std::vector<float>& values, const char* type) {
  std::string bytes(reinterpret_cast<const char*>(values.data()), values.size() * 4);
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string base64;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t have = std::min<std::size_t>(3, bytes.size() - i);
    unsigned n = 0;
    for (std::size_t k = 0; k < 3; ++k)
      n = n << 8 | (k < have ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t c = 0; c < 4; ++c)
      base64 += c <= have ? digits[(n >> (18 - 6 * c)) & 63] : '=';
  }
  const int components = std::string(type) == "VEC3" ? 3 : std::string(type) == "VEC4" ? 4 : 1;
  j["buffers"].push_back(
      {{"byteLength", bytes.size()}, {"uri", "data:application/octet-stream;base64," + base64}});
  j["bufferViews"].push_back({{"buffer", j["buffers"].size() - 1}, {"byteLength", bytes.size()}});
  j["accessors"].push_back({{"bufferView", j["bufferViews"].size() - 1},
                            {"componentType", 5126},
                            {"count", values.size() / static_cast<std::size_t>(components)},
                            {"type", type}});
  return static_cast<int>(j["accessors"].size()) - 1;
}

TEST(AnimationTest, HostileAnimationDataIsRefusedByName) {
  const char* rigged = "gltf/RiggedSimple/glTF-Embedded/RiggedSimple.gltf";
  const char* morph = "gltf/SimpleMorph/glTF-Embedded/SimpleMorph.gltf";
  struct Case {
    const char* name;
    const char* model;
    std::function<void(json&)> edit;
    const char* fault;
  };
  const std::vector<Case> cases = {
      {"joint-outside-the-scene", rigged,
       [](json& j) {
         j["nodes"].push_back({{"name", "stray"}});
         j["skins"][0]["joints"][1] = j["nodes"].size() - 1;
       },
       "joint node 5 is not in the scene drawn"},
      {"missing-joint", rigged, [](json& j) { j["skins"][0]["joints"][1] = 99; },
       "joint node 99 does not exist"},
      {"too-many-joints", rigged,
       [](json& j) { j["skins"][0]["joints"] = std::vector<int>(1025, 3); },
       "over the limit of 1024"},
      {"joint-past-the-skin", rigged, [](json& j) { j["skins"][0]["joints"] = {3}; },
       "names joint 1, but skin 0 has 1 joints"},
      {"unsorted-times", rigged,
       [](json& j) {
         j["animations"][0]["samplers"][0]["input"] = floats(j, {0, 2, 1}, "SCALAR");
         j["animations"][0]["samplers"][0]["output"] = floats(j, std::vector<float>(9, 0), "VEC3");
       },
       "keyframe times must increase (time 2 is not after time 1)"},
      {"nan-time", rigged,
       [](json& j) {
         j["animations"][0]["samplers"][0]["input"] =
             floats(j, {0, std::numeric_limits<float>::quiet_NaN()}, "SCALAR");
         j["animations"][0]["samplers"][0]["output"] = floats(j, std::vector<float>(6, 0), "VEC3");
       },
       "keyframe time 1 is not finite"},
      {"nan-value", rigged,
       [](json& j) {
         j["animations"][0]["samplers"][0]["input"] = floats(j, {0, 1}, "SCALAR");
         j["animations"][0]["samplers"][0]["output"] =
             floats(j, {0, 0, 0, 0, std::numeric_limits<float>::infinity(), 0}, "VEC3");
       },
       "a keyframe value is not finite"},
      {"key-count-mismatch", rigged,
       [](json& j) {
         j["animations"][0]["samplers"][0]["input"] = floats(j, {0, 1, 2}, "SCALAR");
       },
       "3 keyframe times need 3 output elements, it has 50"},
      {"keyframe-bomb", rigged,
       [](json& j) {
         j["accessors"].push_back(
             {{"componentType", 5126}, {"count", 1 << 25}, {"type", "SCALAR"}});
         j["accessors"].push_back({{"componentType", 5126}, {"count", 1 << 25}, {"type", "VEC3"}});
         j["animations"][0]["samplers"][0]["input"] = j["accessors"].size() - 2;
         j["animations"][0]["samplers"][0]["output"] = j["accessors"].size() - 1;
       },
       "33554432 keyframes, over the limit of 16777216"},
      {"bad-interpolation", rigged,
       [](json& j) { j["animations"][0]["samplers"][0]["interpolation"] = "BEZIER"; },
       "interpolation 'BEZIER' is not STEP, LINEAR or CUBICSPLINE"},
      {"weights-without-targets", rigged,
       [](json& j) { j["animations"][0]["channels"][0]["target"]["path"] = "weights"; },
       "whose mesh has no morph targets"},
      {"animated-matrix", rigged,
       [](json& j) { j["animations"][0]["channels"][0]["target"]["node"] = 3; },
       "which has a matrix"},
      {"missing-sampler", rigged, [](json& j) { j["animations"][0]["channels"][0]["sampler"] = 9; },
       "refers to sampler 9"},
      {"too-many-targets", morph,
       [](json& j) {
         auto& p = j["meshes"][0]["primitives"][0];
         p["targets"] = std::vector<json>(257, p["targets"][0]);
         j["meshes"][0].erase("weights");
         j.erase("animations");
       },
       "257 morph targets, over the limit of 256"},
      {"weight-count", morph, [](json& j) { j["meshes"][0]["weights"] = {0.5}; },
       "1 morph weights for 2 morph targets"},
      {"inverse-bind-bomb", rigged,
       [](json& j) {
         j["accessors"].push_back({{"componentType", 5126}, {"count", 1 << 21}, {"type", "MAT4"}});
         j["skins"][0]["inverseBindMatrices"] = j["accessors"].size() - 1;
       },
       "inverseBindMatrices: 33554432 more would pass the limit of 16777216"},
      {"joints-without-weights", rigged,
       [](json& j) { j["meshes"][0]["primitives"][0]["attributes"].erase("WEIGHTS_0"); },
       "JOINTS_0 without WEIGHTS_0"},
  };
  for (const Case& c : cases) {
    const auto file = edited(c.name, c.model, c.edit);
    try {
      loadGltf(file);
      ADD_FAILURE() << c.name << " loaded";
    } catch (const Error& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(c.fault), std::string::npos) << c.name << ": " << message;
      EXPECT_NE(message.find(file.filename().string()), std::string::npos) << message;
    }
  }
}

// Weights summing to 0 (an accessor with no bufferView is zeros): the documented fallback is a
// vertex that stays where its mesh's node puts it, not a NaN.
TEST(AnimationTest, WeightsSummingToZeroLeaveTheVertexUnskinned) {
  const auto file =
      edited("zero-weights", "gltf/RiggedSimple/glTF-Embedded/RiggedSimple.gltf", [](json& j) {
        j["accessors"][4].erase("bufferView");
        j["accessors"][4].erase("byteOffset");
      });
  Scene scene = loadGltf(file);
  const Primitive& p = scene.meshes[0].primitives[0];
  for (const glm::vec4& w : p.weights) EXPECT_EQ(w, glm::vec4(0.0f));
  animate(scene, 1.0f);
  const Scene posed = referencePosed(scene, 1.0);
  const auto& moved = posed.meshes.back().primitives[0].vertices;
  for (std::size_t v = 0; v < moved.size(); ++v)
    EXPECT_EQ(moved[v].position, p.vertices[v].position);
  EXPECT_EQ(scene.instances[0].pose->bounds.min, p.bounds.min);  // the rest bounds
}

// A clip lasts as long as its longest sampler, even one whose node is not drawn.
TEST(AnimationTest, AClipLastsAsLongAsItsLongestSampler) {
  const auto file =
      edited("long-sampler", "gltf/RiggedSimple/glTF-Embedded/RiggedSimple.gltf", [](json& j) {
        j["nodes"].push_back({{"name", "not in the scene"}});
        auto& a = j["animations"][0];
        a["samplers"].push_back({{"input", floats(j, {0, 9}, "SCALAR")},
                                 {"output", floats(j, std::vector<float>(6, 0), "VEC3")}});
        a["channels"].push_back(
            {{"sampler", a["samplers"].size() - 1},
             {"target", {{"node", j["nodes"].size() - 1}, {"path", "translation"}}}});
      });
  const Scene scene = loadGltf(file);
  EXPECT_DOUBLE_EQ(scene.animation.clips[0].duration, 9.0);
  EXPECT_EQ(scene.animation.clips[0].channels.size(), 3u);  // the undrawn node's channel left out
}

// Weights too small to divide by (subnormal: 1 / sum is infinite) leave the vertex unskinned
// rather than NaN.
TEST(AnimationTest, SubnormalWeightsLeaveTheVertexUnskinned) {
  PrimitiveInput in;
  in.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  in.joints = {std::vector<float>(12, 0.0f)};
  in.weights = {{1e-40f, 1e-40f, 0, 0, 1e-40f, 0, 0, 0, 1, 0, 0, 0}};
  Primitive p;
  BuildReport report;
  ASSERT_TRUE(buildPrimitive(in, p, report));
  EXPECT_EQ(report.unweighted, 2u);
  for (const glm::vec4& w : p.weights)
    for (int c = 0; c < 4; ++c) EXPECT_TRUE(std::isfinite(w[c]));
  EXPECT_EQ(p.weights[2], glm::vec4(1, 0, 0, 0));
}

// Lights and cameras on an animated node move with it.
TEST(AnimationTest, LightsAndCamerasFollowTheirNodes) {
  const auto file =
      edited("light-on-a-bone", "gltf/RiggedSimple/glTF-Embedded/RiggedSimple.gltf", [](json& j) {
        j["extensionsUsed"] = {"KHR_lights_punctual"};
        j["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "point"}}};
        j["cameras"] = {
            {{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}}};
        // on a child of the animated bone, off its axis, so that the bone's turn moves it
        j["nodes"].push_back({{"translation", {0.0, 0.0, 2.0}},
                              {"camera", 0},
                              {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
        j["nodes"][4]["children"] = {j["nodes"].size() - 1};
      });
  Scene scene = loadGltf(file);
  ASSERT_EQ(scene.lights.size(), 1u);
  const auto where = [&](double t) {
    animate(scene, static_cast<float>(t));
    return std::pair(std::get<PointLight>(scene.lights[0].kind).position,
                     glm::vec3(scene.camera->world[3]));
  };
  const auto [light0, camera0] = where(0.0);
  const auto [light1, camera1] = where(1.0);
  EXPECT_GT(glm::length(light1 - light0), 0.1f);
  EXPECT_LT(glm::length(camera1 - light1), 1e-5f);  // one node carries both
  EXPECT_LT(glm::length(camera0 - light0), 1e-5f);
}

// Keys that take a world transform past single precision (a bone scaled by 1e20 over a child
// scaled by 1e20): the light on it stays where it was and the mesh on it is hidden, so no Inf
// reaches a pixel.
TEST(AnimationTest, APoseBeyondSinglePrecisionHidesRatherThanOverflows) {
  const auto file =
      edited("overflow", "gltf/RiggedSimple/glTF-Embedded/RiggedSimple.gltf", [](json& j) {
        j["extensionsUsed"] = {"KHR_lights_punctual"};
        j["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "point"}}};
        j["nodes"].push_back({{"scale", {1e20, 1e20, 1e20}},
                              {"mesh", 0},
                              {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
        j["nodes"][4]["children"] = {j["nodes"].size() - 1};
        auto& sampler = j["animations"][0]["samplers"][2];  // the bone's scale
        sampler["input"] = floats(j, {0, 1}, "SCALAR");
        sampler["output"] = floats(j, {1, 1, 1, 1e20f, 1e20f, 1e20f}, "VEC3");
      });
  Scene scene = loadGltf(file);
  ASSERT_EQ(scene.instances.size(), 2u);
  const glm::vec3 before = std::get<PointLight>(scene.lights[0].kind).position;
  animate(scene, 1.0f);
  const glm::vec3 after = std::get<PointLight>(scene.lights[0].kind).position;
  EXPECT_EQ(after, before);
  EXPECT_TRUE(std::isfinite(after.x) && std::isfinite(after.y) && std::isfinite(after.z));
  // the child comes first, depth first under the bone; the skinned cylinder after it
  EXPECT_EQ(scene.instances[0].world, glm::mat4(0.0f));  // the mesh on the child: hidden
  animate(scene, 0.0f);
  EXPECT_NE(scene.instances[0].world, glm::mat4(0.0f));  // back within range, drawn again
}

}  // namespace
}  // namespace illum::test
