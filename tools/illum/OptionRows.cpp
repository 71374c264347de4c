// What every option of every command means and defaults to (Usage.hpp): the rows themselves,
// apart from what makes the parser, --help and the docs' tables of them (Usage.cpp).
#include "Usage.hpp"

namespace illum::cli {

// The frame options in the synopsis's order: FrameOptions.cpp's rows (whose values are their
// choices) among the options the commands read themselves.
std::vector<OptionHelp> frameOptionRows() {
  return {
      {"--size", "WxH",
       "output size, 1x1 up to the context's largest texture (whole numbers, each side at most "
       "65536 before the context is asked)",
       "`1280x720`"},
      {"--path", "",
       "`deferred` (G-buffer + light volumes), `forward` (per-pixel, all lights in one loop), "
       "`gouraud` (the model per vertex, interpolated) or `gouraud-flat` (per vertex, the "
       "provoking vertex's colour over each triangle)",
       "a scene file's `path`, else `deferred`"},
      {"--model", "",
       "shading model for every material, overriding `extras.illum.model`; `material`: each "
       "material's own (over a scene file's `model`)",
       "a scene file's `model`, else per material, else `pbr` (glTF's BRDF, for a material that names none)"},
      {"--view", "",
       "`final`, a G-buffer channel (`albedo normal depth position material`), one lighting term "
       "alone (`ambient diffuse specular`), `shadows` (the first casting light's visibility, "
       "tinted by the shadow map each pixel uses: cascades red, green, blue, yellow from near to "
       "far), `shadow-maps` (every layer of the shadow maps side by side from the top left, its "
       "depth in grey: white at the light, black at the far plane; dark blue where no light "
       "casts) or `light-count`, a heat map of the lights shaded per pixel (its HDR image, "
       "`-o x.exr`, holds the pairs shaded in red and those the light reaches in green)",
       "`final`"},
      {"--exposure", "E|auto",
       "multiplies radiance before the tone map; in [0, 1e6]. `auto` measures it from the frame: "
       "the exposure that brings the log-average luminance of the lit pixels to --exposure-key "
       "(docs/lighting.md, \"Output\"); the viewer's adapts to a change over about a second",
       "`1`"},
      {"--exposure-key", "K",
       "with `--exposure auto`, the value the frame's log-average luminance is brought to (0.18 "
       "is middle grey); in [0.001, 10]",
       "`0.18`"},
      {"--tonemap", "",
       "`clamp`, `reinhard` (x/(1+x)), `aces` (Narkowicz's fit) or `pbr-neutral` (Khronos PBR "
       "Neutral: colours below 0.76 kept, brighter ones compressed toward white and desaturated)",
       "`clamp`"},
      {"--ambient", "R,G,B", "scene ambient La, counted once per pixel; each in [0, 1000]",
       "the scene's: a scene file's `ambient` (its sun's when it has one) or a glTF scene's "
       "`extras.illum.ambient`, else 0.03 grey"},
      {"--cutoff", "T",
       "where a light without a glTF `range` ends: range = sqrt(intensity·max(colour)/T). "
       "Smaller is more exact and slower; in (0, 1]",
       "`1/256`"},
      {"--lighting", "",
       "only with `--path deferred` (with another path it is refused, as are `--normals`, "
       "`--positions` and `--full-gbuffer`: they would do nothing): `volumes` (instanced light "
       "volumes), `fullscreen` (one pass, every light at every pixel), `tiled` (a compute pass "
       "culls each 16x16 tile's coarse light bin against the depth bounds of its four 8x8 "
       "sub-tiles, then shades each pixel once), `clustered` (lights binned per 32-pixel tile and "
       "view-depth slice without the G-buffer; each pixel shades its cluster's list) or `auto`: "
       "volumes below 128 point and spot lights, tiles from 128 (where tiles overtook volumes in "
       "[the benchmark](benchmarks.md); clustered was slower at every light count there). The "
       "crossovers are llvmpipe's; on another renderer `auto` says it uses them unmeasured",
       "`auto`"},
      {"--hdr", "",
       "the HDR accumulation target: `rgba16f`, `rgba32f`, `r11g11b10f` (half the bytes, 5-6 "
       "mantissa bits), or `auto`: `rgba32f` where light volumes add more than one light into it "
       "(each addition to a half float rounds: 16 lights cost 15 dB), else `rgba16f`",
       "`auto`"},
      {"--normals", "",
       "the G-buffer's normal encoding: `rgba8`, `oct16` (octahedral, 2 x 16 bits: as exact as "
       "`rgba32f` in 4 bytes), `rgba16f`, `rgba32f`",
       "`oct16`"},
      {"--positions", "",
       "the G-buffer's positions: `rgba16f`, `rgba32f`, or rebuilt from a `depth24` / `depth32` "
       "buffer",
       "`rgba32f`"},
      {"--full-gbuffer", "", "every G-buffer channel, even those no material of the scene reads",
       "the layout derived from the scene"},
      {"--no-toon-specular", "", "toon shading without its specular step", "with it"},
      {"--shadows", "",
       "shadows from the lights the scene makes cast (`extras.illum.castShadows` on a KHR light "
       "or its node, `\"castShadows\"` on a scene file's light or sun); `off`: none cast "
       "([lighting.md](lighting.md#shadows))",
       "`on`"},
      {"--shadow-resolution", "", "texels a side of every shadow map", "`1024`"},
      {"--shadow-pcf", "", "the shadow filter: K x K bilinear depth compares", "`1`"},
      {"--shadow-cascades", "", "cascades per directional light", "`4`"},
      {"--shadow-split", "S",
       "where cascades split the view's depth over the scene: 0 evenly, 1 logarithmically; in "
       "[0, 1]",
       "`0.75`"},
      {"--shadow-slope-bias", "B",
       "depth bias while the maps are drawn, `glPolygonOffset`'s factor; in [0, 64]", "`1.5`"},
      {"--shadow-constant-bias", "C",
       "depth bias while the maps are drawn, `glPolygonOffset`'s units; in [0, 1e4]", "`1`"},
      {"--shadow-normal-offset", "T",
       "the map lookup moves T map texels along the surface normal; in [0, 16]", "`1.5`"},
      {"--supersample", "",
       "anti-aliasing by K x K supersampling: each pixel is the mean of the linear radiance at the "
       "centres of its K x K sub-pixels, before exposure and the tone map, the exact reference of "
       "[lighting.md](lighting.md#output); the frame runs at K times the size (K^2 the time and "
       "memory), for the radiance views only",
       "`1`"},
      {"--edge-filter", "",
       "`none` or `fxaa`: a post-process anti-aliasing filter over the tone-mapped image, which "
       "blends each pixel on an edge it finds with its neighbour across the edge (FXAA, after "
       "Lottes): one pass over the output, where supersampling shades K^2 times; for the radiance "
       "views only (a G-buffer view is never filtered), and after --supersample where both are "
       "given",
       "`none`"},
      {"--anisotropy", "",
       "anisotropic filtering of the material textures, up to this many samples along a grazing "
       "view's long axis (within what the context offers: llvmpipe and GPUs, 16): sharp floors at "
       "grazing angles; 1 filters with the glTF sampler alone",
       "`1`"},
      {"--context", "osmesa|egl",
       "`osmesa` (CPU, Mesa llvmpipe) or `egl` (a GPU through the EGL device platform when there "
       "is one, else Mesa surfaceless); not for `view`, whose window is always a GLFW one",
       "`osmesa`"},
      {"--camera", "N",
       "draws from camera N of a glTF file (0 is the first, depth first over its scene, as "
       "`illum info` lists them); a number past the last is an error",
       "the file's first camera, else the scene framed"},
      {"--time", "T",
       "the scene's clock in seconds, in [-1e9, 1e9] like a scene file's `time`: where the sun "
       "and orbiting lights are, and the pose of the glTF animations",
       "the scene file's `time`, else 0"},
      {"--animation", "NAME|INDEX|all|none",
       "which glTF animations play at `--time` ([lighting.md](lighting.md#animation): each from "
       "t = 0, repeating over its own duration): one by its name or index, as `illum info` lists "
       "them, every one, or none (the nodes at rest, the skins and morph targets still applied)",
       "`all`"},
      {"--verbose", "", "debug messages in the log", "off"},
      {"--unconfined", "",
       "let a scene file name its glTF files by absolute paths (see [What illum reads and "
       "writes](#what-illum-reads-and-writes))",
       "relative paths only"},
      {"--no-default-light", "",
       "a scene with no light at all (no glTF light, no scene-file light, no generator, no sun) "
       "is otherwise lit by the default light: one white directional light of intensity 1 along "
       "the view-space direction normalize(1, -1, -2), from above left behind the viewer, fixed "
       "to the camera ([lighting.md](lighting.md)); the log names it. A scene file's "
       "`\"defaultLight\": false` does the same",
       "the default light where the scene has none"},
  };
}

namespace {
const OptionHelp kScene{"SCENE", "",
                        "a glTF 2.0 file (`.gltf`, `.glb`) or a scene file (`.scene.json`, see "
                        "[scene-files.md](scene-files.md))",
                        "", true};

}  // namespace

std::vector<CommandHelp> commandRows() {
  return {
      {"render",
       "renders a frame, or a sequence, to an image",
       CommandHelp::Frame::Owns,
       {kScene,
        {"-o", "OUT.png|OUT.exr",
         "the extension in any case (`.PNG` is `.png`). `.png`: 8-bit sRGB after exposure and "
         "tone map. `.exr`: linear radiance (half float), no exposure, no tone map; only for the "
         "views that are radiance (`final`, `ambient`, `diffuse`, `specular`)",
         "", true},
        {"--frames", "N",
         "an image sequence from `--time` (else the scene file's `time`) on: `OUT_0000.png` ... "
         "(a day in a few seconds); in [1, 100000]",
         "one frame"},
        {"--fps", "F", "the sequence's frames per second, only with `--frames`; in [0.001, 10000]",
         "`24`"}}},
      {"view",
       "opens the scene in a window, with the panel and the keys (see [The viewer](#the-viewer))",
       CommandHelp::Frame::Shares,
       {kScene,
        {"--frames", "N",
         "renders N frames at `--time`, then quits (for scripts and tests); in [1, 1000000]",
         "runs until closed"},
        {"--screenshot", "OUT.png|OUT.exr",
         "with `--frames`: saves the last frame, a `.png` without the panel, an `.exr` as linear "
         "radiance (as `render -o X.exr`)",
         "none"},
        {"--screenshot-ui", "OUT.png", "with `--frames`: saves the window as shown, panel and all",
         "none"},
        {"--input", "EVENTS",
         "plays synthetic input from a file, one event a line at a frame (docs/usage.md, "
         "The viewer, lists the events)",
         "none"},
        {"--shaders", "DIR", "reads the shaders from DIR and watches them",
         "the source tree's `shaders/`, watched, where it exists"},
        {"--no-ui", "", "starts without the panel (`F1` shows it)", "the panel shows"}}},
      {"info",
       "the scene, and the frame graph with its bytes",
       CommandHelp::Frame::Shares,
       {kScene, {"--json", "", "the same as JSON (the graph under `frame.graph`)", "text"}}},
      {"bench",
       "frame times and errors of every combination of its lists (see "
       "[benchmarks.md](benchmarks.md))",
       CommandHelp::Frame::None,
       {kScene,
        {"--json", "OUT.json", "the results (schema `illum-bench/1`)", "", true},
        {"--md", "OUT.md", "the same as a Markdown table", "none"},
        {"--plot", "OUT.png",
         "frame time against lights (against pixels for a resolution sweep: several `--sizes`, "
         "one light count), and error against time, drawn by `tools/plot_bench.py` (matplotlib)",
         "none"},
        {"--techniques", "T,...",
         "`forward`, `deferred-fullscreen`, `deferred-volumes`, `deferred-tiled`, "
         "`deferred-clustered`, `default` (what `render` does), `gouraud`, `reference`",
         "all of them"},
        {"--lights", "N,...",
         "light counts, 1 to 65536 each: a scene file's generators are scaled to make N lights, "
         "any other scene gets N seeded point lights",
         "the scene's own lights"},
        {"--sizes", "WxH,...",
         "frame sizes, 1 to 65536 a side (then the context's largest texture)", "`1280x720`"},
        {"--cutoffs", "C,...", "cutoffs in (0, 1], a number or `A/B`", "`1/256`"},
        {"--hdrs", "F,...", "HDR targets, as `--hdr` spells them", "`auto`"},
        {"--normals", "E,...", "normal encodings, as `--normals` spells them", "`oct16`"},
        {"--positions", "E,...", "position encodings, as `--positions` spells them", "`rgba32f`"},
        {"--layouts", "derived,full",
         "the derived G-buffer layout, the full one (`--full-gbuffer`), or both", "`derived`"},
        {"--srgb-decodes", "exact,gpu",
         "how sRGB textures decode: `exact` (the GPU's decode only where it measures within 1e-3 "
         "of the curve, else on the CPU into RGBA16F), `gpu` (the GPU's, whatever its error: half "
         "the texture memory), or both",
         "`exact`"},
        {"--supersamples", "K,...",
         "--supersample factors, 1 to 16 each (the reference technique stays at 1); where a sweep "
         "anti-aliases, the reference frame is supersampled at K = 8 (or the largest K given), so "
         "each configuration's error is what its anti-aliasing leaves",
         "`1`"},
        {"--edge-filters", "F,...",
         "edge filters, as `--edge-filter` spells them (`none,fxaa`: both), measured against "
         "K = 8 like --supersamples",
         "`none`"},
        {"--anisotropies", "N,...",
         "anisotropic filtering levels, as `--anisotropy` spells them; the reference frame "
         "filters at the largest",
         "`1`"},
        {"--shadow-resolutions", "N,...",
         "a sweep of shadow map sizes, after a frame without shadows (see "
         "[benchmarks.md](benchmarks.md#shadows))",
         "none"},
        {"--shadow-pcfs", "K,...", "a sweep of shadow filters, after a frame without shadows",
         "none"},
        {"--shadow-cascades", "N,...", "a sweep of cascade counts, after a frame without shadows",
         "none"},
        {"--shadow-biases", "S:C:N,...",
         "a sweep of slope bias, constant bias and normal offset together, after a frame without "
         "shadows",
         "none"},
        {"--clock", "auto|finish|timer",
         "how passes are timed: GL timer queries, or `glFinish` and a steady clock; `auto` picks "
         "timer queries on a GPU and the clock on llvmpipe",
         "`auto`"},
        {"--frames", "N", "timed frames, 1 to 10000", "`10`"},
        {"--rounds", "R",
         "the timed frames are split over R rounds (at most one a frame), each running every "
         "configuration in turn, one further on each round, so that a machine busy for a while "
         "slows them all alike; the rounds' medians, their spread and a warning past 10% are "
         "in the results; 1 to 100",
         "`3`"},
        {"--warmup", "N",
         "untimed frames before each configuration's frames in each round, 0 to "
         "1000",
         "`2`"},
        {"--context", "osmesa|egl", "as for `render`", "`osmesa`"},
        {"--unconfined", "", "as for `render`", "relative paths only"},
        {"--no-default-light", "", "as for `render`", "the default light"}}},
      {"report",
       "renders the illumination report",
       CommandHelp::Frame::None,
       {{"OUT_DIR", "", "writes `OUT_DIR/report.md` and `OUT_DIR/report/*.png`", "", true},
        {"--samples", "DIR", "where the Duck and the sun scene are", "`samples`"},
        {"--context", "osmesa|egl", "as for `render`", "`osmesa`"}}},
  };
}

}  // namespace illum::cli
