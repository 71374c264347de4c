#include "FrameTimes.hpp"

#include <algorithm>
#include <stdexcept>

namespace illum::bench {

namespace {

double percentileOf(std::vector<double> v, double p) {
  if (v.empty()) throw std::logic_error("no frames timed");
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}

}  // namespace

double FrameTimes::percentile(double p) const {
  std::vector<double> all;
  for (const auto& r : rounds_) all.insert(all.end(), r.begin(), r.end());
  return percentileOf(all, p);
}

std::vector<double> FrameTimes::roundMedians() const {
  std::vector<double> medians;
  for (const auto& r : rounds_)
    if (!r.empty()) medians.push_back(percentileOf(r, 0.5));
  return medians;
}

double FrameTimes::spread() const {
  const auto m = roundMedians();
  const auto [lo, hi] = std::minmax_element(m.begin(), m.end());
  const double median = percentile(0.5);
  return median > 0.0 ? (*hi - *lo) / median : 0.0;
}

nlohmann::json FrameTimes::json() const {
  return {{"median", percentile(0.5)}, {"p95", percentile(0.95)},  {"min", percentile(0.0)},
          {"max", percentile(1.0)},    {"rounds", roundMedians()}, {"spread", spread()}};
}

int framesInRound(int frames, int rounds, int round) {
  return frames / rounds + (round < frames % rounds ? 1 : 0);
}

}  // namespace illum::bench
