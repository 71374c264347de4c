// Ctrl+S (tools/viewer/SceneSave): the scene file it writes loads back to the camera and lights the
// viewer showed, whatever they came from (a glTF file's own lights, a scene file's, generators, the
// sun), and it never replaces a file.
#include "scene/SceneFile.hpp"
#include "support/Files.hpp"
#include "support/Models.hpp"
#include "util/Errors.hpp"
#include "viewer/SceneSave.hpp"

#include <gtest/gtest.h>
#include <algorithm>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

namespace illum::viewer {
namespace {

namespace fs = std::filesystem;

void expectSameLights(const Scene& saved, const Scene& shown) {
  ASSERT_EQ(saved.lights.size(), shown.lights.size());
  for (std::size_t i = 0; i < shown.lights.size(); ++i) {
    SCOPED_TRACE("light " + std::to_string(i));
    const auto a = saved.lights[i].pack(glm::dmat4(1.0), 1.0f / 256);
    const auto b = shown.lights[i].pack(glm::dmat4(1.0), 1.0f / 256);
    EXPECT_EQ(saved.lights[i].type(), shown.lights[i].type());
    EXPECT_NEAR(glm::length(a.positionRange - b.positionRange), 0.0f, 1e-4f);
    EXPECT_NEAR(glm::length(a.directionType - b.directionType), 0.0f, 1e-4f);
    EXPECT_NEAR(glm::length(a.radiance - b.radiance), 0.0f, 1e-4f);
    EXPECT_NEAR(glm::length(a.spot - b.spot), 0.0f, 1e-4f);
  }
}

// The camera looks from the same place in the same direction.
void expectSameCamera(const Camera& saved, const Camera& shown) {
  EXPECT_NEAR(glm::length(glm::vec3(saved.world[3]) - glm::vec3(shown.world[3])), 0.0f, 1e-3f);
  EXPECT_NEAR(glm::length(glm::vec3(saved.world[2]) - glm::vec3(shown.world[2])), 0.0f, 1e-4f);
  EXPECT_NEAR(saved.yfov, shown.yfov, 1e-6f);
}

Camera movedCamera(const Scene& scene) {
  Camera c = scene.camera.value_or(Camera{});
  c.world = glm::inverse(
      glm::mat4(glm::lookAt(glm::vec3(3, 4, 9), glm::vec3(0.5f, 0, 0), glm::vec3(0, 1, 0))));
  return c;
}

TEST(SceneSaveTest, ASceneFileWithAGltfGeneratorsAndTheSunLoadsBackAsShown) {
  const fs::path dir = test::freshFolder("scene-save/file");
  fs::copy_file(test::sample("spot_and_sun.gltf"), dir / "spot_and_sun.gltf");
  {
    std::ofstream(dir / "mix.scene.json") << R"({
      "objects": [{"gltf": "spot_and_sun.gltf", "position": [1, 0, 0]}, {"shape": "box"}],
      "lights": [{"type": "point", "name": "lamp", "position": [0, 2, 0], "range": 4, "intensity": 3},
                 {"generate": "grid", "count": 3, "min": [-2, 0, -2], "max": [2, 1, 2], "range": 1}],
      "sun": {"period": 10}})";
  }
  Scene shown = loadScene(dir / "mix.scene.json");
  const std::size_t gltfLights = shown.fixedLights - 2;  // before the lamp and the sun's light
  ASSERT_GT(gltfLights, 0u);
  std::get<PointLight>(shown.lights[gltfLights].kind).position += glm::vec3(1, 0, 0);
  std::visit([](auto& l) { l.intensity *= 2.0f; }, shown.lights[0].kind);  // the glTF's first
  regenerateLights(shown, 2.0f);                                           // L
  const Camera camera = movedCamera(shown);
  animate(shown, 2.5f);  // where the sun is in the saved file's "time"

  const fs::path file = saveScene(shown, sourceJson(shown), camera, 2.5f, 2.0f, dir);
  EXPECT_EQ(file, dir / "mix.view-000.scene.json");
  Scene saved = loadScene(file);
  expectSameLights(saved, shown);
  ASSERT_TRUE(saved.camera);
  expectSameCamera(*saved.camera, camera);
  EXPECT_EQ(saved.instances.size(), shown.instances.size());
  EXPECT_TRUE(saved.animation.sun);
  EXPECT_EQ(saveScene(shown, sourceJson(shown), camera, 2.5f, 2.0f, dir),
            dir / "mix.view-001.scene.json")
      << "a second save must not replace the first";
}

TEST(SceneSaveTest, AGltfSourceBecomesItsOneObjectWithItsLightsListed) {
  const fs::path dir = test::freshFolder("scene-save/gltf");
  fs::copy_file(test::sample("spot_and_sun.gltf"), dir / "spot_and_sun.gltf");
  Scene shown = loadScene(dir / "spot_and_sun.gltf");
  ASSERT_FALSE(shown.lights.empty());
  std::visit([](auto& l) { l.color = glm::vec3(0.2f, 0.4f, 1.0f); }, shown.lights.back().kind);
  const Camera camera = movedCamera(shown);
  Scene saved = loadScene(saveScene(shown, sourceJson(shown), camera, 0.0f, 1.0f, dir));
  expectSameLights(saved, shown);
  expectSameCamera(*saved.camera, camera);
  EXPECT_EQ(saved.triangleCount(), shown.triangleCount());
}

// A glTF source's save goes into the working folder, not the model's (an asset library's), and
// names the model by a relative path that may climb; a scene file's goes beside it wherever the
// working folder is.
TEST(SceneSaveTest, AGltfSourceSavesIntoTheWorkingFolderAndASceneFileBesideItself) {
  const fs::path dir = test::freshFolder("scene-save/folders");
  fs::create_directories(dir / "models");
  fs::create_directories(dir / "work");
  fs::copy_file(test::sample("spot_and_sun.gltf"), dir / "models/spot_and_sun.gltf");
  Scene shown = loadScene(dir / "models/spot_and_sun.gltf");
  const fs::path file =
      saveScene(shown, sourceJson(shown), movedCamera(shown), 0.0f, 1.0f, dir / "work");
  EXPECT_EQ(file, dir / "work/spot_and_sun.view-000.scene.json");
  EXPECT_EQ(nlohmann::json::parse(test::contents(file))["objects"][0]["gltf"],
            "../models/spot_and_sun.gltf");
  EXPECT_EQ(loadScene(file).triangleCount(), shown.triangleCount());
  EXPECT_FALSE(fs::exists(dir / "models/spot_and_sun.view-000.scene.json"));

  { std::ofstream(dir / "models/a.scene.json") << R"({"objects": [{"shape": "box"}]})"; }
  Scene scene = loadScene(dir / "models/a.scene.json");
  EXPECT_EQ(saveScene(scene, sourceJson(scene), movedCamera(scene), 0.0f, 1.0f, dir / "work"),
            dir / "models/a.view-000.scene.json");
}

TEST(SceneSaveTest, TheDefaultLightIsNotWritten) {
  const fs::path dir = test::freshFolder("scene-save/unlit");
  { std::ofstream(dir / "unlit.scene.json") << R"({"objects": [{"shape": "box"}]})"; }
  Scene shown = loadScene(dir / "unlit.scene.json");
  shown.lights.push_back({"default", DirectionalLight{}});
  std::get<DirectionalLight>(shown.lights.back().kind).fixedToCamera = true;
  shown.fixedLights = 1;
  EXPECT_TRUE(
      savedScene(shown, sourceJson(shown), movedCamera(shown), 0.0f, 1.0f, dir)["lights"].empty());
}

// What Ctrl+S writes is what was loaded, not what the file says after an edit the viewer refused.
TEST(SceneSaveTest, TheObjectsAreThoseOfTheSceneShownAndAMissingFolderIsAnError) {
  const fs::path dir = test::freshFolder("scene-save/edited");
  {
    std::ofstream(dir / "a.scene.json")
        << R"({"objects": [{"shape": "box"}, {"shape": "sphere"}]})";
  }
  Scene shown = loadScene(dir / "a.scene.json");
  const auto loaded = sourceJson(shown);
  { std::ofstream(dir / "a.scene.json") << R"({"objects": [{"shape": "box"}], "lights": 3})"; }
  const Scene saved = loadScene(saveScene(shown, loaded, movedCamera(shown), 0.0f, 1.0f, dir));
  EXPECT_EQ(saved.instances.size(), 2u);
  // The write itself refused: its folder is gone (a glTF source is not read again).
  shown.source = (dir / "x.gltf").string();
  try {
    saveScene(shown, std::nullopt, movedCamera(shown), 0.0f, 1.0f, dir / "gone");
    ADD_FAILURE() << "saved into a folder that does not exist";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("gone"), std::string::npos) << e.what();
  }
}

// Ctrl+S wrote files the loader refused (a glTF camera with yfov 3.12 or zfar 1e20, a light at
// 2e7 or of intensity 1e10) and dropped a glTF's extras.illum.ambient: a save now loads back, or is
// refused with the reason and leaves no file.
TEST(SceneSaveTest, ASaveLoadsBackOrIsRefusedWithTheReason) {
  const fs::path dir = test::freshFolder("scene-save/load-back");
  auto gltf = nlohmann::json::parse(test::contents(test::testData("gltf/Box/glTF/Box.gltf")));
  fs::copy_file(test::testData("gltf/Box/glTF/Box0.bin"), dir / "Box0.bin");
  gltf["scenes"][0]["extras"] = {{"illum", {{"ambient", {0.5, 0.0, 0.0}}}}};
  gltf["cameras"] = {
      {{"type", "perspective"}, {"perspective", {{"yfov", 3.12}, {"znear", 0.1}, {"zfar", 100}}}}};
  gltf["nodes"].push_back({{"camera", 0}, {"translation", {0, 0, 5}}});
  gltf["scenes"][0]["nodes"].push_back(gltf["nodes"].size() - 1);
  std::ofstream(dir / "red.gltf") << gltf.dump();
  Scene shown = loadScene(dir / "red.gltf");
  ASSERT_TRUE(shown.ambient && shown.camera);
  const Scene saved = loadScene(saveScene(shown, std::nullopt, *shown.camera, 0.0f, 1.0f, dir));
  ASSERT_TRUE(saved.ambient);
  EXPECT_EQ(*saved.ambient, *shown.ambient);
  expectSameCamera(*saved.camera, *shown.camera);
  // Beyond a scene file's ranges: refused, naming the key, and nothing written.
  shown.lights.push_back({"far", PointLight{}});
  std::get<PointLight>(shown.lights.back().kind).position = {2e7f, 0.0f, 0.0f};
  try {
    saveScene(shown, std::nullopt, *shown.camera, 0.0f, 1.0f, dir);
    ADD_FAILURE() << "saved a light the loader refuses";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("would not load back"), std::string::npos) << what;
    EXPECT_NE(what.find("lights[0].position"), std::string::npos) << what;
    EXPECT_NE(what.find("red.view-001.scene.json"), std::string::npos) << what;
  }
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) files.push_back(e.path().filename().string());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(files, (std::vector<std::string>{"Box0.bin", "red.gltf", "red.view-000.scene.json"}));
}

}  // namespace
}  // namespace illum::viewer
