#include "SceneSave.hpp"

#include "scene/InputFile.hpp"
#include "scene/SceneLimits.hpp"
#include "scene/StrictJson.hpp"
#include "util/Errors.hpp"
#include "util/Log.hpp"
#include "util/OutputFiles.hpp"

#include <fmt/format.h>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>

namespace illum::viewer {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json vec(const glm::vec3& v) { return json::array({v.x, v.y, v.z}); }

bool isSceneFile(const fs::path& file) {
  const std::string name = file.filename().string();
  return name.size() > 5 && name.substr(name.size() - 5) == ".json";
}

json lightJson(const Light& light) {
  json j;
  std::visit(
      [&](const auto& l) {
        j["color"] = vec(l.color);
        j["intensity"] = l.intensity;
        if constexpr (requires { l.position; }) {
          j["position"] = vec(l.position);
          if (l.range) j["range"] = *l.range;
        }
        if constexpr (requires { l.direction; }) j["direction"] = vec(l.direction);
        if constexpr (requires { l.outerCone; }) {
          j["outer"] = l.outerCone;
          j["inner"] = std::min(l.innerCone, l.outerCone);
          j["exponent"] = l.exponent;
        }
      },
      light.kind);
  const int type = light.type();
  j["type"] = type == LIGHT_POINT ? "point" : type == LIGHT_SPOT ? "spot" : "directional";
  if (!light.name.empty()) j["name"] = light.name;
  if (light.castShadows) j["castShadows"] = true;
  return j;
}

json cameraJson(const Camera& camera) {
  const glm::vec3 eye(camera.world[3]), forward = -glm::normalize(glm::vec3(camera.world[2]));
  json j{{"position", vec(eye)},
         {"target", vec(eye + forward)},
         {"yfov", camera.yfov},
         {"znear", std::max(camera.znear, 1e-6f)}};
  if (camera.zfar) j["zfar"] = *camera.zfar;
  return j;
}

}  // namespace

std::optional<json> sourceJson(const Scene& scene) {
  if (!isSceneFile(scene.source)) return std::nullopt;
  return parseStrictJson(readInputFile(scene.source, limits::kSceneFileBytes));
}

json savedScene(const Scene& scene, const std::optional<json>& source, const Camera& camera,
                float time, float lightScale, const fs::path& folder) {
  json out = json::object();
  if (source) {
    out = *source;
    if (out.contains("objects")) {
      json objects = out["objects"];
      for (auto& o : objects)
        if (o.contains("gltf")) o["lights"] = false;
      out["objects"] = objects;
    }
  } else {
    const fs::path file =
        fs::weakly_canonical(scene.source).lexically_relative(fs::weakly_canonical(folder));
    out["objects"] = json::array({{{"gltf", file.generic_string()}, {"lights", false}}});
    if (scene.ambient) out["ambient"] = vec(*scene.ambient);  // the glTF's extras.illum.ambient
  }
  json lights = json::array();
  const std::size_t fixed = scene.generators.empty() ? scene.lights.size() : scene.fixedLights;
  for (std::size_t i = 0; i < fixed && i < scene.lights.size(); ++i) {
    const Light& l = scene.lights[i];
    const auto* d = std::get_if<DirectionalLight>(&l.kind);
    if (static_cast<int>(i) == scene.animation.sunLight || (d && d->fixedToCamera)) continue;
    lights.push_back(lightJson(l));
  }
  if (source) {  // the generators, in the order scene.generators has them
    std::size_t generator = 0;
    for (json l : source->value("lights", json::array()))
      if (l.contains("generate") && generator < scene.generators.size())
        l["count"] = scene.generators[generator++].scaledCount(lightScale), lights.push_back(l);
  }
  out["lights"] = lights;
  out["camera"] = cameraJson(camera);
  out["time"] = time;
  return out;
}

fs::path saveScene(const Scene& scene, const std::optional<json>& source, const Camera& camera,
                   float time, float lightScale, const fs::path& workingFolder,
                   const LoadBack& load) {
  const fs::path target = fs::weakly_canonical(scene.source);  // where its relative paths start
  const fs::path folder = source ? target.parent_path() : fs::absolute(workingFolder);
  std::string stem = target.filename().string();
  for (const char* ext : {".scene.json", ".json", ".gltf", ".glb"})
    if (stem.size() > std::strlen(ext) && stem.ends_with(ext)) {
      stem.resize(stem.size() - std::strlen(ext));
      break;
    }
  fs::path file;
  std::error_code ec;
  for (int n = 0;; ++n) {
    file = folder / fmt::format("{}.view-{:03d}.scene.json", stem, n);
    if (!fs::exists(fs::symlink_status(file, ec))) break;
    if (n >= 999) throw Error(file.string() + ": a thousand saved scenes already; remove some");
  }
  OutputFiles out(scene.inputs);
  if (camera.ymag)
    log::warn("{}: the orthographic camera is saved as a perspective one", file.string());
  const fs::path temp =
      out.write(file, savedScene(scene, source, camera, time, lightScale, folder).dump(2) + "\n");
  try {
    load(temp);
  } catch (const Error& e) {
    std::string why = e.what();  // about the temporary file, which goes: named as the target
    for (auto at = why.find(temp.string()); at != std::string::npos; at = why.find(temp.string()))
      why.replace(at, temp.string().size(), file.string());
    throw Error("not saved: " + file.string() + " would not load back (" + why + ")");
  }
  out.commit();
  return file;
}

}  // namespace illum::viewer
