#pragma once
#include "frame/GBufferLayout.hpp"
#include "frame/RenderSettings.hpp"
#include "frame/Resource.hpp"
#include "frame/ShadowLayout.hpp"

#include <string>
#include <utility>
#include <vector>

namespace illum {

class FrameContext;

// What a pass's declaration may depend on: known before any GL object exists (`illum info` plans
// frames without a context).
struct FrameSetup {
  const RenderSettings& settings;
  const GBufferLayout& layout;
  const ShadowLayout& shadows;
};

// The resources one pass reads, writes and creates, recorded by Pass::declare (Filament's
// FrameGraph::Builder, reduced to what this engine needs).
struct PassBuilder {
  void read(const std::string& name) { reads.push_back(name); }
  // Reads `name` where an earlier pass (or an import) makes it, and does without it elsewhere
  // (FrameContext::has says which): a pass needs no predicate shared with the frame's composition.
  void readIfPresent(const std::string& name) { optionalReads.push_back(name); }
  // The light list, and their shadow maps where the frame has them: what a pass that shades with
  // the lights reads (FrameContext::bindLights binds both).
  void readLights() {
    read(resource::kLights);
    readIfPresent(resource::kShadowMaps);
    readIfPresent(resource::kShadowViews);
  }
  // Changes what an earlier pass made.
  void write(const std::string& name) { writes.push_back(name); }
  // A texture of the output's size, unless `extent` says otherwise.
  void createTexture(const std::string& name, GLenum format, const Extent& extent = {}) {
    creates.push_back({name, {ResourceDesc::Kind::Texture, format, 0, extent}});
  }
  void createBuffer(const std::string& name, std::size_t bytes) {
    creates.push_back({name, {ResourceDesc::Kind::Buffer, 0, bytes}});
  }
  // A value for later passes, set with FrameContext::publish.
  void createData(const std::string& name) {
    creates.push_back({name, {ResourceDesc::Kind::Data, 0, 0}});
  }

  bool uses(const std::string& name) const;  // reads, writes or creates it

  std::vector<std::string> reads, writes;
  std::vector<std::string> optionalReads;  // FramePlan copies those present into `reads`
  std::vector<std::pair<std::string, ResourceDesc>> creates;
};

// One step of a frame. A pass names itself, declares its resources, then executes against the frame
// context, where it may touch only what it declared. The frame runner gives each pass a debug group
// with its name and the default render state; the pass applies the whole state it needs.
// Constructors make no GL objects: a pass that needs some makes them on its first execute.
class Pass {
public:
  virtual ~Pass() = default;
  // shown by debug groups, `illum info`, bench JSON and the docs
  virtual const char* name() const = 0;
  virtual void declare(const FrameSetup& setup, PassBuilder& io) const = 0;
  virtual void execute(const FrameContext& frame) = 0;
};

}  // namespace illum
