#include "Commands.hpp"
#include "RenderOptions.hpp"
#include "context/Context.hpp"
#include "render/Renderer.hpp"
#include "scene/SceneFile.hpp"
#include "util/Errors.hpp"
#include "util/Log.hpp"

#include <chrono>
#include <filesystem>
#include <fmt/format.h>

namespace illum::cli {

namespace {

// OUT.png for one frame; OUT_0000.png, OUT_0001.png, ... for a sequence.
std::filesystem::path frameFile(const std::filesystem::path& output, int frame, int frames) {
  if (frames == 1) return output;
  return output.parent_path() / fmt::format("{}_{:04d}{}", output.stem().string(), frame, output.extension().string());
}

}  // namespace

int renderCommand(const std::vector<std::string>& args) {
  std::vector<std::string> valued = kFrameOptions;
  valued.insert(valued.end(), {"-o", "--frames", "--fps"});
  const Arguments a(args, valued, kFrameFlags);
  if (a.flag("--verbose")) log::setLevel(log::Level::Debug);
  if (a.positional().size() != 1) throw UsageError("render takes one SCENE");
  const auto out = a.value("-o");
  if (!out) throw UsageError("render needs -o OUT.png or -o OUT.exr");
  const std::filesystem::path output(*out);
  const bool exr = output.extension() == ".exr";
  if (!exr && output.extension() != ".png") throw UsageError("-o must name a .png or .exr file, not '" + *out + "'");
  RenderSettings settings = frameSettings(a);
  if (exr && settings.gbufferView())
    throw UsageError("--view " + std::string(toString(settings.view)) + " is not radiance: write it to a .png");
  const float time = a.number("--time").value_or(0.0f);
  const float frames = a.number("--frames").value_or(1.0f), fps = a.number("--fps").value_or(24.0f);
  if (frames < 1.0f || frames > 100000.0f || frames != static_cast<float>(static_cast<int>(frames)))
    throw UsageError("--frames must be a whole number from 1 to 100000");
  if (!(fps > 0.0f)) throw UsageError("--fps must be > 0");
  const auto backend = Context::parseBackend(a.value("--context").value_or("osmesa"));

  Scene scene = loadScene(a.positional()[0]);
  applySceneDefaults(settings, scene, a);
  if (scene.lights.empty()) log::warn("{}: the scene has no lights; only emissive and ambient light it", scene.source);
  const auto context = Context::create(backend);
  Renderer renderer(scene, settings);
  const int count = static_cast<int>(frames);
  for (int f = 0; f < count; ++f) {
    if (a.value("--time") || count > 1) animate(scene, time + static_cast<float>(f) / fps);
    const auto start = std::chrono::steady_clock::now();
    renderer.render();
    glFinish();
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const auto file = frameFile(output, f, count);
    exr ? writeExr(renderer.readHdr(), file) : writePng(renderer.readLdr(), file);
    if (f == 0)
      log::info("{}: {}x{} {} {}, first frame {:.1f} ms with shader compilation, {:.1f} MiB of render targets -> {}",
                scene.source, settings.width, settings.height, toString(settings.path), toString(settings.view), ms,
                static_cast<double>(renderer.targets().bytes()) / (1 << 20), file.string());
  }
  if (count > 1) log::info("wrote {} frames, {} to {}", count, frameFile(output, 0, count).string(), frameFile(output, count - 1, count).string());
  return 0;
}

}  // namespace illum::cli
