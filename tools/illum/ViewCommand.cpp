#include "Commands.hpp"
#include "RenderOptions.hpp"
#include "util/Errors.hpp"
#include "util/Log.hpp"
#include "util/OutputFiles.hpp"
#include "viewer/Viewer.hpp"

namespace illum::cli {

int viewCommand(const std::vector<std::string>& args) {
  std::vector<std::string> valued = kFrameOptions;
  valued.insert(valued.end(), {"--frames", "--screenshot"});
  const Arguments a(args, valued, kFrameFlags);
  if (a.flag("--verbose")) log::setLevel(log::Level::Debug);
  if (a.positional().size() != 1) throw UsageError("view takes one SCENE");
  if (a.value("--context"))
    throw UsageError("view always uses a window (GLFW); --context is for render");
  RenderSettings settings = frameSettings(a);
  viewer::ViewOptions options;
  options.time = a.number("--time", -kLargestTime, kLargestTime).value_or(0.0f);
  options.frames = a.whole("--frames", 1, 1000000).value_or(0);
  if (auto shot = a.value("--screenshot")) {
    if (!options.frames)
      throw UsageError("--screenshot goes with --frames N (F12 takes screenshots interactively)");
    const std::filesystem::path file(*shot);
    if (file.extension() != ".png" && file.extension() != ".exr")
      throw UsageError("--screenshot must name a .png or .exr file, not '" + *shot + "'");
    if (file.extension() == ".exr" && settings.gbufferView())
      throw UsageError("--view " + std::string(toString(settings.view)) +
                       " is not radiance: write it to a .png");
    options.screenshot = file;
  }
  OutputFiles planned;
  if (options.screenshot) planned.plan(*options.screenshot);  // before the window opens
  Scene scene = loadScene(a);
  applySceneDefaults(settings, scene, a);
  planned.protect(scene.inputs);
  viewer::run(scene, settings, options);
  return 0;
}

}  // namespace illum::cli
