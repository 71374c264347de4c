// illum: a deferred-shading mini engine. `illum render`, `illum info`; `illum --help` for the
// reference.
#include "Commands.hpp"
#include "util/Errors.hpp"
#include "util/Log.hpp"

#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <vector>

namespace {

constexpr const char* kUsage = R"(usage:
  illum render SCENE -o OUT.png|OUT.exr [--size WxH] [--path deferred|forward|gouraud|gouraud-flat]
               [--model material|phong|blinn-phong|toon]
               [--view final|albedo|normal|depth|position|material|ambient|diffuse|specular|shadows|shadow-maps|light-count]
               [--exposure E] [--tonemap clamp|reinhard|aces] [--ambient R,G,B] [--cutoff T]
               [--lighting auto|volumes|fullscreen|tiled|clustered] [--hdr rgba16f|rgba32f|r11g11b10f]
               [--normals rgba8|oct16|rgba16f|rgba32f] [--positions rgba16f|rgba32f|depth24|depth32] [--full-gbuffer]
               [--no-toon-specular] [--shadows on|off] [--shadow-resolution N] [--shadow-pcf 1|3|5]
               [--shadow-cascades 1-4] [--shadow-split S] [--shadow-slope-bias B] [--shadow-constant-bias C]
               [--shadow-normal-offset T] [--context osmesa|egl] [--time T] [--frames N --fps F] [--verbose]
               [--unconfined] [--no-default-light]
  illum view SCENE [the frame options of render] [--time T] [--no-ui] [--input EVENTS] [--shaders DIR]
             [--frames N [--screenshot OUT.png|OUT.exr] [--screenshot-ui OUT.png]]
  illum info SCENE [the frame options of render] [--json]: the scene, and the frame graph with its bytes
  illum bench SCENE --json OUT.json [--md OUT.md] [--plot OUT.png] [--techniques T,T,...] [--lights N,N,...]
              [--sizes WxH,...] [--cutoffs C,C,...] [--hdrs F,F,...] [--normals E,E,...] [--positions E,E,...]
              [--layouts derived,full] [--shadow-resolutions N,...] [--shadow-pcfs K,...]
              [--shadow-cascades N,...] [--shadow-biases S:C:N,...] [--clock auto|finish|timer] [--frames N]
              [--warmup N] [--context osmesa|egl] [--unconfined] [--no-default-light]
  illum report OUT_DIR [--samples DIR] [--context osmesa|egl]
SCENE is a glTF 2.0 file (.gltf, .glb) or a scene file (.scene.json); the files it names are relative paths
(absolute ones in a scene file need --unconfined), never of /proc, /sys or /dev. Exit status: 0 success,
1 error, 2 usage error.
)";

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::fputs(kUsage, args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  try {
    if (command == "render") return illum::cli::renderCommand(args);
    if (command == "info") return illum::cli::infoCommand(args);
    if (command == "report") return illum::cli::reportCommand(args);
    if (command == "view") return illum::cli::viewCommand(args);
    if (command == "bench") return illum::cli::benchCommand(args);
    throw illum::UsageError("unknown command " + illum::excerpt(command));
  } catch (const illum::UsageError& e) {
    illum::log::error("{}", e.what());
    std::fputs("illum --help prints the usage\n", stderr);
    return 2;
  } catch (const std::bad_alloc&) {
    illum::log::error(
        "out of memory running '{}' (the scene or the --size is too large for this machine)",
        command);
    return 1;
  } catch (const std::exception& e) {
    illum::log::error("{}", e.what());
    return 1;
  }
}
