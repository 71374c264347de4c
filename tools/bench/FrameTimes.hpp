#pragma once
#include <nlohmann/json.hpp>
#include <vector>

namespace illum::bench {

// One configuration's timed frames, kept by the round they ran in. The bench interleaves its
// configurations over rounds, so that a machine busy for a while slows every configuration
// alike, and the rounds' medians show how busy it was: their spread is the noise a comparison of
// two configurations must beat.
class FrameTimes {
public:
  explicit FrameTimes(int rounds) : rounds_(static_cast<std::size_t>(rounds)) {}
  void add(int round, double ms) { rounds_.at(static_cast<std::size_t>(round)).push_back(ms); }

  double percentile(double p) const;  // of every frame; 0.5: the median
  std::vector<double> roundMedians() const;
  // (largest round median - smallest) / median of every frame; 0 for one round
  double spread() const;
  // {median, p95, min, max, rounds: [each round's median], spread}
  nlohmann::json json() const;

private:
  std::vector<std::vector<double>> rounds_;
};

// A spread past this is worth a warning: at 10% a 1.1x difference is noise.
inline constexpr double kLargeSpread = 0.10;

// How many of `frames` timed frames round `round` of `rounds` runs: as even as they divide.
int framesInRound(int frames, int rounds, int round);

}  // namespace illum::bench
