#include "gpu/GpuScene.hpp"

#include "gpu/SrgbDecode.hpp"

#include "scene/Bounds.hpp"
#include "shared/bindings.h"
#include "shared/draw_data.h"
#include "util/Log.hpp"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <glm/matrix.hpp>
#include <map>
#include <type_traits>

namespace illum {

namespace {
GLenum orDefault(int value, GLenum fallback) {
  return value > 0 ? static_cast<GLenum>(value) : fallback;
}

gpu::GpuMaterial pack(const Material& m) {
  gpu::GpuMaterial g{};
  g.baseColor = glm::vec4(m.diffuseFactor(), m.baseColor.a);
  g.emissiveMetallic = glm::vec4(m.emissive, m.metallic);
  g.ka = glm::vec4(m.ka.value_or(glm::vec3(0.0f)), m.ka ? 1.0f : 0.0f);
  g.ks = glm::vec4(m.ks.value_or(glm::vec3(0.0f)), m.ks ? 1.0f : 0.0f);
  g.shading = glm::vec4(m.specularExponent(), static_cast<float>(m.toonBands), m.normalScale,
                        m.occlusionStrength);
  g.alphaRoughness = glm::vec4(m.alphaMode == AlphaMode::Mask ? m.alphaCutoff : -1.0f, m.roughness,
                               m.shininess ? 1.0f : 0.0f, 0.0f);
  g.flags = glm::ivec4(static_cast<int>(m.shadingModel()), m.doubleSided ? 1 : 0, 0, 0);
  static_assert(SLOTS == std::tuple_size_v<decltype(m.textureSlots())>);
  const auto slots = m.textureSlots();
  for (int s = 0; s < SLOTS; ++s) g.uvTransforms[s] = glm::mat4(slots[s].slot->uvTransform);
  return g;
}
}  // namespace

gl::VertexArrayHandle GpuScene::vertexArray(const GpuPrimitive& g, const gl::Buffer& vertices,
                                            const gl::Buffer* tangents) {
  GLuint vao = 0;
  glCreateVertexArrays(1, &vao);
  glVertexArrayVertexBuffer(vao, 0, vertices.id(), 0, sizeof(Vertex));
  glVertexArrayElementBuffer(vao, g.indices.id());
  const GLuint offsets[] = {offsetof(Vertex, position), offsetof(Vertex, normal),
                            offsetof(Vertex, texcoord)};
  const GLint sizes[] = {3, 3, 2};
  for (GLuint a = 0; a < 3; ++a) {
    glEnableVertexArrayAttrib(vao, a);
    glVertexArrayAttribFormat(vao, a, sizes[a], GL_FLOAT, GL_FALSE, offsets[a]);
    glVertexArrayAttribBinding(vao, a, 0);
  }
  // The streams only some primitives have, each in a binding of its own; where one is missing
  // its attribute is off and unread (uVertexColors, TEXTURE_NORMAL).
  auto stream = [&](const gl::Buffer* buffer, GLuint a, GLint components) {
    if (!buffer) return;
    glVertexArrayVertexBuffer(vao, a, buffer->id(), 0,
                              static_cast<GLsizei>(components * sizeof(float)));
    glEnableVertexArrayAttrib(vao, a);
    glVertexArrayAttribFormat(vao, a, components, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(vao, a, a);
  };
  stream(tangents, ATTRIB_TANGENT, 4);
  stream(g.hasColors ? &g.colors : nullptr, ATTRIB_COLOR, 4);
  stream(g.hasTexcoords1 ? &g.texcoords1 : nullptr, ATTRIB_TEXCOORD_1, 2);
  return gl::VertexArrayHandle(vao);
}

GpuScene::GpuScene(const Scene& scene, bool gpuSrgbDecode) : scene_(scene) {
  // Each material at an offset a uniform-block binding may start at; index -1 (a primitive with
  // none) is the default material, stored last.
  GLint alignment = 16;
  glGetIntegerv(GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT, &alignment);
  const auto align = static_cast<std::size_t>(std::max(alignment, 16));
  materialStride_ = (sizeof(gpu::GpuMaterial) + align - 1) / align * align;
  std::vector<std::byte> packed((scene.materials.size() + 1) * materialStride_);
  for (std::size_t i = 0; i <= scene.materials.size(); ++i) {
    const gpu::GpuMaterial g =
        pack(scene.material(i < scene.materials.size() ? static_cast<int>(i) : -1));
    std::memcpy(packed.data() + i * materialStride_, &g, sizeof g);
  }
  materials_.upload(packed.data(), packed.size());
  view_.upload(nullptr, sizeof(gpu::ViewData));
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
  std::vector<bool> asColor(scene.textures.size()), asData(scene.textures.size());
  for (const Material& m : scene.materials)
    for (const auto& s : m.textureSlots())
      if (s.slot->used())
        (s.srgb ? asColor : asData)[static_cast<std::size_t>(s.slot->texture)] = true;
  // One upload per image and colour space, however many textures share it, and one sampler object
  // per distinct filter and wrap.
  std::map<std::pair<const void*, bool>, int> uploads;
  const bool gpuExactSrgb = gpuSrgbDecode || (!scene.textures.empty() && gpuDecodesSrgbExactly());
  std::map<gl::SamplerDesc, int> samplerOf;
  for (std::size_t i = 0; i < scene.textures.size(); ++i) {
    const TextureImage& t = scene.textures[i];
    GpuTexture& g = textures_.emplace_back();
    if (t.width > maxSize || t.height > maxSize)
      log::warn("{}: texture '{}' is {}x{}, over this context's {}; it is ignored", scene.source,
                t.name, t.width, t.height, maxSize);
    if (!t.rgba || t.width > maxSize || t.height > maxSize) continue;
    auto upload = [&](bool srgb) {
      const auto [it, added] = uploads.try_emplace({t.rgba.get(), srgb}, images_.size());
      if (added)
        images_.push_back(gl::Texture::image(t.rgba->data(), t.width, t.height,
                                             !srgb ? gl::ImageEncoding::Data
                                             : gpuExactSrgb
                                                 ? gl::ImageEncoding::SrgbDecodedByGpu
                                                 : gl::ImageEncoding::SrgbDecodedExactly));
      return it->second;
    };
    if (asColor[i]) g.srgb = upload(true);
    if (asData[i]) g.linear = upload(false);
    const gl::SamplerDesc sampler{orDefault(t.minFilter, GL_LINEAR_MIPMAP_LINEAR),
                                  orDefault(t.magFilter, GL_LINEAR), orDefault(t.wrapS, GL_REPEAT),
                                  orDefault(t.wrapT, GL_REPEAT)};
    const auto [it, added] = samplerOf.try_emplace(sampler, samplers_.size());
    if (added) samplers_.emplace_back(sampler);
    g.sampler = it->second;
  }
  for (const auto& mesh : scene.meshes) {
    auto& out = meshes_.emplace_back();
    for (const auto& p : mesh.primitives) {
      GpuPrimitive g;
      g.vertices.upload(std::span<const Vertex>(p.vertices));
      g.indices.upload(std::span<const std::uint32_t>(p.indices));
      g.indexCount = static_cast<GLsizei>(p.indices.size());
      g.material = p.material;
      g.hasTexcoords = p.hasTexcoords;
      g.hasTangents = !p.tangents.empty();
      g.hasColors = !p.colors.empty();
      g.hasTexcoords1 = !p.texcoords1.empty();
      // The streams only some primitives have, each in a buffer of its own.
      auto stream = [&](gl::Buffer& buffer, const auto& values) {
        using Value = typename std::decay_t<decltype(values)>::value_type;
        if (!values.empty()) buffer.upload(std::span<const Value>(values));
      };
      stream(g.tangents, p.tangents);
      stream(g.colors, p.colors);
      stream(g.texcoords1, p.texcoords1);
      g.vao = vertexArray(g, g.vertices, g.hasTangents ? &g.tangents : nullptr);
      out.push_back(std::move(g));
    }
  }
  makePoses();
  // One draw per instance and primitive, in the queue of its material's alpha mode, sorted by
  // the centre of its node's bounds (docs/lighting.md, "Transparency"): a node's primitives keep
  // their order.
  std::vector<glm::vec3> centers;  // per mesh
  for (const auto& mesh : scene.meshes) {
    Bounds bounds;
    for (const auto& p : mesh.primitives) bounds.add(p.bounds);
    centers.push_back(bounds.valid() ? bounds.center() : glm::vec3(0.0f));
  }
  for (std::size_t i = 0; i < scene.instances.size(); ++i) {
    const auto mesh = static_cast<std::size_t>(scene.instances[i].mesh);
    for (std::size_t p = 0; p < scene.meshes[mesh].primitives.size(); ++p) {
      const auto queue = static_cast<std::size_t>(
          scene.material(scene.meshes[mesh].primitives[p].material).alphaMode);
      queues_[queue].push_back(
          {static_cast<int>(i), static_cast<int>(mesh), static_cast<int>(p), centers[mesh]});
    }
  }
}

// Posed instances draw from their own vertex arrays, over the streams GpuPoses writes.
void GpuScene::makePoses() {
  if (std::none_of(scene_.instances.begin(), scene_.instances.end(),
                   [](const MeshInstance& i) { return i.pose.has_value(); }))
    return;
  std::vector<std::vector<GpuPoses::RestStreams>> rest;
  for (const auto& mesh : meshes_) {
    auto& streams = rest.emplace_back();
    for (const GpuPrimitive& g : mesh)
      streams.push_back({g.vertices, g.hasTangents ? &g.tangents : nullptr});
  }
  poses_.emplace(scene_, rest);
  posedVaos_.resize(scene_.instances.size());
  for (std::size_t i = 0; i < scene_.instances.size(); ++i) {
    if (!poses_->posed(i)) continue;
    const auto& primitives = meshes_[static_cast<std::size_t>(scene_.instances[i].mesh)];
    for (std::size_t p = 0; p < primitives.size(); ++p)
      posedVaos_[i].push_back(
          vertexArray(primitives[p], poses_->vertices(i, p),
                      primitives[p].hasTangents ? &poses_->tangents(i, p) : nullptr));
  }
}

void GpuScene::pose(ShaderLibrary& shaders) {
  if (poses_) poses_->update(shaders);
}

void GpuScene::sort(const glm::dmat4& view) {
  for (auto& queue : queues_) {
    for (auto& d : queue) {
      const MeshInstance& instance = scene_.instances[static_cast<std::size_t>(d.instance)];
      const glm::vec3 center =
          instance.pose ? instance.pose->bounds.center() : d.center;  // a pose moves its bounds
      d.distance = -(view * glm::dmat4(instance.world) * glm::dvec4(glm::dvec3(center), 1.0)).z;
    }
  }
  const auto nearFirst = [](const Draw& a, const Draw& b) { return a.distance < b.distance; };
  auto& opaque = queues_[static_cast<int>(DrawQueue::Opaque)];
  auto& mask = queues_[static_cast<int>(DrawQueue::Mask)];
  auto& blend = queues_[static_cast<int>(DrawQueue::Blend)];
  std::stable_sort(opaque.begin(), opaque.end(), nearFirst);
  std::stable_sort(mask.begin(), mask.end(), nearFirst);
  std::stable_sort(blend.begin(), blend.end(),
                   [](const Draw& a, const Draw& b) { return a.distance > b.distance; });
}

void GpuScene::setAnisotropy(int level) const {
  for (const gl::Sampler& s : samplers_) s.setMaxAnisotropy(static_cast<float>(level));
}

void GpuScene::setMaterial(const gl::Program& program, const GpuPrimitive& primitive) const {
  const Material& m = scene_.material(primitive.material);
  int textures = 0, uvSets = 0;
  // Binds the slot's texture of `set` to `unit` where the primitive has the UVs it reads.
  auto use = [&](const TextureSlot& t, bool srgb, int unit, int slot) {
    const bool uvs = t.texCoord == 0 ? primitive.hasTexcoords : primitive.hasTexcoords1;
    if (!uvs || !t.used()) return;
    const GpuTexture& g = textures_[static_cast<std::size_t>(t.texture)];
    const int image = srgb ? g.srgb : g.linear;
    if (image < 0) return;
    images_[static_cast<std::size_t>(image)].bind(unit);
    samplers_[static_cast<std::size_t>(g.sampler)].bind(unit);
    textures |= 1 << slot;
    uvSets |= t.texCoord << slot;
  };
  use(m.baseColorTexture, true, UNIT_BASE_COLOR, SLOT_BASE_COLOR);
  use(m.emissiveTexture, true, UNIT_EMISSIVE, SLOT_EMISSIVE);
  if (primitive.hasTangents) use(m.normalTexture, false, UNIT_NORMAL_MAP, SLOT_NORMAL);
  use(m.occlusionTexture, false, UNIT_OCCLUSION, SLOT_OCCLUSION);
  use(m.metallicRoughnessTexture, false, UNIT_METALLIC_ROUGHNESS, SLOT_METALLIC_ROUGHNESS);
  const std::size_t index = primitive.material >= 0 ? static_cast<std::size_t>(primitive.material)
                                                    : scene_.materials.size();
  glBindBufferRange(GL_UNIFORM_BUFFER, BINDING_MATERIAL, materials_.id(),
                    static_cast<GLintptr>(index * materialStride_), sizeof(gpu::GpuMaterial));
  // Not a constant 1 interpolated where it has none: perspective-correct interpolation of a
  // constant is not exact.
  program.set("uDraw", glm::ivec4(textures, primitive.hasColors ? 1 : 0, uvSets, 0));
}

void GpuScene::draw(const gl::Program& program, const DrawView& view, DrawQueue queue,
                    const DrawOptions& options) const {
  program.use();
  const gpu::ViewData viewData{view.projection};
  glNamedBufferSubData(view_.id(), 0, sizeof viewData, &viewData);
  glBindBufferBase(GL_UNIFORM_BUFFER, BINDING_VIEW, view_.id());
  // Transforms and materials are set where they change from the draw before.
  int current = -1;
  bool hidden = false;                 // the current instance's
  const GpuPrimitive* last = nullptr;  // the one whose material is set
  for (const Draw& d : queues_[static_cast<int>(queue)]) {
    const MeshInstance& instance = scene_.instances[static_cast<std::size_t>(d.instance)];
    if (d.instance != current) {
      current = d.instance;
      // An animation may scale a node to 0 to hide it: nothing to draw, and no normal matrix.
      hidden = !scene_.hierarchy.nodes.empty() &&
               std::abs(glm::determinant(glm::mat3(instance.world))) < 1e-30f;
      if (hidden) continue;
      const glm::mat4 modelView(view.view *
                                glm::dmat4(instance.world));  // in double: see Light.cpp
      program.set("uModelView", modelView);
      program.set("uNormalMatrix", options.modelViewNormals
                                       ? glm::mat3(modelView)
                                       : glm::transpose(glm::inverse(glm::mat3(modelView))));
    }
    if (hidden) continue;
    const GpuPrimitive& primitive =
        meshes_[static_cast<std::size_t>(d.mesh)][static_cast<std::size_t>(d.primitive)];
    // Single-sided back faces are culled (glTF; the pass's state leaves the cull face at the back);
    // a mirroring transform reverses which winding is front.
    glFrontFace(instance.mirrored() ? GL_CW : GL_CCW);
    options.cullBackFaces && !scene_.material(primitive.material).doubleSided
        ? glEnable(GL_CULL_FACE)
        : glDisable(GL_CULL_FACE);
    if (options.materials && (!last || primitive.materialKey() != last->materialKey())) {
      last = &primitive;
      setMaterial(program, primitive);
    }
    glBindVertexArray(instance.pose ? posedVaos_[static_cast<std::size_t>(d.instance)]
                                                [static_cast<std::size_t>(d.primitive)]
                                                    .id()
                                    : primitive.vao.id());
    glDrawElements(GL_TRIANGLES, primitive.indexCount, GL_UNSIGNED_INT, nullptr);
  }
  glBindVertexArray(0);
}

}  // namespace illum
