#include "Commands.hpp"
#include "RenderOptions.hpp"
#include "Usage.hpp"
#include "gpu/ShaderSources.hpp"
#include "util/Errors.hpp"
#include "util/Log.hpp"
#include "util/OutputFiles.hpp"
#include "util/Paths.hpp"
#include "viewer/Viewer.hpp"

namespace illum::cli {

namespace {

std::filesystem::path screenshotFile(const std::string& option, const std::string& value,
                                     bool radiance, const RenderSettings& settings) {
  const std::filesystem::path file(value);
  const std::string extension = extensionOf(file);
  if (extension != ".png" && !(radiance && extension == ".exr"))
    throw UsageError(option + " must name a " + (radiance ? ".png or .exr" : ".png") +
                     " file, not " + excerpt(value));
  if (extension == ".exr" && settings.gbufferView())
    throw UsageError("--view " + std::string(toString(settings.view)) +
                     " is not radiance: write it to a .png");
  return file;
}

}  // namespace

int viewCommand(const std::vector<std::string>& args) {
  const Arguments a = parseArguments(args, commandHelp("view"));
  if (a.flag("--verbose")) log::setLevel(log::Level::Debug);
  if (a.positional().size() != 1) throw UsageError("view takes one SCENE");
  if (a.value("--context"))
    throw UsageError("view always uses a window (GLFW); --context is for render");
  RenderSettings settings = frameSettings(a);
  viewer::ViewOptions options;
  options.time = a.number("--time", -kLargestTime, kLargestTime);
  options.frames = a.whole("--frames", 1, 1000000).value_or(0);
  options.ui = !a.flag("--no-ui");
  if (auto shot = a.value("--screenshot"))
    options.screenshot = screenshotFile("--screenshot", *shot, true, settings);
  if (auto shot = a.value("--screenshot-ui"))
    options.screenshotUi = screenshotFile("--screenshot-ui", *shot, false, settings);
  if (auto input = a.value("--input")) {
    options.input = viewer::InputScript::load(*input);
    options.inputs.push_back(canonicalPath(*input));
  }
  OutputFiles planned(options.inputs);  // before the window opens
  options.outputs = &planned;
  for (const auto* shot : {&options.screenshot, &options.screenshotUi})
    if (*shot) {
      if (!options.frames)
        throw UsageError(
            "--screenshot and --screenshot-ui go with --frames N (F12 takes "
            "screenshots interactively)");
      planned.plan(**shot);
    }
  if (auto shaders = a.value("--shaders")) {
    std::error_code ec;  // a name too long for the system is not a folder either
    if (!std::filesystem::is_directory(*shaders, ec))
      throw UsageError("--shaders must name a folder of shader files, not '" + *shaders + "'");
    options.shaderFolder = *shaders;
    readShadersFrom(options.shaderFolder);
  } else if (std::filesystem::is_directory(ILLUM_SHADER_DIR)) {
    options.shaderFolder = ILLUM_SHADER_DIR;  // the sources the binary embeds, read once edited
  }
  Scene scene = loadScene(a);
  applySceneDefaults(settings, scene, a);
  planned.protect(scene.inputs);
  viewer::run(
      std::move(scene),
      [&](const std::filesystem::path& file, bool pixels) { return loadScene(a, file, pixels); },
      settings, options);
  return 0;
}

}  // namespace illum::cli
