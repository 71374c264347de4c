#include "Commands.hpp"
#include "Usage.hpp"
#include "context/Context.hpp"
#include "report/Gallery.hpp"
#include "report/Sections.hpp"
#include "util/Errors.hpp"
#include "util/Log.hpp"

#include <cstdio>

namespace illum::cli {

int reportCommand(const std::vector<std::string>& args) {
  const Arguments a = parseArguments(args, commandHelp("report"));
  if (a.positional().size() != 1 || a.positional()[0].empty())
    throw UsageError("report takes one OUT_DIR");
  const std::filesystem::path samples = a.value("--samples").value_or("samples");
  const auto model = samples / "models/Duck/glTF/Duck.gltf", sun = samples / "sun.scene.json";
  for (const auto& file : {model, sun})
    if (!std::filesystem::is_regular_file(file))
      throw Error("the report needs '" + file.string() +
                  "' (run it from the repository root, or pass --samples DIR)");
  const auto context =
      Context::create(Context::parseBackend(a.value("--context").value_or("osmesa")));

  report::Gallery g(a.positional()[0]);
  g.text
      << "# The illumination report\n\n"
      << "Every image and number below was produced by one run of `illum report` (on "
      << context->renderer()
      << "), answering the exercises of the local-illumination course illum grew from. Regenerate it with "
         "`tools/make-report.sh`.\n\n";
  report::gouraudTermByTerm(g);
  report::phongAgainstGouraud(g, model);
  report::blinnPhongAgainstPhong(g);
  report::pbrAgainstPhong(g);
  report::toonShading(g, model);
  report::lightTypes(g);
  report::manyLightsAndSun(g, sun);
  report::normalMatrix(g);
  g.save();
  log::info("wrote {}/report.md and {} images", a.positional()[0], g.written().size());
  return 0;
}

}  // namespace illum::cli
