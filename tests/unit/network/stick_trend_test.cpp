// The pooled trend of a signal over the stick phase.
#include "gsx/network/stick_trend.hpp"

#include <gtest/gtest.h>

#include "synthetic_epochs.hpp"

namespace gsx::network {
namespace {

using testing::make_run;
using testing::next_event;
using testing::SyntheticRun;

// Samples strictly inside the sticks between consecutive events.
std::size_t stick_sample_count(const SyntheticRun& run) {
  std::size_t n = 0;
  for (double t : run.t) {
    const std::size_t k = next_event(run, t);
    n += k > 0 && k < run.events.size() && t > run.events[k - 1].t_end && t < run.events[k].t_start
             ? 1
             : 0;
  }
  return n;
}

// A ramp of 0.8 per stick under an offset that jumps by ~10 noise sd from cycle to cycle: only
// the offsets per stick (fixed effects) keep the jumps out of the slope.
TEST(StickTrend, RecoversARampUnderOffsetsThatChangeEveryCycle) {
  const SyntheticRun run = make_run();
  testing::Gaussian g(11);
  std::vector<double> offset(run.events.size() + 1);
  for (double& o : offset) o = 10.0 * g();
  std::vector<double> x = testing::noise(run.t.size(), 12);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const std::size_t k = next_event(run, run.t[i]);
    if (k == 0 || k == run.events.size()) continue;
    const double phase =
        (run.t[i] - run.events[k - 1].t_end) / (run.events[k].t_start - run.events[k - 1].t_end);
    x[i] += 0.8 * phase + offset[k];
  }
  const StickTrend trend = stick_trend(run.events, run.t, x, {});
  EXPECT_EQ(trend.sticks, run.events.size() - 1);
  EXPECT_EQ(trend.samples, stick_sample_count(run));
  EXPECT_NEAR(trend.slope, 0.8, 0.1);
  EXPECT_LE(trend.band.lo, trend.slope);
  EXPECT_GE(trend.band.hi, trend.slope);
  EXPECT_LT(trend.band.lo, 0.8);
  EXPECT_GT(trend.band.hi, 0.8);
  EXPECT_GT(trend.band.lo, 0.0);
}

// Noise in stick and huge values in the slips, which never enter.
TEST(StickTrend, NoiseHasABandAroundZeroAndSlipsNeverEnter) {
  const SyntheticRun run = make_run();
  std::vector<double> x = testing::noise(run.t.size(), 13);
  for (std::size_t i = 0; i < x.size(); ++i)
    if (testing::in_slip(run, run.t[i])) x[i] += 1000.0 * (1.0 + run.t[i] / run.t.back());
  const StickTrend trend = stick_trend(run.events, run.t, x, {});
  EXPECT_EQ(trend.samples, stick_sample_count(run));
  EXPECT_NEAR(trend.mean, 0.0, 0.05);
  EXPECT_LT(trend.band.lo, 0.0);
  EXPECT_GT(trend.band.hi, 0.0);
  EXPECT_LT(trend.band.hi - trend.band.lo, 0.2);
  // Sticks with fewer samples than asked for are left out.
  EXPECT_EQ(stick_trend(run.events, run.t, x, {.min_samples_per_stick = 1000}).sticks, 0u);
}

}  // namespace
}  // namespace gsx::network
