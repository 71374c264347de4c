#include "Bench.hpp"

#include <fmt/format.h>
#include <algorithm>

// The bench's Markdown: a run's results as the tables docs/benchmarks.md shows.
namespace illum::bench {

std::string shadowKnobs(const nlohmann::json& s) {
  if (s.is_string()) return "off";
  return fmt::format("{}, {}x{}, {}, {:g}/{:g}, {:g}", s["resolution"].get<int>(),
                     s["pcf"].get<int>(), s["pcf"].get<int>(), s["cascades"].get<int>(),
                     s["slope_bias"].get<double>(), s["constant_bias"].get<double>(),
                     s["normal_offset"].get<double>());
}

namespace {

// How an entry samples its pixels and textures: "1x1", "4x4 + fxaa", "1x1, anisotropy 16".
std::string sampling(const nlohmann::json& r) {
  const int k = r["supersample"].get<int>(), anisotropy = r["anisotropy"].get<int>();
  std::string out = fmt::format("{}x{}", k, k);
  if (r["edge_filter"] != "none") out += " + " + r["edge_filter"].get<std::string>();
  if (anisotropy > 1) out += fmt::format(", anisotropy {}", anisotropy);
  return out;
}

}  // namespace

std::string markdown(const nlohmann::json& run) {
  std::string md = fmt::format(
      "{} on {}, {}, median of {} frames over {} interleaved rounds\n\n",
      run["scene"].get<std::string>(), run["machine_summary"].get<std::string>(),
      run["clock"].get<std::string>(), run["frames"].get<int>(), run["rounds"].get<int>());
  md +=
      "| technique | size | lights | cutoff | HDR | normals | positions | layout | sampling | G-buffer B/px | median ms | min-max ms | rounds' spread | pixel-light pairs | pairs empty | ns/pair (frame) | ns/pair (lighting pass) | PSNR (8-bit) | 8-bit px > 1/255 |\n"
      "|---|---|---:|---:|---|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& r : run["results"]) {
    const auto& e = r["error"];
    const auto nsPerPair = [&](const char* key) {
      return r.contains(key) ? fmt::format("{:.1f}", r[key].get<double>()) : std::string("-");
    };
    std::string technique = r["technique"].get<std::string>();
    if (technique == "default") technique += " (" + r["lighting"].get<std::string>() + ")";
    md += fmt::format(
        "| {} | {}x{} | {} | {:.6g} | {} | {} | {} | {} | {} | {} | {:.1f} | {:.1f}-{:.1f} | {:.0f}% | {} | {} | {} | {} | {} | {:.4f}% |\n",
        technique, r["width"].get<int>(), r["height"].get<int>(), r["lights"].get<int>(),
        r["cutoff"].get<double>(), r["hdr"].get<std::string>(), r["normals"].get<std::string>(),
        r["positions"].get<std::string>(), r["layout"].get<std::string>(), sampling(r),
        r["gbuffer_bytes_per_pixel"].get<int>(), r["frame_ms"]["median"].get<double>(),
        r["frame_ms"]["min"].get<double>(), r["frame_ms"]["max"].get<double>(),
        100.0 * r["frame_ms"]["spread"].get<double>(),
        r["pixel_light_pairs"].is_null()
            ? "-"
            : fmt::format("{:.0f}", r["pixel_light_pairs"].get<double>()),
        r.contains("empty_pair_fraction")
            ? fmt::format("{:.1f}%", 100.0 * r["empty_pair_fraction"].get<double>())
            : std::string("-"),
        nsPerPair("ns_per_pair"),
        r.contains("lighting_over_floor")
            ? fmt::format("{:.1f} ({:.1f}x the floor)", r["lighting_ns_per_pair"].get<double>(),
                          r["lighting_over_floor"].get<double>())
            : nsPerPair("lighting_ns_per_pair"),
        e["ldr"]["psnr_db"].is_string()
            ? "inf"
            : fmt::format("{:.1f} dB", e["ldr"]["psnr_db"].get<double>()),
        100.0 * e["ldr_fraction_over_1"].get<double>());
  }
  if (std::none_of(run["results"].begin(), run["results"].end(),
                   [](const auto& r) { return r.contains("shadow_error"); }))
    return md;
  md +=
      "\n| technique | size | shadows: resolution, PCF, cascades, slope/constant bias, normal offset | median ms | ShadowPass ms | lighting ms | map MiB | V wrong (\\|V - V_exact\\| > 0.5) | PSNR vs exact V |\n"
      "|---|---|---|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& r : run["results"]) {
    const std::string knobs = shadowKnobs(r["shadows"]);
    const auto& e = r["shadow_error"];
    md += fmt::format(
        "| {} | {}x{} | {} | {:.1f} | {:.1f} | {:.1f} | {:.1f} | {:.2f}% | {} |\n",
        r["technique"].get<std::string>(), r["width"].get<int>(), r["height"].get<int>(), knobs,
        r["frame_ms"]["median"].get<double>(), r["shadow_pass_ms"].get<double>(),
        r["lighting_ms"].get<double>(), r["shadow_bytes"].get<double>() / (1 << 20),
        100.0 * e["v_wrong_fraction"].get<double>(),
        e["psnr_db"].is_string() ? "inf" : fmt::format("{:.1f} dB", e["psnr_db"].get<double>()));
  }
  return md;
}

}  // namespace illum::bench
