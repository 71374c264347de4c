#include "frame/FramePlan.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

namespace illum {

bool PassBuilder::uses(const std::string& name) const {
  const auto has = [&](const std::vector<std::string>& names) {
    return std::find(names.begin(), names.end(), name) != names.end();
  };
  return has(reads) || has(writes) ||
         std::any_of(creates.begin(), creates.end(),
                     [&](const auto& c) { return c.first == name; });
}

std::string formatName(GLenum format) {
  switch (format) {
    case GL_RGBA8: return "rgba8";
    case GL_RG16: return "rg16";
    case GL_RGBA16: return "rgba16";
    case GL_RGBA16F: return "rgba16f";
    case GL_RGBA32F: return "rgba32f";
    case GL_R11F_G11F_B10F: return "r11g11b10f";
    case GL_DEPTH_COMPONENT16: return "depth16";
    case GL_DEPTH_COMPONENT24: return "depth24";
    case GL_DEPTH_COMPONENT32F: return "depth32f";
    default: return "format 0x" + std::to_string(format);
  }
}

namespace {
[[noreturn]] void broken(const char* pass, const std::string& what) {
  throw std::logic_error(std::string("frame plan: ") + pass + " " + what);
}
}  // namespace

FramePlan::FramePlan(const std::vector<std::unique_ptr<Pass>>& passes, const FrameSetup& setup,
                     const std::vector<std::pair<std::string, ResourceDesc>>& imports,
                     const std::vector<std::string>& outputs) {
  std::vector<Step> all;
  std::set<std::string> made;
  for (const auto& [name, desc] : imports) made.insert(name);
  // Existence, in pass order: a pass's own creations count for its own reads (a depth it tests
  // against).
  for (const auto& pass : passes) {
    Step step{pass.get(), {}};
    pass->declare(setup, step.io);
    for (const auto& name : step.io.optionalReads)
      if (made.count(name)) step.io.reads.push_back(name);
    for (const auto& [name, desc] : step.io.creates)
      if (!made.insert(name).second)
        broken(pass->name(),
               "creates '" + name + "', which an earlier pass or import already made");
    for (const auto* names : {&step.io.reads, &step.io.writes})
      for (const auto& name : *names)
        if (!made.count(name))
          broken(pass->name(), "uses '" + name + "', which no earlier pass creates");
    all.push_back(std::move(step));
  }
  for (const auto& name : outputs)
    if (!made.count(name))
      throw std::logic_error("frame plan: no pass creates the output '" + name + "'");
  // An optional read that was not found earlier must not be made by this pass or a later one: a
  // pass-order mistake would silently drop it.
  for (std::size_t i = 0; i < all.size(); ++i)
    for (const auto& name : all[i].io.optionalReads)
      for (std::size_t j = i; j < all.size(); ++j)
        if (std::find(all[i].io.reads.begin(), all[i].io.reads.end(), name) ==
                all[i].io.reads.end() &&
            std::any_of(all[j].io.creates.begin(), all[j].io.creates.end(),
                        [&](const auto& c) { return c.first == name; }))
          broken(all[i].pass->name(), "reads '" + name + "' if present, but " +
                                          all[j].pass->name() + " creates it only later");

  // Culling, from the outputs back: a pass is kept when something still needed is written or
  // created by it; then what it reads, and the earlier state of what it changes, is needed in turn.
  std::set<std::string> needed(outputs.begin(), outputs.end());
  std::vector<bool> kept(all.size(), false);
  for (std::size_t i = all.size(); i-- > 0;) {
    const PassBuilder& io = all[i].io;
    const bool produces = std::any_of(io.writes.begin(), io.writes.end(),
                                      [&](const auto& n) { return needed.count(n); }) ||
                          std::any_of(io.creates.begin(), io.creates.end(),
                                      [&](const auto& c) { return needed.count(c.first); });
    if (!produces) continue;
    kept[i] = true;
    for (const auto& c : io.creates) needed.erase(c.first);
    needed.insert(io.reads.begin(), io.reads.end());
    needed.insert(io.writes.begin(), io.writes.end());
  }
  for (const auto& [name, desc] : imports)
    resources_.push_back({name, desc, "imported", {}, false});
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (!kept[i]) {
      dropped_.push_back(all[i].pass->name());
      continue;
    }
    for (const auto& [name, desc] : all[i].io.creates)
      resources_.push_back({name, desc, all[i].pass->name(), {}, false});
    steps_.push_back(std::move(all[i]));
  }
  for (auto& r : resources_) {
    r.output = std::find(outputs.begin(), outputs.end(), r.name) != outputs.end();
    for (const auto& step : steps_)
      if (std::find(step.io.reads.begin(), step.io.reads.end(), r.name) != step.io.reads.end())
        r.readers.push_back(step.pass->name());
    // (frame data takes no memory: a frame may leave some unread)
    if (r.creator != "imported" && r.desc.kind != ResourceDesc::Kind::Data && r.readers.empty() &&
        !r.output)
      broken(r.creator.c_str(),
             "creates '" + r.name + "', which nothing reads: it would be allocated for nothing");
  }
}

const FramePlan::Resource* FramePlan::find(const std::string& name) const {
  for (const auto& r : resources_)
    if (r.name == name) return &r;
  return nullptr;
}

std::size_t FramePlan::frameBytes(int width, int height) const {
  std::size_t bytes = 0;
  for (const auto& r : resources_)
    if (r.desc.kind != ResourceDesc::Kind::Imported) bytes += r.desc.size(width, height);
  return bytes;
}

nlohmann::json FramePlan::describe(int width, int height) const {
  using nlohmann::json;
  json passes = json::array();
  for (const auto& s : steps_) {
    json creates = json::array();
    for (const auto& c : s.io.creates) creates.push_back(c.first);
    passes.push_back({{"name", s.pass->name()},
                      {"reads", s.io.reads},
                      {"writes", s.io.writes},
                      {"creates", creates}});
  }
  json resources = json::array();
  for (const auto& r : resources_) {
    const char* kind = r.desc.kind == ResourceDesc::Kind::Texture  ? "texture"
                       : r.desc.kind == ResourceDesc::Kind::Buffer ? "buffer"
                       : r.desc.kind == ResourceDesc::Kind::Data   ? "data"
                                                                   : "imported";
    json entry = {
        {"name", r.name},         {"kind", kind},        {"bytes", r.desc.size(width, height)},
        {"createdBy", r.creator}, {"readBy", r.readers}, {"output", r.output}};
    if (r.desc.kind == ResourceDesc::Kind::Texture) {
      entry["format"] = formatName(r.desc.format);
      entry["extent"] = r.desc.extent.describe();
    }
    resources.push_back(entry);
  }
  return {{"size", {width, height}},
          {"passes", passes},
          {"dropped", dropped_},
          {"resources", resources},
          {"frameBytes", frameBytes(width, height)}};
}

}  // namespace illum
