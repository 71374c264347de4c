#include "Commands.hpp"
#include "RenderOptions.hpp"
#include "scene/SceneFile.hpp"
#include "util/Errors.hpp"
#include "util/Log.hpp"
#include "viewer/Viewer.hpp"

namespace illum::cli {

int viewCommand(const std::vector<std::string>& args) {
  std::vector<std::string> valued = kFrameOptions;
  valued.insert(valued.end(), {"--frames", "--screenshot"});
  const Arguments a(args, valued, kFrameFlags);
  if (a.flag("--verbose")) log::setLevel(log::Level::Debug);
  if (a.positional().size() != 1) throw UsageError("view takes one SCENE");
  if (a.value("--context")) throw UsageError("view always uses a window (GLFW); --context is for render");
  RenderSettings settings = frameSettings(a);
  viewer::ViewOptions options;
  options.time = a.number("--time").value_or(0.0f);
  if (auto frames = a.number("--frames")) {
    if (*frames < 1 || *frames > 1e6 || *frames != static_cast<float>(static_cast<int>(*frames)))
      throw UsageError("--frames must be a whole number from 1");
    options.frames = static_cast<int>(*frames);
  }
  if (auto shot = a.value("--screenshot")) {
    if (!options.frames) throw UsageError("--screenshot goes with --frames N (F12 takes screenshots interactively)");
    options.screenshot = *shot;
  }
  Scene scene = loadScene(a.positional()[0]);
  applySceneDefaults(settings, scene, a);
  viewer::run(scene, settings, options);
  return 0;
}

}  // namespace illum::cli
