// The frame's contract with its passes: whole render states, declared uniforms, sorted draw queues.
#include "frame/FrameResources.hpp"
#include "frame/ShaderVariants.hpp"
#include "gl/RenderState.hpp"
#include "gpu/GpuScene.hpp"
#include "gpu/ShaderLibrary.hpp"
#include "render/FramePaths.hpp"
#include "render/Renderer.hpp"
#include "scene/SceneFile.hpp"
#include "scene/Shapes.hpp"
#include "support/GlEnvironment.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace illum::test {
namespace {

class FrameGLTest : public GLTest {};

// A typo in a uniform's name used to set location -1, which GL ignores: every test passed.
TEST_F(FrameGLTest, SettingAUniformTheProgramDoesNotDeclareThrows) {
  ShaderLibrary shaders(
      GBufferLayout::make(NormalEncoding::Rgba16f, PositionEncoding::Rgba32f, FrameNeeds::all())
          .defines() +
      ShaderVariants::of(FrameNeeds::all()).source());
  const gl::Program& program = shaders.program("fullscreen.vert", "tonemap.frag",
                                               {"HDR_IMAGE_FORMAT rgba16f", "TONE_MAP 0"});
  EXPECT_NO_THROW(program.set("uExposure", 1.0f));
  try {
    program.set("uExposre", 1.0f);
    ADD_FAILURE() << "no error for an undeclared uniform";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("'uExposre'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("tonemap.frag"), std::string::npos) << e.what();
  }
}

// Whatever state the GL was left in (by a viewer's overlay, a test, the previous pass), the frame
// applies its own: the image is the same.
TEST_F(FrameGLTest, NoStateLeaksIntoAFrame) {
  const Scene scene =
      loadScene(std::filesystem::path(ILLUM_SOURCE_DIR) / "samples/spot_and_sun.gltf");
  for (const RenderPath path : {RenderPath::Deferred, RenderPath::Forward}) {
    RenderSettings s;
    s.width = 64, s.height = 48, s.path = path;
    Renderer renderer(scene, s);
    renderer.render();
    const LdrImage clean = renderer.readLdr();
    gl::RenderState hostile{.depthTest = true,
                            .depthFunc = GL_NEVER,
                            .depthWrite = false,
                            .depthClamp = true,
                            .depthBiasSlope = 4.0f,
                            .depthBiasConstant = 100.0f,
                            .cull = gl::RenderState::Cull::Front,
                            .frontFaceClockwise = true,
                            .blend = {true, GL_ZERO, GL_ONE, GL_FUNC_REVERSE_SUBTRACT},
                            .colorWrite = {false, true, false, false}};
    hostile.apply();
    renderer.render();
    EXPECT_EQ(renderer.readLdr().rgb, clean.rgb) << toString(path);
  }
}

// Opaque draws come nearest first (early depth rejection), blended ones farthest first
// (compositing).
TEST_F(FrameGLTest, DrawQueuesAreSortedByDistance) {
  Scene scene = shapeScene(makeBox(0), Material{}, 10.0f);
  Material blended;
  blended.alphaMode = AlphaMode::Blend;
  scene.materials.push_back(blended);
  Primitive glass = makeBox(1);
  scene.meshes.push_back({"glass", {glass}});
  scene.instances.clear();
  const float depths[] = {-3.0f, -9.0f,
                          -5.0f};  // view space = world space: the camera is the identity
  for (const float z : depths) {
    scene.instances.push_back({0, glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, z))});
    scene.instances.push_back({1, glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, z))});
  }
  GpuScene gpu(scene, false);
  gpu.sort(glm::dmat4(1.0));
  const auto order = [&](DrawQueue q) {
    std::vector<double> d;
    for (const auto& draw : gpu.queue(q)) d.push_back(draw.distance);
    return d;
  };
  EXPECT_EQ(order(DrawQueue::Opaque), (std::vector<double>{3.0, 5.0, 9.0}));
  EXPECT_EQ(order(DrawQueue::Blend), (std::vector<double>{9.0, 5.0, 3.0}));
  EXPECT_TRUE(gpu.queue(DrawQueue::Mask).empty());
  for (const auto& draw : gpu.queue(DrawQueue::Blend)) EXPECT_EQ(draw.mesh, 1);
}

// A pass with a buffer of its own, as a light-culling pass would have.
class TileListPass : public Pass {
public:
  const char* name() const override { return "TileListPass"; }
  void declare(const FrameSetup&, PassBuilder& io) const override {
    io.createBuffer("tiles", 4096);
    io.read("tiles");
    io.createTexture(resource::kLdr, GL_RGBA8);
  }
  void execute(const FrameContext&) override {}
};

// The frame's resources follow its plan: what is unchanged is kept, a resize or a new format makes
// new ones, what the plan drops is freed, and a pass's own buffer is made at its size.
TEST_F(FrameGLTest, ResourcesFollowThePlan) {
  const Scene scene =
      loadScene(std::filesystem::path(ILLUM_SOURCE_DIR) / "samples/spot_and_sun.gltf");
  RenderSettings s;
  const Frame lit = buildFrame(scene, s);
  FrameResources resources;
  resources.allocate(lit.plan, 32, 16);
  const GLuint hdr = resources.texture(resource::kHdr).id(),
               depth = resources.texture(resource::kDepth).id();
  EXPECT_EQ(resources.bytes(), lit.plan.frameBytes(32, 16));
  EXPECT_EQ(resources.texture(resource::kHdr).width(), 32);

  resources.allocate(lit.plan, 32, 16);
  EXPECT_EQ(resources.texture(resource::kHdr).id(), hdr);  // kept

  s.view = View::Albedo;  // no radiance: the lighting pass is dropped, the HDR target freed
  const Frame albedo = buildFrame(scene, s);
  resources.allocate(albedo.plan, 32, 16);
  EXPECT_FALSE(resources.has(resource::kHdr));
  EXPECT_EQ(resources.texture(resource::kDepth).id(), depth);

  resources.allocate(albedo.plan, 64, 16);
  EXPECT_EQ(resources.texture(resource::kDepth).width(), 64);

  s.view = View::Final;
  s.hdrFormat = GL_RGBA32F;
  const Frame wide = buildFrame(scene, s);
  resources.allocate(wide.plan, 64, 16);
  EXPECT_EQ(resources.texture(resource::kHdr).format(), static_cast<GLenum>(GL_RGBA32F));

  std::vector<std::unique_ptr<Pass>> passes;
  passes.push_back(std::make_unique<TileListPass>());
  const FramePlan tiles(passes, FrameSetup{s, wide.layout, wide.shadows}, {}, {resource::kLdr});
  resources.allocate(tiles, 64, 16);
  EXPECT_EQ(resources.buffer("tiles").size(), 4096u);
  EXPECT_EQ(resources.bytes(), 4096u + 64u * 16u * 4u);
}

// A pass with textures of their own size and shape: a half-size colour target, and a fixed depth
// array (a shadow map's) drawn into one layer at a time.
class ShapedPass : public Pass {
public:
  const char* name() const override { return "ShapedPass"; }
  void declare(const FrameSetup&, PassBuilder& io) const override {
    io.createTexture("half", GL_RGBA8, Extent::fraction(0.5));
    io.createTexture("maps", GL_DEPTH_COMPONENT32F, Extent::fixed(16, 8, 3));
    io.read("half");
    io.read("maps");
    io.createTexture(resource::kLdr, GL_RGBA8);
  }
  void execute(const FrameContext&) override {}
};

// Each layer is a framebuffer of its own that clears only that layer, and a fixed-size texture
// outlives a resize of the output.
TEST_F(FrameGLTest, TexturesHaveTheirOwnExtentAndLayers) {
  RenderSettings s;
  const GBufferLayout layout = GBufferLayout::make(s.normals, s.positions, FrameNeeds::all());
  std::vector<std::unique_ptr<Pass>> passes;
  passes.push_back(std::make_unique<ShapedPass>());
  const FramePlan plan(passes, FrameSetup{s, layout, {}}, {}, {resource::kLdr});
  FrameResources resources;
  resources.allocate(plan, 40, 30);
  EXPECT_EQ(resources.texture("half").width(), 20);
  EXPECT_EQ(resources.texture("half").height(), 15);
  const gl::Texture& maps = resources.texture("maps");
  EXPECT_EQ(maps.layers(), 3);
  EXPECT_EQ(resources.bytes(), plan.frameBytes(40, 30));
  gl::RenderState{.depthWrite = true}.apply();  // clears write through the depth mask
  for (int layer = 0; layer < 3; ++layer) {
    const gl::Framebuffer& target = resources.framebuffer({}, "maps", layer);
    const float depth = 0.25f * static_cast<float>(layer + 1);
    glClearNamedFramebufferfv(target.id(), GL_DEPTH, 0, &depth);
  }
  std::vector<float> texels(16 * 8 * 3);
  glGetTextureImage(maps.id(), 0, GL_DEPTH_COMPONENT, GL_FLOAT,
                    static_cast<GLsizei>(texels.size() * sizeof(float)), texels.data());
  for (int layer = 0; layer < 3; ++layer)
    EXPECT_EQ(texels[static_cast<std::size_t>(layer * 16 * 8 + 5)], 0.25f * (layer + 1)) << layer;

  const GLuint id = maps.id();
  resources.allocate(plan, 80, 60);
  EXPECT_EQ(resources.texture("maps").id(), id);
  EXPECT_EQ(resources.texture("half").width(), 40);
}

}  // namespace
}  // namespace illum::test
