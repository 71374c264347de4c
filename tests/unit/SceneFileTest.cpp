#include "scene/SceneFile.hpp"
#include "support/Models.hpp"
#include "util/Errors.hpp"

#include <gtest/gtest.h>
#include <fstream>

namespace illum::test {
namespace {

std::filesystem::path write(const std::string& name, const std::string& json) {
  const auto path = std::filesystem::temp_directory_path() / ("illum_" + name + ".scene.json");
  std::ofstream(path) << json;
  return path;
}

std::string failure(const std::filesystem::path& file) {
  try {
    loadScene(file);
  } catch (const Error& e) {
    return e.what();
  }
  return "(loaded)";
}

struct BadCase {
  const char* name;
  const char* json;
  const char* message;  // expected after "FILE: "
};

const BadCase kBad[] = {
    {"typo", R"({"objetcs": []})", "objetcs: unknown key (expected one of:"},
    {"ambient", R"({"ambient": "grey"})", "ambient: expected [x, y, z]"},
    {"intensity", R"({"lights": [{"type": "point", "intensity": "bright"}]})",
     "lights[0].intensity: expected a number"},
    {"negative", R"({"lights": [{"type": "point", "intensity": -1}]})",
     "lights[0].intensity: expected a number in [0,"},
    {"lighttype", R"({"lights": [{"type": "area"}]})",
     "lights[0].type: expected point|spot|directional"},
    {"shape", R"({"objects": [{"shape": "cone"}]})", "objects[0].shape: expected sphere|plane|box"},
    {"noshape", R"({"objects": [{"position": [0, 0, 0]}]})", "objects[0].shape: each object needs"},
    {"material", R"({"objects": [{"shape": "box", "material": "nope"}]})",
     "objects[0].material: no material named \"nope\""},
    {"kd", R"({"materials": {"red": {"kd": [1, 0]}}})", "materials.red.kd: expected [x, y, z]"},
    {"inline", R"({"objects": [{"shape": "box", "material": {"kd": "red"}}]})",
     "objects[0].material.kd: expected [x, y, z]"},
    {"matkey", R"({"materials": {"red": {"colour": [1, 0, 0]}}})",
     "materials.red.colour: unknown key"},
    {"generator", R"({"lights": [{"generate": "spiral"}]})",
     "lights[0].generate: expected grid|random"},
    {"count", R"({"lights": [{"generate": "random", "count": 2.5}]})",
     "lights[0].count: expected a whole number"},
    {"orbit", R"({"lights": [{"generate": "random", "orbit": {"speed": 2}}]})",
     "lights[0].orbit.speed: unknown key"},
    {"sun", R"({"sun": {"period": 0}})", "sun.period: expected a number in [0.01,"},
    {"castshadows", R"({"lights": [{"type": "spot", "castShadows": "yes"}]})",
     "lights[0].castShadows: expected true or false"},
    {"suncasts", R"({"sun": {"castShadows": 1}})", "sun.castShadows: expected true or false"},
    // a float's bound printed as written, not as its double (0.4000000059604645)
    {"zfar", R"({"camera": {"position": [0, 0, 5], "znear": 0.4, "zfar": 0.3}})",
     "camera.zfar: expected a number in [0.40004, 1000000000000], got 0.3"},
    {"camera", R"({"camera": {"position": [1, 1, 1], "target": [1, 1, 1]}})",
     "camera.target: must differ"},
    {"path", R"({"path": "raytraced"})", "path: expected deferred|forward|gouraud|gouraud-flat"},
    {"scale", R"({"objects": [{"shape": "box", "scale": 0}]})",
     "objects[0].scale: must not be zero"},
    {"gltf", R"({"objects": [{"gltf": "missing.gltf"}]})", "missing.gltf': no such file"},
    {"notjson", R"({"objects": [)", "not valid JSON"},
    {"notobject", R"([1, 2])", "the scene must be an object"},
    // Hostile input: silently wrong before, now refused.
    {"twice", R"({"ambient": [0, 0, 0], "ambient": [1, 1, 1]})",
     "key 'ambient' is given twice in one object"},
    {"repeat", R"({"objects": [{"shape": "box", "repeat": {"count": 1.9}}]})",
     "objects[0].repeat.count: expected whole numbers"},
    {"sunaxis", R"({"sun": {"axis": [0, 0, 0]}})", "sun.axis: must not be zero"},
    {"sunrise", R"({"sun": {"sunrise": [0, 0, 0]}})", "sun.sunrise: must not be zero"},
    {"sunparallel", R"({"sun": {"axis": [0, 0, 1], "sunrise": [0, 0, -1]}})",
     "sun.sunrise: must not be parallel to the axis"},
    {"absolute", R"({"objects": [{"gltf": "/elsewhere/x.gltf"}]})",
     "objects[0].gltf: '/elsewhere/x.gltf' is an absolute path"},
    {"system", R"({"objects": [{"gltf": "../../../../../../../../../../../proc/self/environ"}]})",
     "/proc, not a scene's"},
    {"nulkey", "{\"a\\u0000b\": 1}",
     "a\\x00b: unknown key"},  // the NUL no longer cuts the message short
    {"nulpath", R"({"objects": [{"gltf": "x.gltf\u0000y"}]})", "the path holds a NUL byte"},
    {"overflow", R"({"time": 1e309})", "not valid JSON: number overflow"},
    // Bombs: bounded from the counts, before generating or building anything.
    {"grid", R"({"lights": [{"generate": "grid", "count": 1048576}]})",
     "generated lights: 1099511627776 more would pass the limit of 65536"},
    {"generators",
     R"({"lights": [{"generate": "random", "count": 40000}, {"generate": "random", "count": 40000}]})",
     "generated lights: 40000 more would pass the limit of 65536"},
    {"triangles",
     R"({"objects": [{"shape": "sphere", "rings": 1024, "repeat": {"count": [1000, 1, 100]}}]})",
     "triangles drawn a frame (all instances): 4190208 more would pass the limit of 67108864"},
    {"instances",
     R"({"objects": [)"
     R"({"shape": "box", "repeat": {"count": [100, 100, 10]}}, {"shape": "box", "repeat": {"count": [100, 100, 10]}},)"
     R"({"shape": "box", "repeat": {"count": [100, 100, 10]}}, {"shape": "box", "repeat": {"count": [100, 100, 10]}},)"
     R"({"shape": "box", "repeat": {"count": [100, 100, 10]}}, {"shape": "box", "repeat": {"count": [100, 100, 10]}},)"
     R"({"shape": "box", "repeat": {"count": [100, 100, 10]}}, {"shape": "box", "repeat": {"count": [100, 100, 10]}},)"
     R"({"shape": "box", "repeat": {"count": [100, 100, 10]}}, {"shape": "box", "repeat": {"count": [100, 100, 10]}},)"
     R"({"shape": "box", "repeat": {"count": [100, 100, 10]}}]})",
     "objects[10] mesh instances: 100000 more would pass the limit of 1048576"},
};

class SceneFileErrorTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(SceneFileErrorTest, NamesTheFileTheKeyAndWhatWasExpected) {
  const BadCase c = GetParam();
  const auto file = write(c.name, c.json);
  const std::string what = failure(file);
  EXPECT_NE(what.find(file.string()), std::string::npos) << what;
  EXPECT_NE(what.find(c.message), std::string::npos) << what;
}

INSTANTIATE_TEST_SUITE_P(Cases, SceneFileErrorTest, ::testing::ValuesIn(kBad),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(SceneFileTest, EverySampleLoads) {
  // the lights, and how many cast shadows: the sun and its lamps, the spots, none of the 400
  const std::tuple<const char*, std::size_t, std::size_t> samples[] = {
      {"tp3.scene.json", 1, 0},
      {"many_lights.scene.json", 400, 0},
      {"sun.scene.json", 4, 4},
      {"spots.scene.json", 4, 3}};
  for (const auto& [name, lights, casting] : samples) {
    const Scene s = loadScene(sample(name));
    EXPECT_EQ(s.lights.size(), lights) << name;
    EXPECT_EQ(static_cast<std::size_t>(std::count_if(s.lights.begin(), s.lights.end(),
                                                     [](const Light& l) { return l.castShadows; })),
              casting)
        << name;
    EXPECT_TRUE(s.camera) << name;
    EXPECT_GT(s.triangleCount(), 1000u) << name;
  }
  EXPECT_GT(loadScene(sample("many_lights.scene.json")).triangleCount(),
            20000u);  // a field of objects
}

// A scene file in a folder of scenes places a model from a sibling folder ("../models/..."), as
// real layouts have it; only an absolute path needs --unconfined.
TEST(SceneFileTest, ASiblingFoldersModelLoads) {
  const auto root = std::filesystem::temp_directory_path() / "illum_layout";
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root / "scenes");
  std::filesystem::create_directories(root / "models");
  for (const char* f : {"Box.gltf", "Box0.bin"})
    std::filesystem::copy_file(testData("gltf/Box/glTF") / f, root / "models" / f);
  const auto file = root / "scenes" / "box.scene.json";
  std::ofstream(file) << R"({"objects": [{"gltf": "../models/Box.gltf"}]})";
  EXPECT_EQ(loadScene(file).triangleCount(), 12u);
  std::ofstream(file) << R"({"objects": [{"gltf": ")" << (root / "models/Box.gltf").string()
                      << R"("}]})";
  EXPECT_NE(failure(file).find("is an absolute path"), std::string::npos) << failure(file);
  EXPECT_EQ(loadScene(file, {.confine = false}).triangleCount(), 12u);
}

// A camera given in part frames the scene for the rest: with only "yfov", or only a "target", the
// whole scene (a box far from the origin, where the default eye would sit inside nothing) lies in
// front of the camera and inside its field of view and depth range; a given position is kept.
TEST(SceneFileTest, APartialCameraFramesTheScene) {
  const std::string objects =
      R"("objects": [{"shape": "box", "material": "m", "position": [40, 3, -20], "scale": 4}],
         "materials": {"m": {"kd": [0.5, 0.5, 0.5]}})";
  for (const std::string camera :
       {R"({"yfov": 0.5})", R"({"target": [40, 3, -20]})", R"({"yfov": 1.2, "znear": 0.5})"}) {
    SCOPED_TRACE(camera);
    const Scene s = loadScene(write("partial", "{" + objects + R"(, "camera": )" + camera + "}"));
    ASSERT_TRUE(s.camera);
    const glm::dmat4 toClip = glm::dmat4(s.camera->projection(1.0f)) * s.camera->view();
    const Bounds b = s.bounds();
    for (int i = 0; i < 8; ++i) {
      const glm::dvec4 corner(i & 1 ? b.max.x : b.min.x, i & 2 ? b.max.y : b.min.y,
                              i & 4 ? b.max.z : b.min.z, 1.0);
      const glm::dvec4 q = toClip * corner;
      ASSERT_GT(q.w, 0.0) << "corner " << i << " behind the camera";
      for (int k = 0; k < 3; ++k) EXPECT_LE(std::abs(q[k] / q.w), 1.0) << "corner " << i;
    }
  }
  const Scene given = loadScene(
      write("partial", "{" + objects + R"(, "camera": {"position": [0, 0, 5], "yfov": 0.5}})"));
  EXPECT_LT(glm::length(glm::vec3(given.camera->world[3]) - glm::vec3(0, 0, 5)), 1e-5f);
}

// many_lights' boxes stand between its spheres, not inside them (a grid laid on the spheres' showed
// them as pedestals only): no two objects on the floor overlap.
TEST(SceneFileTest, ManyLightsObjectsDoNotOverlap) {
  const Scene s = loadScene(sample("many_lights.scene.json"));
  std::vector<std::pair<glm::vec3, glm::vec3>> local;  // each mesh's bounds
  for (const auto& mesh : s.meshes) {
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const auto& p : mesh.primitives)
      for (const auto& v : p.vertices) lo = glm::min(lo, v.position), hi = glm::max(hi, v.position);
    local.emplace_back(lo, hi);
  }
  std::vector<std::pair<glm::vec3, glm::vec3>>
      placed;  // each object's world bounds but the floor's
  for (const auto& i : s.instances) {
    const auto& [lo, hi] = local[static_cast<std::size_t>(i.mesh)];
    if (hi.y - lo.y < 1e-6f) continue;  // the floor
    glm::vec3 a(1e30f), b(-1e30f);
    for (int k = 0; k < 8; ++k) {
      const glm::vec3 c(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z);
      const glm::vec3 w(i.world * glm::vec4(c, 1.0f));
      a = glm::min(a, w), b = glm::max(b, w);
    }
    placed.emplace_back(a, b);
  }
  ASSERT_EQ(placed.size(), 181u);  // 100 spheres and 81 boxes
  for (std::size_t m = 0; m < placed.size(); ++m)
    for (std::size_t n = m + 1; n < placed.size(); ++n) {
      const bool apart = glm::any(glm::lessThan(placed[m].second, placed[n].first)) ||
                         glm::any(glm::lessThan(placed[n].second, placed[m].first));
      EXPECT_TRUE(apart) << "objects " << m << " and " << n << " overlap";
    }
}

TEST(SceneFileTest, ObjectsLightsAndGeneratorsAreBuiltAsWritten) {
  const auto file = write("good", R"({
    "materials": {"red": {"kd": [0.8, 0.1, 0.1], "shininess": 40, "model": "toon"}},
    "objects": [{"shape": "sphere", "rings": 8, "material": "red", "position": [1, 2, 3], "scale": 2,
                 "repeat": {"count": [3, 1, 2], "spacing": [4, 0, 4]}},
                {"shape": "box", "material": {"kd": [0, 0, 1]}, "position": [0, -5, 0]}],
    "lights": [{"type": "spot", "position": [0, 5, 0], "target": [0, 0, 0], "inner": 0.2, "outer": 0.4, "exponent": 3},
               {"generate": "grid", "count": 3, "min": [-1, 1, -1], "max": [1, 1, 1], "range": 2,
                "orbit": {"radius": 0.5, "period": 4}}],
    "path": "forward", "model": "blinn-phong", "time": 0})");
  Scene s = loadScene(file);
  ASSERT_EQ(s.instances.size(), 7u);
  EXPECT_EQ(s.materials.at(1).diffuseFactor(), glm::vec3(0, 0, 1));  // the box's inline material
  EXPECT_FLOAT_EQ(s.instances[0].world[0][0], 2.0f);
  EXPECT_FLOAT_EQ(s.instances[0].world[3].x, 1.0f - 4.0f);  // copies centred on the position
  EXPECT_EQ(s.materials[0].model, ShadingModel::Toon);
  ASSERT_EQ(s.lights.size(), 1u + 9u);
  const auto& spot = std::get<SpotLight>(s.lights[0].kind);
  EXPECT_NEAR(spot.direction.y, -1.0f, 1e-6f);
  EXPECT_FLOAT_EQ(spot.exponent, 3.0f);
  EXPECT_EQ(s.animation.orbits.size(), 9u);
  EXPECT_EQ(*s.defaultPath, "forward");
  regenerateLights(s, 4.0f);  // a grid doubles each side
  EXPECT_EQ(s.lights.size(), 1u + 36u);
  EXPECT_EQ(s.animation.orbits.size(), 36u);
}

}  // namespace
}  // namespace illum::test
