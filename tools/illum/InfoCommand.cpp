#include "Commands.hpp"
#include "RenderOptions.hpp"
#include "Usage.hpp"
#include "frame/GBufferLayout.hpp"
#include "gpu/LightList.hpp"
#include "render/FramePaths.hpp"
#include "render/Renderer.hpp"
#include "util/Errors.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <glm/gtc/type_ptr.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

namespace illum::cli {

namespace {

// What the frame models and why, with what the path cannot show.
std::vector<std::string> reasons(const FrameNeeds& needs, const RenderSettings& settings) {
  std::vector<std::string> out = needs.reasons;
  const bool gouraud =
      settings.path == RenderPath::Gouraud || settings.path == RenderPath::GouraudFlat;
  if (gouraud && needs.normalMaps)
    out.push_back("normal maps ignored: Gouraud shades per vertex, where there is no texel");
  return out;
}

// What moves: each animation with its channels by path, the nodes they move and its duration.
nlohmann::json animationsJson(const Scene& scene) {
  nlohmann::json out = nlohmann::json::array();
  const auto& clips = scene.animation.clips;
  for (std::size_t i = 0; i < clips.size(); ++i) {
    std::map<std::string, int> paths;
    std::set<int> nodes;
    for (const Channel& c : clips[i].channels) {
      static const char* names[] = {"translation", "rotation", "scale", "weights"};
      ++paths[names[static_cast<int>(c.path)]];
      nodes.insert(c.node);
    }
    out.push_back({{"index", i},
                   {"name", clips[i].name},
                   {"channels", clips[i].channels.size()},
                   {"paths", paths},
                   {"nodes", nodes.size()},
                   {"duration", clips[i].duration},
                   {"plays", static_cast<bool>(scene.animation.playing[i])}});
  }
  return out;
}

nlohmann::json skinsJson(const Scene& scene) {
  nlohmann::json out = nlohmann::json::array();
  for (const Skin& skin : scene.hierarchy.skins)
    out.push_back({{"name", skin.name}, {"joints", skin.joints.size()}});
  return out;
}

nlohmann::json morphTargetsJson(const Scene& scene) {
  nlohmann::json out = nlohmann::json::array();
  for (const Mesh& mesh : scene.meshes)
    if (!mesh.primitives.empty() && !mesh.primitives[0].targets.empty())
      out.push_back({{"mesh", mesh.name}, {"targets", mesh.primitives[0].targets.size()}});
  return out;
}

nlohmann::json describe(const Scene& scene, const RenderSettings& settings) {
  using nlohmann::json;
  int types[3] = {0, 0, 0}, volumes[3] = {0, 0, 0};  // by LIGHT_* type, by LightList::Volume
  for (const auto& l : scene.lights) {
    ++types[l.type()];
    ++volumes[static_cast<int>(LightList::volumeOf(l))];
  }
  bool defaultLight = false;  // only the default light is fixed to the camera
  for (const auto& l : scene.lights)
    if (const auto* d = std::get_if<DirectionalLight>(&l.kind)) defaultLight |= d->fixedToCamera;
  const json lights = {{"point", types[LIGHT_POINT]},
                       {"spot", types[LIGHT_SPOT]},
                       {"directional", types[LIGHT_DIRECTIONAL]},
                       {"default", defaultLight}};
  json materials = json::array();
  std::set<std::string> models;
  for (const auto& m : scene.materials) {
    models.insert(toString(m.shadingModel()));
    materials.push_back(
        {{"name", m.name},
         {"model", toString(m.shadingModel())},
         {"shininess", m.specularExponent()},
         {"doubleSided", m.doubleSided},
         {"ignoredExtensions", m.ignoredExtensions},
         {"alphaMode", m.alphaMode == AlphaMode::Blend  ? "BLEND"
                       : m.alphaMode == AlphaMode::Mask ? "MASK"
                                                        : "OPAQUE"},
         {"textures", int(m.baseColorTexture.used()) + int(m.emissiveTexture.used()) +
                          int(m.normalTexture.used()) + int(m.occlusionTexture.used())}});
  }
  if (scene.materials.empty()) models.insert("phong");
  const Frame frame = buildFrame(scene, settings);
  const GBufferLayout& layout = frame.layout;
  const GBufferLayout full =
      GBufferLayout::make(settings.normals, settings.positions, FrameNeeds::all());
  json channels = json::array();
  for (const auto& c : layout.channels)
    channels.push_back(
        {{"name", c.name}, {"bytesPerPixel", bytesPerTexel(c.format)}, {"holds", c.contents}});
  const Bounds b = scene.bounds();
  const auto cameraJson = [](const Camera& c) {
    return json{{"type", c.ymag ? "orthographic" : "perspective"},
                {c.ymag ? "ymag" : "yfov", c.ymag ? *c.ymag : c.yfov},
                {"znear", c.znear},
                {"zfar", c.zfar ? json(*c.zfar) : json("infinite")}};
  };
  json camera = json{{"source", "framed from the scene bounds"}};
  if (scene.camera) {
    camera = cameraJson(*scene.camera);
    camera["source"] = "file";
  }
  json cameras = json::array();
  for (const Camera& c : scene.cameras) cameras.push_back(cameraJson(c));
  std::size_t primitives = 0;
  for (const auto& m : scene.meshes) primitives += m.primitives.size();
  return {
      {"file", scene.source},
      {"animations", animationsJson(scene)},
      {"skins", skinsJson(scene)},
      {"morphTargets", morphTargetsJson(scene)},
      {"posedInstances", std::count_if(scene.instances.begin(), scene.instances.end(),
                                       [](const MeshInstance& i) { return i.pose.has_value(); })},
      {"meshes", scene.meshes.size()},
      {"primitives", primitives},
      {"instances", scene.instances.size()},
      {"triangles", scene.triangleCount()},
      {"materials", materials},
      {"textures", scene.textures.size()},
      {"lights", lights},
      {"camera", camera},
      {"cameras", cameras},
      {"bounds",
       b.valid() ? json{{"min", {b.min.x, b.min.y, b.min.z}}, {"max", {b.max.x, b.max.y, b.max.z}}}
                 : json()},
      {"frame",
       {{"path", toString(settings.path)},
        {"lighting", settings.path == RenderPath::Deferred ? toString(frame.lighting) : "-"},
        {"view", toString(settings.view)},
        {"graph", frame.plan.describe(settings.width, settings.height)},
        {"shadingModels", models},
        {"gbuffer", channels},
        {"gbufferBytesPerPixel", layout.bytesPerPixel()},
        {"fullGbufferBytesPerPixel", full.bytesPerPixel()},
        {"gbufferWhy", reasons(frame.needs, settings)},
        {"shaderVariants", frame.variants.defines},
        {"lightDraws",
         {{"fullscreen", volumes[0]}, {"spheres", volumes[1]}, {"cones", volumes[2]}}}}}};
}

std::string mib(std::size_t bytes) {
  return fmt::format("{:.1f} MiB", static_cast<double>(bytes) / (1 << 20));
}

// One line of the text report, with control characters escaped as messages escape them: names from
// a file (ESC, CR, BEL) reach the terminal as data.
__attribute__((format(printf, 1, 2))) void say(const char* format, ...) {
  std::va_list args, again;
  va_start(args, format);
  va_copy(again, args);
  const int n = std::vsnprintf(nullptr, 0, format, args);
  va_end(args);
  std::string line(static_cast<std::size_t>(std::max(n, 0)) + 1, '\0');
  std::vsnprintf(line.data(), line.size(), format, again);
  va_end(again);
  line.resize(static_cast<std::size_t>(std::max(n, 0)));
  if (!line.empty() && line.back() == '\n') line.pop_back();
  std::printf("%s\n", printable(line).c_str());
}

std::string joined(const nlohmann::json& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n.get<std::string>();
  return out.empty() ? "-" : out;
}

// The frame graph: the passes in order with what each reads, writes and creates, then every
// resource with its format, its bytes at the output size, its creator and its readers.
void printGraph(const nlohmann::json& f) {
  const auto& g = f["graph"];
  say("  frame: %s path, %s lighting, %s view, %dx%d, %s of frame resources\n",
      f["path"].get<std::string>().c_str(), f["lighting"].get<std::string>().c_str(),
      f["view"].get<std::string>().c_str(), g["size"][0].get<int>(), g["size"][1].get<int>(),
      mib(g["frameBytes"].get<std::size_t>()).c_str());
  for (const auto& p : g["passes"]) {
    say("    %-22s reads %s\n", p["name"].get<std::string>().c_str(), joined(p["reads"]).c_str());
    if (!p["writes"].empty()) say("    %-22s writes %s\n", "", joined(p["writes"]).c_str());
    say("    %-22s creates %s\n", "", joined(p["creates"]).c_str());
  }
  if (!g["dropped"].empty())
    say("    not run (nothing reads what they make): %s\n", joined(g["dropped"]).c_str());
  say("  resources:\n");
  for (const auto& r : g["resources"]) {
    // A texture not of the output's size says its own (a shadow map's "2048x2048x4").
    const bool sized = r.contains("extent") && r["extent"] != "output";
    say("    %-16s %-10s %10s  %s -> %s%s%s\n", r["name"].get<std::string>().c_str(),
        r.contains("format") ? r["format"].get<std::string>().c_str()
                             : r["kind"].get<std::string>().c_str(),
        mib(r["bytes"].get<std::size_t>()).c_str(), r["createdBy"].get<std::string>().c_str(),
        joined(r["readBy"]).c_str(), r["output"].get<bool>() ? " (output)" : "",
        sized ? (", " + r["extent"].get<std::string>()).c_str() : "");
  }
}

// The animations (with what --animation calls them), skins and morph targets.
void printMotion(const nlohmann::json& j) {
  if (!j["animations"].empty())
    say("  animations %zu (--animation NAME|INDEX|all|none):\n", j["animations"].size());
  for (const auto& a : j["animations"]) {
    std::string paths;
    for (const auto& [path, n] : a["paths"].items())
      paths += (paths.empty() ? "" : ", ") + std::to_string(n.get<int>()) + " " + path;
    say("    %zu %s: %.3g s, %zu channels (%s) on %zu nodes%s\n", a["index"].get<std::size_t>(),
        a["name"].get<std::string>().c_str(), a["duration"].get<double>(),
        a["channels"].get<std::size_t>(), paths.empty() ? "none drawn" : paths.c_str(),
        a["nodes"].get<std::size_t>(), a["plays"].get<bool>() ? ", plays" : "");
  }
  for (std::size_t i = 0; i < j["skins"].size(); ++i)
    say("  skin %zu%s: %zu joints\n", i,
        j["skins"][i]["name"] == ""
            ? ""
            : (" " + excerpt(j["skins"][i]["name"].get<std::string>())).c_str(),
        j["skins"][i]["joints"].get<std::size_t>());
  for (const auto& m : j["morphTargets"])
    say("  morph targets: %zu on mesh %s\n", m["targets"].get<std::size_t>(),
        m["mesh"].get<std::string>().c_str());
  if (j["posedInstances"].get<std::size_t>() > 0)
    say("  posed on the GPU each frame its pose changes: %zu instances\n",
        j["posedInstances"].get<std::size_t>());
}

void printText(const nlohmann::json& j) {
  say("%s\n", j["file"].get<std::string>().c_str());
  say("  meshes %zu (%zu primitives, %zu instances), %zu triangles\n",
      j["meshes"].get<std::size_t>(), j["primitives"].get<std::size_t>(),
      j["instances"].get<std::size_t>(), j["triangles"].get<std::size_t>());
  say("  materials %zu, textures %zu\n", j["materials"].size(), j["textures"].get<std::size_t>());
  for (const auto& m : j["materials"])
    say("    %-24s %-12s shininess %-8.1f %s%s%s\n", m["name"].get<std::string>().c_str(),
        m["model"].get<std::string>().c_str(), m["shininess"].get<double>(),
        m["alphaMode"].get<std::string>().c_str(),
        m["doubleSided"].get<bool>() ? ", double-sided" : "",
        m["ignoredExtensions"].empty() ? ""
                                       : (", ignores " + joined(m["ignoredExtensions"])).c_str());
  printMotion(j);
  say("  lights: %d point, %d spot, %d directional%s\n", j["lights"]["point"].get<int>(),
      j["lights"]["spot"].get<int>(), j["lights"]["directional"].get<int>(),
      j["lights"]["default"].get<bool>() ? " (the default light: the scene has none)" : "");
  say("  camera: %s\n", j["camera"]["source"].get<std::string>().c_str());
  for (std::size_t i = 0; i < j["cameras"].size(); ++i) {
    const auto& c = j["cameras"][i];
    const bool ortho = c["type"] == "orthographic";
    say("    --camera %zu: %s, %s %g, znear %g, zfar %s\n", i, c["type"].get<std::string>().c_str(),
        ortho ? "ymag" : "yfov", c[ortho ? "ymag" : "yfov"].get<double>(), c["znear"].get<double>(),
        c["zfar"].dump().c_str());
  }
  const auto& f = j["frame"];
  printGraph(f);
  say("    shading models: %s\n", f["shadingModels"].dump().c_str());
  say("    light draws: %d fullscreen, %d spheres, %d cones (instanced)\n",
      f["lightDraws"]["fullscreen"].get<int>(), f["lightDraws"]["spheres"].get<int>(),
      f["lightDraws"]["cones"].get<int>());
  say("    G-buffer, %d bytes per pixel with depth (the full layout: %d):\n",
      f["gbufferBytesPerPixel"].get<int>(), f["fullGbufferBytesPerPixel"].get<int>());
  for (const auto& why : f["gbufferWhy"]) say("      - %s\n", why.get<std::string>().c_str());
  say("    shader variants: %s\n", joined(f["shaderVariants"]).c_str());
  for (const auto& c : f["gbuffer"])
    say("      %-9s %2d B  %s\n", c["name"].get<std::string>().c_str(),
        c["bytesPerPixel"].get<int>(), c["holds"].get<std::string>().c_str());
}

}  // namespace

int infoCommand(const std::vector<std::string>& args) {
  const Arguments a = parseArguments(args, commandHelp("info"));
  if (a.positional().size() != 1) throw UsageError("info takes one SCENE");
  RenderSettings settings = frameSettings(a);
  Scene scene = loadScene(a, false);  // nothing here needs a texel
  if (const auto time = a.number("--time", -kLargestTime, kLargestTime)) animate(scene, *time);
  applySceneDefaults(settings, scene, a);
  const auto j = describe(scene, settings);
  // File and material names need not be UTF-8: JSON gets U+FFFD for what is not.
  if (a.flag("--json"))
    std::printf("%s\n", j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
  else
    printText(j);
  return 0;
}

}  // namespace illum::cli
