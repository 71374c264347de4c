// Every broken file (tests/data/broken, copied from the shared assets) either loads (where the
// shared assets' README says it is valid or tolerable) or fails with an Error that names the file
// and the fault; nothing crashes.
#include "scene/GltfLoader.hpp"
#include "support/Models.hpp"
#include "util/Errors.hpp"

#include <gtest/gtest.h>
#include <set>

namespace illum::test {
namespace {

struct Expectation {
  const char* file;   // under broken/
  const char* fault;  // expected in the message; nullptr: the file must load
};

const Expectation kBroken[] = {
    {"assimp/BoxBadNormals-glTF-Binary/BoxBadNormals.glb", nullptr},
    {"assimp/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", "non-finite positions"},
    {"assimp/IncorrectVertexArrays/Cube.gltf", nullptr},
    {"assimp/IndexOutOfRange/IndexOutOfRange.gltf", nullptr},
    {"assimp/IndexOutOfRange/AllIndicesOutOfRange.gltf", "out-of-range indices"},
    {"assimp/MissingBin/BoxTextured.gltf", "BoxTextured0.bin"},
    {"assimp/RecursiveNodes/RecursiveNodes.gltf", "cycle"},
    {"assimp/SchemaFailures/sceneWrongType.gltf", "scene must be"},
    {"assimp/TestNoRootNode/NoScene.gltf", "no scene"},
    {"assimp/TestNoRootNode/SceneWithoutNodes.gltf", nullptr},
    {"assimp/issue_3269/texcoord_crash.gltf", nullptr},
    {"assimp/wrongTypes/badArray.gltf", "primitives must be an array"},
    {"assimp/wrongTypes/badString.gltf", "name must be a string"},
    {"assimp/wrongTypes/badUint.gltf", "index must be an integer in [0, 2147483647]"},
    {"assimp/wrongTypes/badNumber.gltf", "scale must be a number"},
    {"assimp/wrongTypes/badObject.gltf", "pbrMetallicRoughness must be an object"},
    {"assimp/wrongTypes/badExtension.gltf", "KHR_texture_transform' must be an object"},
    {"glTF-SDK/glb/WrongReportedLength.glb", "Invalid glTF binary"},
    {"glTF-SDK/glb/WrongJsonLength.glb", "Invalid glTF binary"},
    {"glTF-SDK/glb/WrongBinHeaderLength.glb", "Invalid glTF binary"},
    {"glTF-SDK/glb/CubeInvalidAccessorByteLength.glb", "GLB version 1"},
    {"glTF-SDK/glb/CubeNoBuffer.glb", nullptr},
    {"glTF-SDK/gltf/MissingDefaultScene.gltf", "asset"},
    {"glTF-SDK/gltf/MissingMeshRef.gltf", "asset"},
    {"glTF-SDK/gltf/MissingNodeRef.gltf", "asset"},
    {"glTF-SDK/gltf/DuplicateNodes.gltf", "asset"},
    {"glTF-SDK/gltf/CameraInvalidPerspective.gltf", "zfar must be at least 1.0001 x znear"},
    {"glTF-SDK/gltf/CameraInvalidProjection.gltf",
     "cameras[0].type must be one of perspective orthographic"},
    {"glTF-SDK/gltf/CameraMissingProperties.gltf", "znear"},
    {"glTF-Sample-Assets/Box With Spaces/glTF/Box With Spaces.gltf", nullptr},
    {"glTF-Sample-Assets/Unicode❤♻Test/glTF/Unicode❤♻Test.gltf", nullptr},
    {"glTF-Sample-Assets/Unicode❤♻Test/glTF-Binary/Unicode❤♻Test.glb", nullptr},
    {"tinygltf/models/BoundsChecking/invalid-primitive-indices.gltf",
     "indices accessor out of bounds"},
    {"tinygltf/models/BoundsChecking/invalid-buffer-view-index.gltf", "invalid bufferView"},
    {"tinygltf/models/BoundsChecking/invalid-buffer-index.gltf",
     "refers to buffer 1, which does not exist"},
    {"tinygltf/models/BoundsChecking/integer-out-of-bounds.gltf",
     "byteLength must be a non-negative integer"},
    {"tinygltf/models/Cube-texture-ext/Cube-textransform.gltf", nullptr},
    {"tinygltf/models/CubeImageUriSpaces/CubeImageUriSpaces.gltf", nullptr},
    {"tinygltf/models/CubeImageUriSpaces/CubeImageUriMultipleSpaces.gltf", nullptr},
    {"tinygltf/models/Extensions-issue97/test.gltf", nullptr},
    {"tinygltf/models/Extensions-overwrite-issue261/issue-261.gltf", nullptr},
    {"tinygltf/models/SparseMorphTargets-issue280/singleBlendshapeCube_sparse.glb", nullptr},
    {"tinygltf/models/box01.glb", nullptr},
    {"tinygltf/models/regression/unassigned-skeleton.gltf", nullptr},
    {"tinygltf/models/regression/zero-sized-bin-chunk-issue-440.glb", nullptr},
    {"tinygltf/tests/issue-416.gltf", "a URI decodes to a path holding a NUL byte"},
    {"tinygltf/tests/issue-492.glb", nullptr},
};

class BrokenAssetsTest : public ::testing::TestWithParam<Expectation> {};

TEST_P(BrokenAssetsTest, LoadsOrFailsClearly) {
  const Expectation e = GetParam();
  const auto file = testData(std::string("broken/") + e.file);
  ASSERT_TRUE(std::filesystem::exists(file)) << file;
  if (!e.fault) {
    EXPECT_NO_THROW(loadGltf(file));
    return;
  }
  try {
    loadGltf(file);
    ADD_FAILURE() << file << " loaded, but should fail with '" << e.fault << "'";
  } catch (const Error& error) {
    const std::string what = error.what();
    EXPECT_NE(what.find(file.string()), std::string::npos)
        << "the message must name the file: " << what;
    EXPECT_NE(what.find(e.fault), std::string::npos) << what;
  }
}

// The .gltf and .glb files under `root`, relative to it.
std::set<std::string> modelFiles(const std::filesystem::path& root) {
  std::set<std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root))
    if (entry.path().extension() == ".gltf" || entry.path().extension() == ".glb")
      files.insert(entry.path().lexically_relative(root).generic_string());
  return files;
}

std::set<std::string> listed() {
  std::set<std::string> files;
  for (const Expectation& e : kBroken) files.insert(e.file);
  return files;
}

TEST(BrokenAssetsCoverageTest, EveryBrokenFileInTheTestDataIsListed) {
  EXPECT_EQ(modelFiles(testData("broken")), listed());
}

// The sweep: every broken file of the full corpus has its expectation here (a file added there is
// copied to tests/data/broken and listed).
TEST(BrokenAssetsCoverageTest, EveryBrokenFileInTheCorpusIsListed) {
  if (corpus().empty()) GTEST_SKIP() << kNoCorpus;
  EXPECT_EQ(modelFiles(corpus() / "broken"), listed());
}

INSTANTIATE_TEST_SUITE_P(TestData, BrokenAssetsTest, ::testing::ValuesIn(kBroken),
                         [](const auto& info) {
                           std::string name = info.param.file;
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name + "_" + std::to_string(info.index);
                         });

}  // namespace
}  // namespace illum::test
