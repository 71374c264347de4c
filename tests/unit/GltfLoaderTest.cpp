#include "scene/GltfLoader.hpp"
#include "support/Hostile.hpp"
#include "support/Models.hpp"
#include "util/Errors.hpp"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>
#include <set>

namespace illum::test {
namespace {

TEST(GltfLoaderTest, BoxHasTwelveTrianglesUnderARotatedRoot) {
  const Scene s = loadGltf(testData("gltf/Box/glTF/Box.gltf"));
  EXPECT_EQ(s.triangleCount(), 12u);
  ASSERT_EQ(s.instances.size(), 1u);
  // The root's matrix rotates +y to +z (a -90 degree turn about x): the child inherits it.
  const glm::vec4 up = s.instances[0].world * glm::vec4(0, 1, 0, 0);
  EXPECT_NEAR(std::abs(up.z), 1.0f, 1e-5f);
  EXPECT_FALSE(s.camera);
}

// A sparse accessor (glTF 3.6.2.3) is its bufferView with the sparse values substituted at their
// indices: SimpleSparseAccessor's vertices 8, 10 and 12 rise from y = 1 to 2, 3 and 4.
TEST(GltfLoaderTest, SparseAccessorsSubstituteTheirValues) {
  const Scene s =
      loadGltf(testData("gltf/SimpleSparseAccessor/glTF-Embedded/SimpleSparseAccessor.gltf"));
  ASSERT_EQ(s.meshes.size(), 1u);
  std::set<std::pair<float, float>> xy;
  for (const auto& v : s.meshes[0].primitives[0].vertices) xy.insert({v.position.x, v.position.y});
  for (const auto& p : {std::pair{1.0f, 2.0f}, {3.0f, 3.0f}, {5.0f, 4.0f}, {2.0f, 1.0f}})
    EXPECT_TRUE(xy.count(p)) << p.first << "," << p.second;
  for (const auto& p : {std::pair{1.0f, 1.0f}, {3.0f, 1.0f}, {5.0f, 1.0f}})
    EXPECT_FALSE(xy.count(p)) << "the base value stayed at " << p.first << "," << p.second;
}

// Every camera of a file, depth first; the first is the one drawn unless --camera says.
TEST(GltfLoaderTest, EveryCameraIsListed) {
  const Scene s = loadGltf(testData("gltf/Cameras/glTF-Embedded/Cameras.gltf"));
  ASSERT_EQ(s.cameras.size(), 2u);
  EXPECT_FALSE(s.cameras[0].ymag);
  EXPECT_NEAR(s.cameras[0].yfov, 0.7f, 1e-6f);
  ASSERT_TRUE(s.cameras[1].ymag);
  EXPECT_EQ(*s.cameras[1].ymag, 1.0f);
  ASSERT_TRUE(s.camera);
  EXPECT_FALSE(s.camera->ymag);
}

// Skins, animations and morph targets load with the nodes they need; a static model keeps no
// nodes at all, so posing it costs nothing.
TEST(GltfLoaderTest, SkinsAnimationsAndMorphTargetsLoadWithTheirNodes) {
  const Scene skin = loadGltf(testData("gltf/SimpleSkin/glTF-Embedded/SimpleSkin.gltf"));
  ASSERT_EQ(skin.hierarchy.skins.size(), 1u);
  EXPECT_EQ(skin.hierarchy.skins[0].joints.size(), 2u);
  ASSERT_EQ(skin.animation.clips.size(), 1u);
  EXPECT_EQ(skin.animation.clips[0].channels.size(), 1u);
  EXPECT_EQ(skin.meshes[0].primitives[0].influenceSets, 1);
  ASSERT_TRUE(skin.instances[0].pose);
  EXPECT_EQ(skin.instances[0].pose->joints.size(), 2u);
  const Scene morph = loadGltf(testData("gltf/SimpleMorph/glTF-Embedded/SimpleMorph.gltf"));
  ASSERT_EQ(morph.meshes[0].primitives[0].targets.size(), 2u);
  ASSERT_TRUE(morph.instances[0].pose);
  EXPECT_EQ(morph.instances[0].pose->weights, (std::vector<float>{0.0f, 0.0f}));  // its t = 0 key
  EXPECT_TRUE(loadGltf(testData("gltf/Box/glTF/Box.gltf")).hierarchy.nodes.empty());
}

TEST(GltfLoaderTest, AllFormsOfAModelLoadTheSame) {
  const std::size_t gltf = loadGltf(testData("gltf/Box/glTF/Box.gltf")).triangleCount();
  EXPECT_EQ(loadGltf(testData("gltf/Box/glTF-Binary/Box.glb")).triangleCount(), gltf);
  EXPECT_EQ(loadGltf(testData("gltf/Box/glTF-Embedded/Box.gltf")).triangleCount(), gltf);
  // Interleaved attributes (byteStride) give the same vertices as the plain file.
  const Scene a = loadGltf(testData("gltf/Box/glTF/Box.gltf")),
              b = loadGltf(testData("gltf/BoxInterleaved/glTF/BoxInterleaved.gltf"));
  ASSERT_EQ(a.meshes[0].primitives[0].vertices.size(), b.meshes[0].primitives[0].vertices.size());
  EXPECT_EQ(a.meshes[0].primitives[0].vertices[5].normal,
            b.meshes[0].primitives[0].vertices[5].normal);
}

TEST(GltfLoaderTest, NoNormalsGivesFlatFrontFacingNormals) {
  for (const char* file : {"gltf/Triangle/glTF/Triangle.gltf",
                           "gltf/TriangleWithoutIndices/glTF/TriangleWithoutIndices.gltf"}) {
    const Scene s = loadGltf(testData(file));
    const Primitive& p = s.meshes.at(0).primitives.at(0);
    ASSERT_EQ(p.triangleCount(), 1u);
    for (const auto& v : p.vertices)
      EXPECT_EQ(v.normal, glm::vec3(0, 0, 1)) << file;  // CCW in the xy plane
  }
}

TEST(GltfLoaderTest, CameraUnderAScaledNodeKeepsARigidView) {
  // The Duck's camera hangs under a root scaled by 0.01: the view must not scale light distances by
  // 100.
  const Scene s = loadGltf(testData("gltf/Duck/glTF/Duck.gltf"));
  ASSERT_TRUE(s.camera);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(glm::length(glm::vec3(s.camera->world[i])), 1.0f, 1e-5f);
  EXPECT_NEAR(glm::dot(glm::vec3(s.camera->world[0]), glm::vec3(s.camera->world[1])), 0.0f, 1e-5f);
  EXPECT_NEAR(s.camera->world[3].x, 4.0011f,
              1e-3f);  // 400.113 x 0.01: the position keeps the scale
}

TEST(GltfLoaderTest, MeshSharedByTwoNodesIsLoadedOnce) {
  const Scene s = loadGltf(testData("gltf/SimpleMeshes/glTF/SimpleMeshes.gltf"));
  EXPECT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.instances.size(), 2u);
  EXPECT_EQ(s.triangleCount(), 2u);
}

TEST(GltfLoaderTest, StripsAndFansAreTriangulatedLinesAndPointsSkipped) {
  const Scene s = loadGltf(testData("gltf/MeshPrimitiveModes/glTF/MeshPrimitiveModes.gltf"));
  // TRIANGLES (2), TRIANGLE_STRIP and TRIANGLE_FAN over the same quad-ring data: 16 in all (the
  // shared assets' README).
  EXPECT_EQ(s.triangleCount(), 16u);
  EXPECT_EQ(s.meshes.size(), 7u);
}

TEST(GltfLoaderTest, NegativeScaleNodesAreMirrored) {
  const Scene s = loadGltf(testData("gltf/NegativeScaleTest/glTF/NegativeScaleTest.gltf"));
  int mirrored = 0;
  for (const auto& i : s.instances) mirrored += i.mirrored();
  EXPECT_GT(mirrored, 0);
  EXPECT_LT(mirrored, static_cast<int>(s.instances.size()));
}

TEST(GltfLoaderTest, PunctualLightsComeFromTheirNodes) {
  const Scene lamp = loadGltf(testData("gltf/LightsPunctualLamp/glTF/LightsPunctualLamp.gltf"));
  ASSERT_EQ(lamp.lights.size(), 5u);
  for (const auto& l : lamp.lights) EXPECT_EQ(l.type(), LIGHT_POINT);
  const auto& first = std::get<PointLight>(lamp.lights[0].kind);
  EXPECT_FLOAT_EQ(first.intensity, 15.0f);
  EXPECT_FALSE(first.range);  // absent: the cutoff decides
  const Scene suzanne = loadGltf(testData("gltf/IridescenceSuzanne/glTF/IridescenceSuzanne.gltf"));
  ASSERT_EQ(suzanne.lights.size(), 1u);
  const auto& sun = std::get<DirectionalLight>(suzanne.lights[0].kind);
  EXPECT_NEAR(glm::length(sun.direction), 1.0f, 1e-5f);
}

TEST(GltfLoaderTest, SampleSpotHasItsConeAndTheCameraIsTheFiles) {
  const Scene s = loadGltf(sample("spot_and_sun.gltf"));
  ASSERT_EQ(s.lights.size(), 2u);
  // extras.illum.castShadows on each KHR light; a light without it casts none.
  EXPECT_TRUE(s.lights[0].castShadows);
  EXPECT_TRUE(s.lights[1].castShadows);
  EXPECT_FALSE(loadGltf(testData("gltf/LightsPunctualLamp/glTF/LightsPunctualLamp.gltf"))
                   .lights[0]
                   .castShadows);
  const auto& spot = std::get<SpotLight>(s.lights[0].kind);
  EXPECT_NEAR(spot.innerCone, 0.35f, 1e-6f);
  EXPECT_NEAR(spot.outerCone, 0.6f, 1e-6f);
  EXPECT_LT(spot.direction.y, -0.5f);  // it points down at the floor
  ASSERT_TRUE(s.camera);
  EXPECT_NEAR(s.camera->yfov, 0.75f, 1e-6f);
  EXPECT_EQ(s.materials[2].model, ShadingModel::BlinnPhong);
  EXPECT_EQ(s.materials[3].toonBands, 4);
  EXPECT_FLOAT_EQ(*s.materials[1].shininess, 48.0f);
}

// Writes a minimal glTF with `material` and `light` JSON into a temporary file.
std::filesystem::path writeGltf(const std::string& name, const std::string& material,
                                const std::string& light = "") {
  const auto path = std::filesystem::temp_directory_path() / ("illum_" + name + ".gltf");
  std::ofstream(path)
      << R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0)"
      << (light.empty() ? "" : ",1") << R"(]}],
    "nodes":[{"mesh":0})"
      << (light.empty() ? "" : R"(,{"extensions":{"KHR_lights_punctual":{"light":0}}})") << R"(],
    "meshes":[{"primitives":[{"attributes":{"POSITION":0},"material":0}]}],
    "materials":[)"
      << material << R"(],)"
      << (light.empty() ? ""
                        : R"("extensions":{"KHR_lights_punctual":{"lights":[)" + light + "]}},")
      << R"(
    "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],
    "bufferViews":[{"buffer":0,"byteLength":36}],
    "buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}]})";
  return path;
}

TEST(GltfLoaderTest, IllumExtrasOverrideTheMaterial) {
  const Scene s = loadGltf(writeGltf(
      "extras", R"({"extras":{"illum":{"model":"toon","ka":[0.1,0.2,0.3],"kd":[0.5,0.5,0.5],
      "ks":[1,1,1],"shininess":64,"toonBands":3}}})"));
  const Material& m = s.materials.at(0);
  EXPECT_EQ(m.model, ShadingModel::Toon);
  EXPECT_EQ(*m.ka, glm::vec3(0.1f, 0.2f, 0.3f));
  EXPECT_EQ(m.diffuseFactor(), glm::vec3(0.5f));
  EXPECT_FLOAT_EQ(m.specularExponent(), 64.0f);
  EXPECT_EQ(m.toonBands, 3);
}

// BoxTextured with its material replaced by `material` (JSON), beside copies of its files.
std::filesystem::path boxTexturedWith(const std::string& name, const std::string& material) {
  const auto from = testData("gltf/BoxTextured/glTF");
  const auto dir = std::filesystem::temp_directory_path() / ("illum_box_" + name);
  std::filesystem::create_directories(dir);
  for (const char* f : {"BoxTextured0.bin", "CesiumLogoFlat.png"})
    std::filesystem::copy_file(from / f, dir / f,
                               std::filesystem::copy_options::overwrite_existing);
  std::ifstream in(from / "BoxTextured.gltf");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("\"materials\"");
  const auto open = text.find('[', at), close = text.find(']', open);
  text.replace(open, close - open + 1, "[" + material + "]");
  std::ofstream(dir / "Box.gltf") << text;
  return dir / "Box.gltf";
}

// 500 textures of one image each copied its pixels (2.2 GB for a 1024^2 PNG): they share them.
TEST(GltfLoaderTest, TexturesOfOneImageShareItsPixels) {
  const auto file = mutatedBox("shared-image", [](nlohmann::json& j) {
    for (int i = 0; i < 500; ++i) j["textures"].push_back({{"source", 0}});
    j["materials"][0]["emissiveTexture"] = {{"index", 400}};
  });
  const Scene scene = loadGltf(file);
  ASSERT_EQ(scene.textures.size(), 501u);
  ASSERT_TRUE(scene.textures[0].rgba);
  for (const TextureImage& t : scene.textures)
    EXPECT_EQ(t.rgba.get(), scene.textures[0].rgba.get());
}

// Sixty images naming one file were each decoded and uploaded: they share the first's pixels, and
// its texels are charged once.
TEST(GltfLoaderTest, ImagesNamingOneFileShareItsPixels) {
  const auto file = mutatedBox("shared-file", [](nlohmann::json& j) {
    for (int i = 1; i < 60; ++i) {
      j["images"].push_back(j["images"][0]);
      j["textures"].push_back({{"source", i}});
    }
    j["materials"][0]["emissiveTexture"] = {{"index", 59}};
  });
  const Scene scene = loadGltf(file);
  ASSERT_EQ(scene.textures.size(), 60u);
  ASSERT_TRUE(scene.textures[0].rgba);
  EXPECT_EQ(scene.textures[59].rgba.get(), scene.textures[0].rgba.get());
}

TEST(GltfLoaderTest, ImagesAreDecodedOnlyWhereAMaterialReadsThem) {
  const auto textured =
      boxTexturedWith("read", R"({"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}})");
  const Scene decoded = loadGltf(textured);
  ASSERT_EQ(decoded.textures.size(), 1u);
  const TextureImage& t = decoded.textures[0];
  EXPECT_GT(t.width, 0);
  ASSERT_TRUE(t.rgba);
  EXPECT_EQ(t.rgba->size(), static_cast<std::size_t>(t.width) * t.height * 4);
  // info reads headers only: the size, no pixels
  const Scene sized = loadGltf(textured, {.pixels = false});
  EXPECT_EQ(sized.textures[0].width, t.width);
  EXPECT_FALSE(sized.textures[0].rgba);
  // a metallic-roughness texture is read, as data, with its UV set
  const Scene metal = loadGltf(boxTexturedWith(
      "metal", R"({"pbrMetallicRoughness": {"metallicRoughnessTexture": {"index": 0}}})"));
  EXPECT_EQ(metal.materials[0].metallicRoughnessTexture.texture, 0);
  EXPECT_TRUE(metal.textures[0].rgba);
  // a texture no material reads is never decoded
  const Scene unread = loadGltf(boxTexturedWith("unread", R"({"name": "plain"})"));
  ASSERT_EQ(unread.textures.size(), 1u);
  EXPECT_FALSE(unread.textures[0].rgba);
  EXPECT_GT(unread.textures[0].width, 0);
}

TEST(GltfLoaderTest, NormalMapsGetTangentsAndEmissiveStrengthScalesTheEmission) {
  const Scene mapped =
      loadGltf(boxTexturedWith("normal", R"({"normalTexture": {"index": 0, "scale": 0.5},
      "occlusionTexture": {"index": 0, "strength": 0.25}, "emissiveFactor": [0.5, 0.25, 1],
      "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4}}})"));
  const Material& m = mapped.materials[0];
  EXPECT_EQ(m.normalTexture.texture, 0);
  EXPECT_EQ(m.normalScale, 0.5f);
  EXPECT_EQ(m.occlusionTexture.texture, 0);
  EXPECT_EQ(m.occlusionStrength, 0.25f);
  EXPECT_EQ(m.emissive, glm::vec3(2.0f, 1.0f, 4.0f));
  const Primitive& p = mapped.meshes[0].primitives[0];
  ASSERT_EQ(p.tangents.size(), p.vertices.size()) << "generated: the box has no TANGENT";
  for (std::size_t i = 0; i < p.vertices.size(); ++i)
    EXPECT_NEAR(glm::dot(glm::vec3(p.tangents[i]), p.vertices[i].normal), 0.0f, 1e-5f);
  const Scene plain = loadGltf(boxTexturedWith("plain", R"({"name": "plain"})"));
  EXPECT_TRUE(plain.meshes[0].primitives[0].tangents.empty()) << "no normal map, no tangents";
}

// KHR_texture_transform as its specification writes it: uv' = T(offset) R(rotation) S(scale) uv,
// with R = [cos sin; -sin cos]; its texCoord overrides the textureInfo's.
TEST(GltfLoaderTest, TextureTransformsFollowTheExtension) {
  const Scene s = loadGltf(boxTexturedWith("transform", R"({"pbrMetallicRoughness": {
      "baseColorTexture": {"index": 0, "extensions": {"KHR_texture_transform":
      {"offset": [0.25, -0.5], "rotation": 0.5, "scale": [2, 3], "texCoord": 1}}}}})"));
  const TextureSlot& t = s.materials[0].baseColorTexture;
  EXPECT_EQ(t.texCoord, 1);
  const glm::vec2 uv(0.3f, 0.7f), scaled(uv.x * 2.0f, uv.y * 3.0f);
  const float c = std::cos(0.5f), sn = std::sin(0.5f);
  const glm::vec2 expected(c * scaled.x + sn * scaled.y + 0.25f,
                           -sn * scaled.x + c * scaled.y - 0.5f);
  const glm::vec3 got = t.uvTransform * glm::vec3(uv, 1.0f);
  EXPECT_NEAR(got.x, expected.x, 1e-6f);
  EXPECT_NEAR(got.y, expected.y, 1e-6f);
}

// The extensions illum reads may be required; a bad transform value or an emission beyond range is
// an error naming the material, and the extensions it does not read are listed.
TEST(GltfLoaderTest, MaterialExtensionsAreCheckedAndTheIgnoredOnesListed) {
  auto transformed = [](const std::string& transform) {
    return R"({"pbrMetallicRoughness": {"baseColorTexture": {"index": 0, "extensions":
        {"KHR_texture_transform": )" +
           transform + "}}}}";
  };
  for (const char* bad : {R"({"texCoord": 1e300})", R"({"texCoord": -1})", R"({"texCoord": 0.5})",
                          R"({"offset": [1e30, 0]})", R"({"scale": [1]})", R"({"rotation": "x"})"})
    EXPECT_THROW(loadGltf(boxTexturedWith("bad_transform", transformed(bad))), Error) << bad;
  EXPECT_THROW(loadGltf(boxTexturedWith("bright", R"({"emissiveFactor": [2, 1, 1], "extensions":
      {"KHR_materials_emissive_strength": {"emissiveStrength": 1e6}}, "name": "x"})")),
               Error);
  // required: still loads
  const auto file = boxTexturedWith("required", transformed(R"({"offset": [0.5, 0]})"));
  std::ifstream in(file);
  nlohmann::json j = nlohmann::json::parse(in);
  j["extensionsRequired"] = {"KHR_texture_transform", "KHR_materials_emissive_strength"};
  j["extensionsUsed"] = j["extensionsRequired"];
  std::ofstream(file) << j.dump();
  EXPECT_NO_THROW(loadGltf(file));
  const Scene lamp = loadGltf(testData("gltf/LightsPunctualLamp/glTF/LightsPunctualLamp.gltf"));
  bool transmission = false;
  for (const Material& m : lamp.materials)
    for (const auto& name : m.ignoredExtensions)
      transmission |= name == "KHR_materials_transmission";
  EXPECT_TRUE(transmission);
}

// glTF's orthographic camera: ymag is the half-height, znear may be 0, zfar is required.
TEST(GltfLoaderTest, OrthographicCamerasKeepTheirMagnification) {
  std::ifstream in(testData("gltf/Box/glTF/Box.gltf"));
  nlohmann::json box = nlohmann::json::parse(in);
  auto write = [&](const nlohmann::json& camera) {
    nlohmann::json file = box;
    file["cameras"] = nlohmann::json::array({camera});
    file["nodes"].push_back({{"camera", 0}, {"translation", {0, 0, 5}}});
    file["scenes"][0]["nodes"].push_back(file["nodes"].size() - 1);
    const auto dir = std::filesystem::temp_directory_path() / "illum_ortho";
    std::filesystem::create_directories(dir);
    std::filesystem::copy_file(testData("gltf/Box/glTF/Box0.bin"), dir / "Box0.bin",
                               std::filesystem::copy_options::overwrite_existing);
    std::ofstream(dir / "Box.gltf") << file.dump();
    return dir / "Box.gltf";
  };
  const Scene s =
      loadGltf(write({{"type", "orthographic"},
                      {"orthographic", {{"xmag", 3}, {"ymag", 2}, {"znear", 0}, {"zfar", 50}}}}));
  ASSERT_TRUE(s.camera);
  EXPECT_EQ(s.camera->ymag, 2.0f);
  EXPECT_EQ(s.camera->znear, 0.0f);
  EXPECT_EQ(s.camera->zfar, 50.0f);
  // x = 2 x aspect: the half-width follows the output, not xmag
  const glm::mat4 p = s.camera->projection(2.0f);
  EXPECT_NEAR(p[0][0], 1.0f / 4.0f, 1e-6f);
  EXPECT_NEAR(p[1][1], 1.0f / 2.0f, 1e-6f);
  EXPECT_THROW(
      loadGltf(write({{"type", "orthographic"},
                      {"orthographic", {{"xmag", 3}, {"ymag", 0}, {"znear", 0}, {"zfar", 50}}}})),
      Error);
}

TEST(GltfLoaderTest, BadExtrasAndLightsAreErrorsNamingTheFileAndField) {
  auto failure = [](const std::filesystem::path& file) {
    try {
      loadGltf(file);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("(loaded)");
  };
  std::string what = failure(writeGltf("badmodel", R"({"extras":{"illum":{"model":"lambert"}}})"));
  EXPECT_NE(what.find("illum_badmodel.gltf"), std::string::npos) << what;
  EXPECT_NE(what.find("extras.illum.model"), std::string::npos) << what;
  what = failure(writeGltf("badka", R"({"extras":{"illum":{"ka":[1,2]}}})"));
  EXPECT_NE(what.find("extras.illum.ka"), std::string::npos) << what;
  what = failure(writeGltf("badlight", "{}", R"({"type":"point","intensity":-1})"));
  EXPECT_NE(what.find("intensity"), std::string::npos) << what;
  what = failure(writeGltf(
      "badcone", "{}", R"({"type":"spot","spot":{"innerConeAngle":0.8,"outerConeAngle":0.4}})"));
  EXPECT_NE(what.find("cone"), std::string::npos) << what;
  what = failure(std::filesystem::temp_directory_path() / "illum_does_not_exist.gltf");
  EXPECT_NE(what.find("no such file"), std::string::npos) << what;
}

}  // namespace
}  // namespace illum::test
