// The Khronos test models built so that two parts of one image look alike when a material feature
// works: NormalTangentTest and NormalTangentMirrorTest (each normal-mapped quad like its geometry
// twin; the first has no tangents, so the engine generates them, the second supplies them with
// mirrored UVs) and VertexColorTest (the vertex-coloured row like the textured one). Seen head-on
// by an orthographic camera, so that the parts compared cover the same number of pixels.
#include "image/ImageMetrics.hpp"
#include "render/Renderer.hpp"
#include "scene/GltfLoader.hpp"
#include "support/Analytic.hpp"
#include "support/GlEnvironment.hpp"
#include "support/Models.hpp"

#include <algorithm>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <queue>

namespace illum::test {
namespace {

// A rectangle of pixels, row 0 at the top.
struct Box {
  int x0, y0, x1, y1;  // inclusive
  int width() const { return x1 - x0 + 1; }
  int height() const { return y1 - y0 + 1; }
};

// The bounding boxes of the connected regions of `mask` (4-neighbours) of at least `minPixels`.
std::vector<Box> regions(const std::vector<bool>& mask, int w, int h, std::size_t minPixels) {
  std::vector<bool> seen(mask.size());
  std::vector<Box> out;
  for (int start = 0; start < w * h; ++start) {
    if (!mask[start] || seen[start]) continue;
    Box b{start % w, start / w, start % w, start / w};
    std::size_t count = 0;
    std::queue<int> todo;
    todo.push(start);
    seen[start] = true;
    while (!todo.empty()) {
      const int i = todo.front();
      todo.pop();
      ++count;
      const int x = i % w, y = i / w;
      b = {std::min(b.x0, x), std::min(b.y0, y), std::max(b.x1, x), std::max(b.y1, y)};
      for (const auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= w || ny >= h || !mask[ny * w + nx] || seen[ny * w + nx])
          continue;
        seen[ny * w + nx] = true;
        todo.push(ny * w + nx);
      }
    }
    if (count >= minPixels) out.push_back(b);
  }
  return out;
}

LdrImage crop(const LdrImage& image, const Box& b, int w, int h) {
  LdrImage out{w, h, std::vector<std::uint8_t>(static_cast<std::size_t>(w) * h * 3)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c)
        out.rgb[(static_cast<std::size_t>(y) * w + x) * 3 + c] =
            image.rgb[(static_cast<std::size_t>(b.y0 + y) * image.width + b.x0 + x) * 3 + c];
  return out;
}

// The model seen head-on (looking down -Z) by an orthographic camera that frames it, under one
// directional light and no ambient.
LdrImage headOn(Scene scene, HdrImage* hdr = nullptr) {
  const Bounds bounds = scene.bounds();
  Camera camera;
  const glm::vec3 center = bounds.center(), size = bounds.max - bounds.min;
  camera.world = glm::translate(glm::mat4(1.0f), center + glm::vec3(0, 0, size.z + size.y));
  camera.ymag = 0.55f * std::max(size.x, size.y);  // a square image
  camera.znear = 0.01f;
  camera.zfar = 4.0f * (size.z + size.y);
  scene.camera = camera;
  DirectionalLight light;
  light.direction = glm::normalize(glm::vec3(0.3f, -0.4f, -1.0f));
  scene.lights = {{"key", light}};
  RenderSettings settings = exactSettings(768, 768);
  settings.ambient = glm::vec3(0.0f);
  if (hdr) *hdr = renderHdr(scene, settings);
  return renderLdr(scene, settings);
}

// The regions of `mask` of the most common height (within a tenth), in rows, each left to right.
std::vector<Box> tilesOf(const std::vector<bool>& mask, int w, int h) {
  std::vector<Box> tiles = regions(mask, w, h, 400);
  if (tiles.empty()) return tiles;
  std::vector<int> heights;
  for (const Box& t : tiles) heights.push_back(t.height());
  std::nth_element(heights.begin(), heights.begin() + heights.size() / 2, heights.end());
  const int typical = heights[heights.size() / 2];
  std::erase_if(tiles, [&](const Box& t) { return std::abs(t.height() - typical) > typical / 10; });
  std::sort(tiles.begin(), tiles.end(), [&](const Box& a, const Box& b) {
    return std::abs(a.y0 - b.y0) > typical / 4 ? a.y0 < b.y0 : a.x0 < b.x0;
  });
  return tiles;
}

double psnrOf(const LdrImage& image, const Box& a, const Box& b) {
  const int w = std::min(a.width(), b.width()), h = std::min(a.height(), b.height());
  return compareImages(crop(image, a, w, h), crop(image, b, w, h)).psnr;
}

// The PSNR of every normal-mapped tile against its geometry twin; each run of `group` tiles (the
// tiles are whatever is lit) starts with the twin.
std::vector<double> pairPsnrs(const std::string& model, std::size_t group, bool mapped = true) {
  Scene scene = loadGltf(testData("gltf/" + model + "/glTF/" + model + ".gltf"));
  // Phong with the factors' roughness, not the files' pbr and roughness texture: pbr's
  // normalisation (1/pi) and the texture's rough patches leave flat tiles within 17 dB of their
  // twins, so that the test could no longer tell a normal map from none.
  for (Material& m : scene.materials) {
    m.model = ShadingModel::Phong;
    m.metallicRoughnessTexture = {};
    if (!mapped) m.normalTexture = {};
  }
  HdrImage hdr;
  const LdrImage ldr = headOn(scene, &hdr);
  std::vector<bool> mask(static_cast<std::size_t>(hdr.width) * hdr.height);
  for (std::size_t i = 0; i < mask.size(); ++i)
    mask[i] = hdr.rgb[3 * i] + hdr.rgb[3 * i + 1] + hdr.rgb[3 * i + 2] > 0.0f;
  const std::vector<Box> tiles = tilesOf(mask, hdr.width, hdr.height);
  std::vector<double> psnrs;
  for (std::size_t first = 0; first + group <= tiles.size(); first += group)
    for (std::size_t k = first + 1; k < first + group; ++k)
      psnrs.push_back(psnrOf(ldr, tiles[k], tiles[first]));
  return psnrs;
}

struct Model {
  const char* name;
  std::size_t group;  // tiles per geometry twin and its normal-mapped copies
  double bound;       // dB, just below the worst pair measured (768x768, llvmpipe)
};

class NormalMapModelsGLTest : public GLTest, public ::testing::WithParamInterface<Model> {};

TEST_P(NormalMapModelsGLTest, EachNormalMappedQuadLooksLikeItsGeometryTwin) {
  const std::vector<double> psnrs = pairPsnrs(GetParam().name, GetParam().group);
  ASSERT_GE(psnrs.size(), 15u) << "the pairs were not found";
  for (std::size_t i = 0; i < psnrs.size(); ++i)
    EXPECT_GE(psnrs[i], GetParam().bound) << "pair " << i;
  // Not vacuous: the quads drawn flat, without their maps, are far from their twins.
  const std::vector<double> flat = pairPsnrs(GetParam().name, GetParam().group, false);
  ASSERT_EQ(flat.size(), psnrs.size());
  for (std::size_t i = 0; i < flat.size(); ++i) EXPECT_LT(flat[i], 17.0) << "pair " << i;
}

INSTANTIATE_TEST_SUITE_P(Models, NormalMapModelsGLTest,
                         // measured: 26.9-30.9 dB and 28.8-31.9 dB; flat quads 13.7-15.8 dB
                         ::testing::Values(Model{"NormalTangentTest", 2, 26.5},
                                           Model{"NormalTangentMirrorTest", 4, 28.5}));

// The top row's checks are multiplied by red, green and blue vertex colours, which zero the other
// channels' crosses; the bottom row shows the same checks by texture alone.
std::vector<double> checkPsnrs(bool vertexColors) {
  Scene scene = loadGltf(testData("gltf/VertexColorTest/glTF/VertexColorTest.gltf"));
  if (!vertexColors)
    for (Mesh& mesh : scene.meshes)
      for (Primitive& p : mesh.primitives) p.colors.clear();
  const LdrImage ldr = headOn(scene);
  // The checks' squares are dark grey on the blue plate, the background black.
  std::vector<bool> mask(static_cast<std::size_t>(ldr.width) * ldr.height);
  for (std::size_t i = 0; i < mask.size(); ++i) {
    const auto* c = &ldr.rgb[3 * i];
    mask[i] = std::max({c[0], c[1], c[2]}) < 80 && c[0] + c[1] + c[2] > 0;
  }
  const std::vector<Box> squares = tilesOf(mask, ldr.width, ldr.height);
  if (squares.size() != 6) return {};
  std::vector<double> psnrs;
  for (int i = 0; i < 3; ++i) psnrs.push_back(psnrOf(ldr, squares[i], squares[3 + i]));
  return psnrs;
}

class VertexColorModelGLTest : public GLTest {};

// Measured: 26.0-26.3 dB; with the colours ignored (the crosses show) 9.5-9.7 dB.
TEST_F(VertexColorModelGLTest, VertexColouredChecksMatchTheTexturedOnes) {
  const std::vector<double> psnrs = checkPsnrs(true), ignored = checkPsnrs(false);
  ASSERT_EQ(psnrs.size(), 3u) << "the six squares were not found";
  ASSERT_EQ(ignored.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_GE(psnrs[i], 25.5) << "check " << i;
    EXPECT_LT(ignored[i], 15.0) << "check " << i;
  }
}

}  // namespace
}  // namespace illum::test
