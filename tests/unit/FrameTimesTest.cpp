// The bench's frame times (tools/bench/FrameTimes): frames kept by round, so that the rounds'
// medians show how much a busy machine moved them.
#include "bench/FrameTimes.hpp"

#include <gtest/gtest.h>

namespace illum::bench {
namespace {

TEST(FrameTimesTest, TheRoundsMediansAndTheirSpread) {
  FrameTimes t(3);
  for (const double ms : {10.0, 11.0, 12.0}) t.add(0, ms);
  for (const double ms : {20.0, 21.0}) t.add(1, ms);  // a busy round
  for (const double ms : {10.5, 11.5}) t.add(2, ms);
  EXPECT_EQ(t.roundMedians(), (std::vector<double>{11.0, 21.0, 11.5}));
  EXPECT_DOUBLE_EQ(t.percentile(0.5), 11.5);  // of all seven
  EXPECT_DOUBLE_EQ(t.percentile(0.0), 10.0);
  EXPECT_DOUBLE_EQ(t.percentile(1.0), 21.0);
  EXPECT_NEAR(t.spread(), (21.0 - 11.0) / 11.5, 1e-12);
  EXPECT_GT(t.spread(), kLargeSpread);
  const auto j = t.json();
  EXPECT_EQ(j["rounds"].size(), 3u);
  EXPECT_DOUBLE_EQ(j["min"].get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(j["max"].get<double>(), 21.0);

  FrameTimes quiet(2);
  for (const double ms : {10.0, 10.2}) quiet.add(0, ms);
  for (const double ms : {10.1, 10.3}) quiet.add(1, ms);
  EXPECT_LT(quiet.spread(), kLargeSpread);
  FrameTimes one(1);
  one.add(0, 5.0);
  EXPECT_EQ(one.spread(), 0.0);
  EXPECT_THROW(FrameTimes(2).percentile(0.5), std::logic_error);
}

TEST(FrameTimesTest, FramesDivideOverRoundsAsEvenlyAsTheyCan) {
  for (int frames = 1; frames <= 12; ++frames)
    for (int rounds = 1; rounds <= frames; ++rounds) {
      int sum = 0, least = frames, most = 0;
      for (int r = 0; r < rounds; ++r) {
        const int n = framesInRound(frames, rounds, r);
        sum += n, least = std::min(least, n), most = std::max(most, n);
      }
      EXPECT_EQ(sum, frames) << frames << " over " << rounds;
      EXPECT_LE(most - least, 1) << frames << " over " << rounds;
      EXPECT_GE(least, 1);
    }
}

}  // namespace
}  // namespace illum::bench
