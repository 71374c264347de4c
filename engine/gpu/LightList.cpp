#include "gpu/LightList.hpp"

namespace illum {

LightList::Volume LightList::volumeOf(const Light& light) {
  if (light.type() == LIGHT_DIRECTIONAL) return Volume::Fullscreen;
  const auto* spot = std::get_if<SpotLight>(&light.kind);
  return spot && spot->outerCone <= kWidestConeVolume ? Volume::Cone : Volume::Sphere;
}

void LightList::update(const std::vector<Light>& lights, const glm::dmat4& view, float cutoff,
                       const ShadowLayout& shadows) {
  std::vector<gpu::GpuLight> groups[3];
  std::vector<std::pair<int, int>> groupSlots;  // per light: its group and index there
  for (std::size_t i = 0; i < lights.size(); ++i) {
    const Light& light = lights[i];
    gpu::GpuLight packed = light.pack(view, cutoff);
    packed.radiance.w = static_cast<float>(shadows.firstLayerOf(static_cast<int>(i)));
    // A light reaching further than a volume can be drawn (its vertices would overflow) reaches
    // every pixel: it is drawn full screen.
    Volume volume = volumeOf(light);
    if (!(packed.positionRange.w <= kLargestVolume)) volume = Volume::Fullscreen;
    auto& group = groups[static_cast<int>(volume)];
    groupSlots.emplace_back(static_cast<int>(volume), static_cast<int>(group.size()));
    group.push_back(packed);
  }
  packed_.clear();
  Range* ranges[3] = {&directional, &spheres, &cones};
  for (int g = 0; g < 3; ++g) {
    *ranges[g] = {static_cast<int>(packed_.size()), static_cast<int>(groups[g].size())};
    packed_.insert(packed_.end(), groups[g].begin(), groups[g].end());
  }
  slots_.clear();
  for (const auto& [group, index] : groupSlots) slots_.push_back(ranges[group]->first + index);
  view_ = view;
  buffer_.upload(std::span<const gpu::GpuLight>(packed_));
}

}  // namespace illum
