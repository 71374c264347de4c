#include "scene/SceneFile.hpp"

#include "scene/GltfLoader.hpp"
#include "scene/InputFile.hpp"
#include "scene/JsonReader.hpp"
#include "scene/Shapes.hpp"
#include "scene/StrictJson.hpp"
#include "util/Errors.hpp"
#include "util/Paths.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <map>

namespace illum {

namespace {

constexpr float kBig = 1e7f;

glm::mat4 transformOf(const JsonObject& o) {
  const glm::vec3 position = o.vec3("position", -kBig, kBig).value_or(glm::vec3(0.0f));
  const glm::vec3 degrees = o.vec3("rotation", -3600.0f, 3600.0f).value_or(glm::vec3(0.0f));
  const glm::vec3 scale = o.scalarOrVec3("scale", -1e6f, 1e6f).value_or(glm::vec3(1.0f));
  if (glm::any(glm::lessThan(glm::abs(scale), glm::vec3(1e-6f))))
    o.fail("scale", "must not be zero (nor under 1e-6 in size)");
  // Rotations in degrees about x, then y, then z.
  glm::mat4 m = glm::translate(glm::mat4(1.0f), position);
  m = glm::rotate(m, glm::radians(degrees.z), glm::vec3(0, 0, 1));
  m = glm::rotate(m, glm::radians(degrees.y), glm::vec3(0, 1, 0));
  m = glm::rotate(m, glm::radians(degrees.x), glm::vec3(1, 0, 0));
  return glm::scale(m, scale);
}

Material materialOf(const JsonObject& o, const std::string& name) {
  Material m;
  m.name = name;
  if (auto c = o.vec3("baseColor", 0.0f, 1e4f)) m.baseColor = glm::vec4(*c, 1.0f);
  m.kd = o.vec3("kd", 0.0f, 1e4f);
  m.ks = o.vec3("ks", 0.0f, 1e4f);
  m.ka = o.vec3("ka", 0.0f, 1e4f);
  m.emissive = o.vec3("emissive", 0.0f, 1e6f).value_or(glm::vec3(0.0f));
  m.metallic = static_cast<float>(o.number("metallic", 0.0, 1.0).value_or(0.0));
  m.roughness = static_cast<float>(o.number("roughness", 0.0, 1.0).value_or(0.5));
  // clamped when used
  if (auto s = o.number("shininess", -1e9, 1e9)) m.shininess = static_cast<float>(*s);
  if (auto model = o.string("model", shadingModelNames())) m.model = parseShadingModel(*model);
  m.toonBands = o.integer("toonBands", 1, 256).value_or(4);
  m.doubleSided = o.boolean("doubleSided").value_or(false);
  o.finish();
  return m;
}

// A glTF file's meshes, materials and textures, appended to the scene once however often it is
// placed; what each placement adds: instances of those meshes and copies of its lights.
struct GltfPart {
  std::vector<MeshInstance> instances;
  std::vector<Light> lights;
  std::vector<Attachment> attachments;  // of its instances and lights, by their index here
};

GltfPart append(Scene& into, Scene part) {
  const int meshes = static_cast<int>(into.meshes.size()),
            materials = static_cast<int>(into.materials.size()),
            textures = static_cast<int>(into.textures.size());
  for (auto& m : part.materials)
    for (const auto& s : m.textureSlots())
      if (s.slot->used()) s.slot->texture += textures;
  for (auto& mesh : part.meshes)
    for (auto& p : mesh.primitives) p.material = p.material >= 0 ? p.material + materials : -1;
  for (auto& i : part.instances) i.mesh += meshes;
  // Its nodes, skins and animations once, however often it is placed; its placements attach to
  // them.
  Hierarchy& h = into.hierarchy;
  const int nodes = static_cast<int>(h.nodes.size()), skins = static_cast<int>(h.skins.size());
  for (auto& n : part.hierarchy.nodes)
    if (n.parent >= 0) n.parent += nodes;
  for (auto& skin : part.hierarchy.skins)
    for (int& j : skin.joints) j += nodes;
  for (auto& i : part.instances)
    if (i.skin >= 0) i.skin += skins;
  for (auto& clip : part.animation.clips)
    for (auto& c : clip.channels) c.node += nodes;
  std::vector<Attachment> attachments;
  for (Attachment a : part.hierarchy.attachments)
    if (a.kind != Attachment::Kind::Camera)
      attachments.push_back({a.kind, a.index, a.node + nodes});
  std::move(part.hierarchy.nodes.begin(), part.hierarchy.nodes.end(), std::back_inserter(h.nodes));
  std::move(part.hierarchy.skins.begin(), part.hierarchy.skins.end(), std::back_inserter(h.skins));
  auto& clips = into.animation.clips;
  std::move(part.animation.clips.begin(), part.animation.clips.end(), std::back_inserter(clips));
  into.animation.playing.assign(clips.size(), true);
  std::move(part.meshes.begin(), part.meshes.end(), std::back_inserter(into.meshes));
  std::move(part.materials.begin(), part.materials.end(), std::back_inserter(into.materials));
  std::move(part.textures.begin(), part.textures.end(), std::back_inserter(into.textures));
  return {std::move(part.instances), std::move(part.lights), std::move(attachments)};
}

void place(Scene& into, const GltfPart& part, const glm::mat4& transform) {
  const std::size_t instances = into.instances.size(), lights = into.lights.size();
  for (Attachment a : part.attachments) {
    a.index += static_cast<int>(a.kind == Attachment::Kind::Instance ? instances : lights);
    a.placement = transform;
    into.hierarchy.attachments.push_back(a);
  }
  for (MeshInstance i : part.instances) {
    i.world = transform * i.world;
    into.instances.push_back(std::move(i));
  }
  for (Light light : part.lights) {
    std::visit(
        [&](auto& l) {
          if constexpr (requires { l.position; })
            l.position = glm::vec3(transform * glm::vec4(l.position, 1.0f));
          if constexpr (requires { l.direction; })
            l.direction = glm::normalize(glm::vec3(transform * glm::vec4(l.direction, 0.0f)));
        },
        light.kind);
    into.lights.push_back(std::move(light));
  }
}

// What one scene file's load shares: its budget and inputs, and each glTF file it has loaded.
struct SceneFileLoad {
  SceneLoad load;
  std::filesystem::path dir;                        // canonical
  std::map<std::filesystem::path, GltfPart> gltfs;  // by canonical path
};

const GltfPart& gltfPart(Scene& scene, const JsonObject& o, const std::string& file,
                         SceneFileLoad& state) {
  if (state.load.options.confine && std::filesystem::path(file).is_absolute())
    o.fail("gltf", "'" + file +
                       "' is an absolute path: a scene file names its files relative to itself, so "
                       "that it moves with them (--unconfined lifts this)");
  const std::filesystem::path path = canonicalPath(state.dir / file);
  if (auto it = state.gltfs.find(path); it != state.gltfs.end()) return it->second;
  try {
    return state.gltfs[path] = append(scene, loadGltf(state.dir / file, state.load));
  } catch (const Error& e) {
    o.fail("gltf", e.what());
  }
}

void addObject(Scene& scene, const JsonObject& o, const std::map<std::string, int>& materials,
               SceneFileLoad& state) {
  // A shape's material: a name from "materials", or written inline.
  if (o.has("gltf") && o.has("material"))
    o.fail("material", "applies to shapes; a glTF file brings its own");
  int material = -1;
  if (o.isObject("material")) {
    material = static_cast<int>(scene.materials.size());
    scene.materials.push_back(materialOf(*o.object("material"), o.path() + ".material"));
  } else if (auto name = o.string("material")) {
    const auto it = materials.find(*name);
    if (it == materials.end())
      o.fail("material", "no material named \"" + *name + "\" in \"materials\"");
    material = it->second;
  }
  const std::string at = o.file() + ": " + o.path();
  glm::mat4 transform = transformOf(o);
  // `repeat`: a grid of copies, count [x, y, z] with spacing [x, y, z], centred on the object's
  // position.
  glm::ivec3 count(1);
  glm::vec3 spacing(0.0f);
  if (auto r = o.object("repeat")) {
    const glm::vec3 c = r->scalarOrVec3("count", 1.0f, 1000.0f).value_or(glm::vec3(1.0f));
    if (glm::any(glm::notEqual(c, glm::floor(c))))
      r->fail("count", "expected whole numbers of copies");
    count = glm::ivec3(c);
    spacing = r->vec3("spacing", -kBig, kBig).value_or(glm::vec3(1.0f));
    r->finish();
    if (count.x * count.y * count.z > 100000) o.fail("repeat", "more than 100000 copies");
  }
  // A shape is one mesh; a glTF file's meshes are loaded once per file. Either is instanced per
  // copy.
  GltfPart shape, unlit;
  const GltfPart* part = &shape;
  if (auto file = o.string("gltf")) {
    part = &gltfPart(scene, o, *file, state);
    if (!o.boolean("lights").value_or(true)) {  // placed without its own lights
      unlit.instances = part->instances;
      for (const Attachment& a : part->attachments)
        if (a.kind == Attachment::Kind::Instance) unlit.attachments.push_back(a);
      part = &unlit;
    }
  } else {
    const auto kind = o.string("shape", {"sphere", "plane", "box"});
    if (!kind) o.fail("shape", "each object needs \"gltf\": FILE or \"shape\": sphere|plane|box");
    const int rings = o.integer("rings", 2, 1024).value_or(32);
    const int divisions = o.integer("divisions", 1, 1024).value_or(1);
    const std::uint64_t r = rings, d = divisions;
    state.load.budget.vertices(*kind == "sphere"  ? (r + 1) * (2 * r + 1)
                               : *kind == "plane" ? (d + 1) * (d + 1)
                                                  : 24,
                               at + " vertices");
    state.load.budget.triangles(*kind == "sphere"  ? 4 * r * r
                                : *kind == "plane" ? 2 * d * d
                                                   : 12,
                                at + " triangles");
    Primitive p = *kind == "sphere"  ? makeSphere(rings, 2 * rings, material)
                  : *kind == "plane" ? makePlane(divisions, material)
                                     : makeBox(material);
    shape.instances.push_back({static_cast<int>(scene.meshes.size()), glm::mat4(1.0f)});
    scene.meshes.push_back({*kind, {std::move(p)}});
  }
  o.finish();
  std::uint64_t instances = scene.instances.size(), lights = scene.lights.size();
  const auto copies = static_cast<std::uint64_t>(count.x) * count.y * count.z;
  SceneBudget::charge(instances, copies * part->instances.size(), limits::kInstances,
                      at + " mesh instances");
  SceneBudget::charge(lights, copies * part->lights.size(), limits::kLights, at + " lights");
  for (int x = 0; x < count.x; ++x)
    for (int y = 0; y < count.y; ++y)
      for (int z = 0; z < count.z; ++z) {
        const glm::vec3 offset = spacing * (glm::vec3(x, y, z) - (glm::vec3(count) - 1.0f) * 0.5f);
        place(scene, *part, glm::translate(glm::mat4(1.0f), offset) * transform);
      }
}

Light lightOf(const JsonObject& o) {
  const auto type = o.string("type", {"point", "spot", "directional"});
  if (!type) o.fail("type", "expected point|spot|directional");
  LocalLight base;
  base.color = o.vec3("color", 0.0f, 1e6f).value_or(glm::vec3(1.0f));
  base.intensity = static_cast<float>(o.number("intensity", 0.0, 1e9).value_or(1.0));
  if (auto r = o.number("range", 1e-6, 1e9)) base.range = static_cast<float>(*r);
  base.position = o.vec3("position", -kBig, kBig).value_or(glm::vec3(0.0f));
  glm::vec3 direction = o.vec3("direction", -1e6f, 1e6f).value_or(glm::vec3(0.0f, -1.0f, 0.0f));
  if (auto target = o.vec3("target", -kBig, kBig)) direction = *target - base.position;
  if (glm::length(direction) < 1e-9f)
    o.fail("direction", "must not be zero (or equal to the position)");
  direction = glm::normalize(direction);
  Light light{o.string("name").value_or(*type), PointLight{}};
  light.castShadows = o.boolean("castShadows").value_or(false);
  if (*type == "point") {
    PointLight p;
    static_cast<LocalLight&>(p) = base;
    light.kind = p;
  } else if (*type == "spot") {
    SpotLight s;
    static_cast<LocalLight&>(s) = base;
    s.direction = direction;
    // inner against outer as written, not as rounded to float (inner = outer = 0.7 is a hard edge)
    const double outer = o.number("outer", 0.0, 1.5707964).value_or(0.785398);
    s.outerCone = static_cast<float>(outer);
    s.innerCone = static_cast<float>(o.number("inner", 0.0, outer).value_or(0.0));
    s.exponent = static_cast<float>(o.number("exponent", 0.0, 1e4).value_or(0.0));
    light.kind = s;
  } else {
    DirectionalLight d;
    static_cast<LightColor&>(d) = base;
    d.direction = direction;
    light.kind = d;
  }
  o.finish();
  return light;
}

LightGenerator generatorOf(const JsonObject& o) {
  LightGenerator g;
  g.grid = *o.string("generate", {"grid", "random"}) == "grid";
  g.count = o.integer("count", 1, 1 << 20).value_or(16);
  g.type =
      o.string("type", {"point", "spot"}).value_or("point") == "spot" ? LIGHT_SPOT : LIGHT_POINT;
  g.seed = static_cast<unsigned>(o.integer("seed", 0, 1 << 30).value_or(1));
  g.min = o.vec3("min", -kBig, kBig).value_or(glm::vec3(-1.0f));
  g.max = o.vec3("max", -kBig, kBig).value_or(glm::vec3(1.0f));
  if (auto r = o.number("range", 1e-6, 1e9)) g.range = static_cast<float>(*r);
  g.intensity = static_cast<float>(o.number("intensity", 0.0, 1e9).value_or(1.0));
  g.color = o.vec3("color", 0.0f, 1e6f).value_or(glm::vec3(1.0f));
  g.colorSpread = static_cast<float>(o.number("colorSpread", 0.0, 1.0).value_or(0.0));
  const double outer = o.number("outer", 0.0, 1.5707964).value_or(0.6);
  g.spotOuter = static_cast<float>(outer);
  g.spotInner = static_cast<float>(o.number("inner", 0.0, outer).value_or(outer * 0.7));
  if (auto orbit = o.object("orbit")) {
    g.orbitRadius = static_cast<float>(orbit->number("radius", 0.0, 1e6).value_or(1.0));
    g.orbitPeriod = static_cast<float>(orbit->number("period", 0.01, 1e6).value_or(10.0));
    orbit->finish();
  }
  o.finish();
  return g;
}

}  // namespace

Scene loadScene(const std::filesystem::path& file, const LoadOptions& options) {
  return extensionOf(file) == ".json" ? loadSceneFile(file, options) : loadGltf(file, options);
}

Scene loadSceneFile(const std::filesystem::path& file, const LoadOptions& options) {
  nlohmann::json json;
  try {
    json = parseStrictJson(readInputFile(file, limits::kSceneFileBytes));
  } catch (const Error& e) {
    throw errorOf(file, e.what());
  }
  const JsonObject root(json, "", file.string());
  // Paths are relative to the scene file's own folder (a linked file's: its target's).
  SceneFileLoad state{{options, {}, {canonicalPath(file)}}, canonicalPath(file).parent_path(), {}};
  Scene scene;
  scene.source = file.string();
  std::map<std::string, int> materials;
  for (const auto& [name, m] : root.members("materials")) {
    materials[name] = static_cast<int>(scene.materials.size());
    scene.materials.push_back(materialOf(m, name));
  }
  for (const auto& o : root.objects("objects")) addObject(scene, o, materials, state);
  scene.inputs = std::move(state.load.inputs);
  const auto lights = root.objects("lights");
  if (lights.size() > limits::kLights)
    root.fail("lights", std::to_string(lights.size()) + " lights, over the limit of " +
                            std::to_string(limits::kLights));
  for (const auto& l : lights)
    if (l.has("generate"))
      scene.generators.push_back(generatorOf(l));
    else
      scene.lights.push_back(lightOf(l));
  if (auto s = root.object("sun")) {
    Sun sun;
    sun.period = static_cast<float>(s->number("period", 0.01, 1e7).value_or(24.0));
    sun.intensity = static_cast<float>(s->number("intensity", 0.0, 1e6).value_or(3.0));
    if (auto a = s->vec3("axis", -1.0f, 1.0f)) sun.axis = *a;
    if (auto r = s->vec3("sunrise", -1.0f, 1.0f)) sun.sunrise = *r;
    // The sun turns `sunrise` about `axis`: neither may be zero, nor may they be parallel.
    if (glm::length(sun.axis) < 1e-3f) s->fail("axis", "must not be zero");
    if (glm::length(sun.sunrise) < 1e-3f) s->fail("sunrise", "must not be zero");
    sun.axis = glm::normalize(sun.axis);
    sun.sunrise = glm::normalize(sun.sunrise);
    if (std::abs(glm::dot(sun.axis, sun.sunrise)) > 0.999f)
      s->fail("sunrise", "must not be parallel to the axis");
    if (auto a = s->vec3("dayAmbient", 0.0f, 1e3f)) sun.dayAmbient = *a;
    if (auto a = s->vec3("nightAmbient", 0.0f, 1e3f)) sun.nightAmbient = *a;
    Light light{"sun", DirectionalLight{}};
    light.castShadows = s->boolean("castShadows").value_or(false);
    s->finish();
    scene.animation.sun = sun;
    scene.animation.sunLight = static_cast<int>(scene.lights.size());
    scene.lights.push_back(light);
  }
  scene.fixedLights = scene.lights.size();
  regenerateLights(scene, 1.0f);
  scene.ambient = root.vec3("ambient", 0.0f, 1e3f);
  scene.defaultLight = root.boolean("defaultLight").value_or(true);
  scene.background = root.vec3("background", 0.0f, 1e6f).value_or(glm::vec3(0.0f));
  scene.defaultPath = root.string("path", {"deferred", "forward", "gouraud", "gouraud-flat"});
  scene.defaultModel = root.string("model", shadingModelNames());
  // posed before a camera given in part is framed on its bounds
  scene.time = static_cast<float>(root.number("time", -1e9, 1e9).value_or(0.0));
  animate(scene, scene.time);
  if (auto c = root.object("camera")) {
    const float yfov = static_cast<float>(c->number("yfov", 1e-4, 3.14).value_or(0.8));  // glTF's
    // A camera given in part frames the scene for the rest (as a scene without one is framed):
    // the target is the scene's centre, and the position backs off from the target until the
    // field of view holds the whole scene, with the near and far planes around it.
    const Bounds bounds = scene.bounds();
    const Camera framed = Camera::framing(bounds, 1.0f, yfov);
    const auto position = c->vec3("position", -kBig, kBig);
    const glm::vec3 center = bounds.valid() ? bounds.center() : glm::vec3(0.0f);
    const glm::vec3 target = c->vec3("target", -kBig, kBig).value_or(center);
    const glm::vec3 eye = position.value_or(target + glm::vec3(framed.world[3]) - center);
    if (glm::length(target - eye) < 1e-6f) c->fail("target", "must differ from the position");
    const glm::vec3 forward = glm::normalize(target - eye);
    const glm::vec3 up = std::abs(forward.y) > 0.999f ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0);
    Camera camera;
    camera.world = glm::inverse(glm::lookAt(eye, target, up));
    camera.yfov = yfov;
    camera.znear =
        static_cast<float>(c->number("znear", 1e-6, 1e6).value_or(position ? 0.1 : framed.znear));
    if (auto far = c->number("zfar", camera.znear * 1.0001, 1e12))
      camera.zfar = static_cast<float>(*far);
    else if (!position)
      camera.zfar = std::max(*framed.zfar, camera.znear * 2.0f);
    c->finish();
    scene.camera = camera;
  }
  root.finish();
  checkSceneCost(scene);
  return scene;
}

void regenerateLights(Scene& scene, float countScale) {
  std::uint64_t total = scene.fixedLights;
  for (const auto& g : scene.generators)
    SceneBudget::charge(total, g.lightCount(countScale), limits::kLights,
                        scene.source + ": generated lights");
  scene.lights.resize(scene.fixedLights);
  std::erase_if(scene.animation.orbits, [&](const LightOrbit& o) {
    return o.light >= static_cast<int>(scene.fixedLights);
  });
  for (const auto& g : scene.generators) generateLights(scene, g, countScale);
}

}  // namespace illum
