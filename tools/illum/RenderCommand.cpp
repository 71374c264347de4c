#include "Commands.hpp"
#include "RenderOptions.hpp"
#include "Usage.hpp"
#include "context/Context.hpp"
#include "render/Renderer.hpp"
#include "util/Errors.hpp"
#include "util/Log.hpp"
#include "util/OutputFiles.hpp"
#include "util/Paths.hpp"

#include <fmt/format.h>
#include <chrono>
#include <filesystem>

namespace illum::cli {

namespace {

// OUT.png for one frame; OUT_0000.png, OUT_0001.png, ... for a sequence.
std::filesystem::path frameFile(const std::filesystem::path& output, int frame, int frames) {
  if (frames == 1) return output;
  return output.parent_path() /
         fmt::format("{}_{:04d}{}", output.stem().string(), frame, output.extension().string());
}

}  // namespace

int renderCommand(const std::vector<std::string>& args) {
  const Arguments a = parseArguments(args, commandHelp("render"));
  if (a.flag("--verbose")) log::setLevel(log::Level::Debug);
  if (a.positional().size() != 1) throw UsageError("render takes one SCENE");
  const auto out = a.value("-o");
  if (!out) throw UsageError("render needs -o OUT.png or -o OUT.exr");
  const std::filesystem::path output(*out);
  const bool exr = extensionOf(output) == ".exr";
  if (!exr && extensionOf(output) != ".png")
    throw UsageError("-o must name a .png or .exr file, not '" + *out + "'");
  RenderSettings settings = frameSettings(a);
  if (exr && settings.gbufferView())
    throw UsageError("--view " + std::string(toString(settings.view)) +
                     " is not radiance: write it to a .png");
  const auto time = a.number("--time", -kLargestTime, kLargestTime);
  const int count = a.whole("--frames", 1, 100000).value_or(1);
  const float fps = a.number("--fps", 1e-3, 1e4).value_or(24.0f);
  if (a.value("--fps") && !a.value("--frames"))
    throw UsageError("--fps goes with --frames N (one frame has no rate)");
  const auto backend = Context::parseBackend(a.value("--context").value_or("osmesa"));
  std::vector<std::filesystem::path> files;
  for (int f = 0; f < count; ++f) files.push_back(frameFile(output, f, count));
  OutputFiles outputs;
  for (const auto& file : files) outputs.plan(file);  // before the work, which may be long

  Scene scene = loadScene(a);
  applySceneDefaults(settings, scene, a);
  if (scene.lights.empty())
    log::warn(
        "{}: the scene has no lights (--no-default-light); only emissive and ambient light it",
        scene.source);
  outputs.protect(scene.inputs);
  const auto context = Context::create(backend);
  const float start = time.value_or(scene.time);  // a sequence starts at the scene file's time
  animate(scene, start);  // framed (where the scene has no camera) on the first frame's pose
  Renderer renderer(scene, settings);
  for (int f = 0; f < count; ++f) {
    animate(scene, start + static_cast<float>(f) / fps);
    if (scene.camera) renderer.setCamera(*scene.camera);  // a glTF camera on an animated node
    const auto start = std::chrono::steady_clock::now();
    renderer.render();
    glFinish();
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    outputs.write(files[f], exr ? encodeExr(renderer.readHdr()) : encodePng(renderer.readLdr()));
    if (f == 0)
      log::info(
          "{}: {}x{} {} {}, first frame {:.1f} ms with shader compilation, {:.1f} MiB of frame resources -> {}",
          scene.source, settings.width, settings.height, toString(settings.path),
          toString(settings.view), ms,
          static_cast<double>(renderer.resources().bytes()) / (1 << 20), files[f].string());
  }
  outputs.commit();
  if (count > 1)
    log::info("wrote {} frames, {} to {}", count, files.front().string(), files.back().string());
  return 0;
}

}  // namespace illum::cli
