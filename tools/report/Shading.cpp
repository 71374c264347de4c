// Exercises 1 to 4: Gouraud, Phong shading, Blinn-Phong, toon; and glTF's BRDF beside them.
#include "Sections.hpp"

#include "bench/Bench.hpp"
#include "image/ImageMetrics.hpp"
#include "render/Renderer.hpp"
#include "scene/GltfLoader.hpp"

#include <fmt/format.h>
#include <algorithm>

namespace illum::report {

namespace {

// A model with a light of its own (the Duck has none): above and right of its camera, lighting the
// side the camera sees; in the course's Phong, whose evaluation per vertex and per pixel these
// sections compare (the file names no model, so it would be pbr).
Scene litModel(const std::filesystem::path& model) {
  Scene scene = loadGltf(model);
  for (Material& m : scene.materials) m.model = ShadingModel::Phong;
  const Bounds b = scene.bounds();
  const Camera camera = scene.camera ? *scene.camera : Camera::framing(b, 1.0f);
  const glm::vec3 eye(camera.world[3]);
  const float d = glm::length(b.center() - eye);
  scene.lights.push_back(pointLight(
      glm::vec3(camera.world * glm::vec4(0.4f * d, 0.5f * d, 0.0f, 1.0f)), 1.5f * d * d));
  return scene;
}

// The lighting passes' time (those that read the lights) per pixel-light pair, median of `frames`:
// what a shading model costs where it is evaluated, without the G-buffer and the tone map.
double lightingNsPerPair(const Scene& scene, const RenderSettings& settings, int frames) {
  Renderer r(scene, settings);
  r.setPassTiming(Renderer::PassClock::Finish);
  r.render();  // compiles the shaders
  std::vector<double> ms;
  for (int f = 0; f < frames; ++f) {
    r.render();
    double lighting = 0.0;
    for (std::size_t i = 0; i < r.passTimes().size(); ++i)
      if (r.plan().steps()[i].io.uses(resource::kLights)) lighting += r.passTimes()[i].ms;
    ms.push_back(lighting);
  }
  std::sort(ms.begin(), ms.end());
  const auto pairs = bench::countPairs(scene, settings, r.lighting());
  return ms[ms.size() / 2] * 1e6 / pairs->shaded;
}

}  // namespace

void gouraudTermByTerm(Gallery& g) {
  const Scene s = sphere(24, plastic(32.0f));
  g.text
      << "## 1. Gouraud shading, term by term\n\n"
      << "The Phong model evaluated in the vertex shader (`shaders/gouraud.vert`) for every light, the colour "
         "interpolated across each triangle. A 24-ring sphere, one point light:\n\n";
  std::vector<std::pair<std::string, std::string>> row;
  for (const auto& [name, view] : {std::pair{"ambient", View::Ambient},
                                   {"diffuse", View::Diffuse},
                                   {"specular", View::Specular}})
    row.push_back({name + std::string(" alone"), g.shot(std::string("gouraud_") + toString(view), s,
                                                        frame(RenderPath::Gouraud, view))
                                                     .link});
  Scene matte = s;
  matte.materials[0].ks = glm::vec3(0.0f);
  row.push_back({"ambient + diffuse",
                 g.shot("gouraud_ambient_diffuse", matte, frame(RenderPath::Gouraud)).link});
  row.push_back({"+ specular", g.shot("gouraud_final", s, frame(RenderPath::Gouraud)).link});
  g.images(row);
  g.text
      << "**Which space?** Everything is in view (camera) space: positions by the model-view matrix, normals by "
         "the normal matrix `transpose(inverse(mat3(modelView)))`, lights by the view matrix once per frame on "
         "the CPU (`LightList`). The eye is then at the origin, so `e = normalize(-p)` costs nothing, one matrix "
         "per vertex serves lighting and projection, and view-space positions stay small and precise wherever "
         "the scene sits in the world. World space works too, but needs the eye position, and precision is lost "
         "far from the origin.\n\n";
}

void phongAgainstGouraud(Gallery& g, const std::filesystem::path& model) {
  constexpr int kFrames = 15;
  g.text
      << "## 2. Phong shading against Gouraud\n\n"
      << "Per-pixel Phong shading (`--path forward`) against Gouraud (`--path gouraud`) on a low-poly (8 rings) "
         "and a high-poly (64 rings) sphere and a real model. The difference image is |Gouraud - Phong| x 4.\n\n";
  std::string table =
      "| object | triangles | PSNR (8-bit) | max error (8-bit levels) | mean error | Gouraud ms | Phong ms |\n"
      "|---|---:|---:|---:|---:|---:|---:|\n";
  std::vector<double> ratios;  // Gouraud's time over Phong's, per object
  auto compareOn = [&](const std::string& name, const Scene& s) {
    const auto gouraud = g.shot(name + "_gouraud", s, frame(RenderPath::Gouraud));
    const auto phong = g.shot(name + "_phong", s, frame(RenderPath::Forward));
    const auto flat = g.shot(name + "_flat", s, frame(RenderPath::GouraudFlat));
    g.images({{name + ": Gouraud", gouraud.link},
              {"Phong shading", phong.link},
              {"difference x4", g.difference(name + "_difference", gouraud.ldr, phong.ldr, 4)},
              {"Gouraud flat", flat.link}});
    const ErrorStats e = compareImages(gouraud.ldr, phong.ldr);
    RenderSettings timing = frame(RenderPath::Gouraud);
    timing.width = timing.height = 512;
    const double msGouraud = Gallery::medianMs(s, timing, kFrames);
    timing.path = RenderPath::Forward;
    const double msPhong = Gallery::medianMs(s, timing, kFrames);
    ratios.push_back(msGouraud / msPhong);
    table += fmt::format("| {} | {} | {:.1f} dB | {:.0f} | {:.2f} | {:.1f} | {:.1f} |\n", name,
                         s.triangleCount(), e.psnr, e.maxAbs, e.meanAbs, msGouraud, msPhong);
  };
  compareOn("low-poly sphere", sphere(8, plastic(32.0f)));
  compareOn("high-poly sphere", sphere(64, plastic(32.0f)));
  compareOn("duck", litModel(model));
  const auto faster = std::count_if(ratios.begin(), ratios.end(), [](double r) { return r < 1.0; });
  std::string each;
  for (const double r : ratios) each += fmt::format("{}{:.2f}x", each.empty() ? "" : ", ", r);
  g.text
      << table
      << fmt::format(
             "\n(Times: the median of {} frames at 512x512 on this run's renderer; one light.) In this "
             "run Gouraud was faster than Phong on {} of the {} objects (its time over Phong's: {}). "
             "Frames of a few milliseconds differ by little and from run to run, so this is what this "
             "run measured, not a ranking.\n\n",
             kFrames, faster, ratios.size(), each)
      << "**What changes.** Gouraud computes the highlight only at the vertices. On the low-poly sphere the "
         "highlight falls between vertices: it is smeared into the triangle's shape or lost, and the silhouette "
         "of the lighting follows the mesh edges (Mach bands). Phong shading interpolates the normal and "
         "evaluates the model per pixel, so the highlight is round and in the right place whatever the "
         "tessellation; the error of Gouraud falls as the mesh gets finer (the test suite asserts it). Gouraud "
         "is cheaper only while vertices are fewer than pixels.\n\n"
      << "**Why `flat` looks faceted.** With the `flat` qualifier the colour is not interpolated: every "
         "fragment of a triangle takes the value computed at its provoking vertex (the last one in OpenGL), so "
         "each triangle is one colour and the mesh's facets show.\n\n";
}

void blinnPhongAgainstPhong(Gallery& g) {
  g.text
      << "## 3. Blinn-Phong against Phong\n\n"
      << "The specular term alone (`--view specular`, per pixel) on the 64-ring sphere. The highlight size is "
         "the number of pixels above half the peak.\n\n";
  auto specular = [&](ShadingModel model, float s) {
    RenderSettings settings = frame(RenderPath::Forward, View::Specular);
    settings.model = model;
    const std::string name = fmt::format("{}_{}", toString(model), static_cast<int>(s));
    return std::pair{g.shot("specular_" + name, sphere(64, plastic(s)), settings),
                     fmt::format("{} s={}", toString(model), s)};
  };
  const float s = 32.0f;
  const auto phong = specular(ShadingModel::Phong, s);
  const auto b1 = specular(ShadingModel::BlinnPhong, s),
             b2 = specular(ShadingModel::BlinnPhong, 2 * s),
             b4 = specular(ShadingModel::BlinnPhong, 4 * s);
  g.images({{phong.second, phong.first.link},
            {b1.second, b1.first.link},
            {b2.second, b2.first.link},
            {b4.second, b4.first.link}});
  const double a = static_cast<double>(areaAbove(phong.first.hdr, 0.5));
  g.text << "| model | highlight area (pixels) | relative to Phong |\n|---|---:|---:|\n";
  for (const auto* shot : {&phong, &b1, &b2, &b4}) {
    const double area = static_cast<double>(areaAbove(shot->first.hdr, 0.5));
    g.text << fmt::format("| {} | {:.0f} | {:.2f} |\n", shot->second, area, area / a);
  }
  g.text
      << "\n**What it says.** At the same exponent Blinn-Phong's highlight is much broader: the angle between n "
         "and h is about half the angle between r and e, and cos(x/2)^(4s) ~ cos(x)^s for small x, so the "
         "exponent must grow about 4x to match Phong (2x is still too broad). **Its advantages:** h needs no "
         "reflect(); with a directional light and a distant viewer h is constant over the surface; and n·h stays "
         "meaningful where r·e goes negative, so highlights at grazing angles are not cut off.\n\n";
}

void pbrAgainstPhong(Gallery& g) {
  constexpr int kFrames = 9, kLights = 32;
  g.text
      << "## 3b. Phong, Blinn-Phong and glTF's BRDF\n\n"
      << "The same red plastic sphere under the course's two models (`ks` 0.6, `s` 32) and under `pbr`, "
         "glTF's metallic-roughness BRDF (metallic 0, roughness 0.3), which draws every material that names "
         "no model ([lighting.md](lighting.md#the-local-model)). One light, per pixel.\n\n";
  const Scene one = sphere(64, plastic(32.0f));
  const ShadingModel models[] = {ShadingModel::Phong, ShadingModel::BlinnPhong, ShadingModel::Pbr};
  std::vector<std::pair<std::string, std::string>> shots;
  for (const ShadingModel model : models) {
    RenderSettings settings = frame(RenderPath::Forward);
    settings.model = model;
    shots.push_back(
        {toString(model), g.shot(std::string("model_") + toString(model), one, settings).link});
  }
  g.images(shots);
  // Lights over the whole image, every one at every pixel: the fullscreen loop shades pixels x
  // lights pairs, the same for each model.
  Scene many = one;
  many.lights.clear();
  for (int i = 0; i < kLights; ++i) {
    const float a = 6.2831853f * static_cast<float>(i) / kLights;
    many.lights.push_back(pointLight({3.0f * std::cos(a), 1.5f, -4.2f + 3.0f * std::sin(a)}, 2.0f));
  }
  RenderSettings timing = frame(RenderPath::Deferred);
  timing.width = timing.height = 512;
  timing.lighting = Lighting::Fullscreen;
  std::vector<double> ns;
  for (const ShadingModel model : models) {
    timing.model = model;
    ns.push_back(lightingNsPerPair(many, timing, kFrames));
  }
  g.text << "| model | lighting pass, ns per pixel-light pair | relative to Blinn-Phong |\n"
            "|---|---:|---:|\n";
  for (std::size_t i = 0; i < ns.size(); ++i)
    g.text << fmt::format("| {} | {:.2f} | {:.2f}x |\n", toString(models[i]), ns[i], ns[i] / ns[1]);
  g.text << fmt::format(
      "\n(The deferred fullscreen lighting pass alone, {} point lights at 512x512, each at every "
      "pixel; the median of {} frames on this run's renderer.) pbr's highlight is a GGX lobe, with "
      "broader tails than a cosine power and a Fresnel rise toward grazing angles, and its diffuse is "
      "about 1/pi of Phong's for the same light, as its normalisation asks. Its two square roots "
      "and a fifth power cost about what Blinn-Phong's pow() does: the table is this run's "
      "measure of the difference.\n\n",
      kLights, kFrames);
}

void toonShading(Gallery& g, const std::filesystem::path& model) {
  g.text
      << "## 4. Toon shading\n\n"
      << "`max(n·l, 0)` quantised into 4 bands (`ceil(k·B)/B`); the bonus specular is a step where Blinn's "
         "`max(n·h, 0)^s` reaches 0.5.\n\n";
  RenderSettings bands = frame(RenderPath::Forward);
  bands.model = ShadingModel::Toon;
  bands.toonSpecular = false;
  RenderSettings withSpecular = bands;
  withSpecular.toonSpecular = true;
  const Scene s = sphere(64, plastic(48.0f)), duck = litModel(model);
  g.images({{"bands only", g.shot("toon_bands", s, bands).link},
            {"bands + specular step", g.shot("toon_specular", s, withSpecular).link},
            {"duck, bands only", g.shot("toon_duck_bands", duck, bands).link},
            {"duck, with specular", g.shot("toon_duck_specular", duck, withSpecular).link}});
}

}  // namespace illum::report
