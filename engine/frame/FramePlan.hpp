#pragma once
#include "frame/Pass.hpp"

#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace illum {

// A frame built from its passes' declarations, checked once when built:
// - what a pass reads or writes was created or imported before it, or by the pass itself; what it
//   reads if present is read where made earlier, and must not be made by it or a later pass;
// - a pass none of whose results reaches the frame's outputs is dropped, with its resources;
// - what a kept pass creates is read by a kept pass or is an output: nothing is made unread
//   (frame data, which takes no memory, excepted).
// A frame that breaks a rule is a programming error (std::logic_error naming pass and resource).
class FramePlan {
public:
  struct Step {
    Pass* pass;
    PassBuilder io;
  };
  struct Resource {
    std::string name;
    ResourceDesc desc;
    std::string creator;               // the pass that creates it, or "imported"
    std::vector<std::string> readers;  // the kept passes that read it
    bool output = false;
  };

  FramePlan() = default;
  FramePlan(const std::vector<std::unique_ptr<Pass>>& passes, const FrameSetup& setup,
            const std::vector<std::pair<std::string, ResourceDesc>>& imports,
            const std::vector<std::string>& outputs);

  const std::vector<Step>& steps() const { return steps_; }  // the passes that run, in order
  // The passes whose results nobody reads.
  const std::vector<std::string>& dropped() const { return dropped_; }
  // Imported resources, then the others in creation order.
  const std::vector<Resource>& resources() const { return resources_; }
  const Resource* find(const std::string& name) const;
  std::size_t frameBytes(int width,
                         int height) const;  // what the frame allocates (imports excluded)

  // The graph as `illum info` shows it: passes with their reads and writes, resources with their
  // bytes.
  nlohmann::json describe(int width, int height) const;

private:
  std::vector<Step> steps_;
  std::vector<std::string> dropped_;
  std::vector<Resource> resources_;
};

std::string formatName(GLenum format);  // "rgba16f", "depth32f", ...

}  // namespace illum
