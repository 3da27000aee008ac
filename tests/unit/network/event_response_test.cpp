// Event responses of b_mean and z_mean and the cross-correlation with -dmu/dt.
#include "gsx/network/event_response.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "synthetic_signals.hpp"

namespace gsx::network {
namespace {

TEST(EventResponse, BMeanSpikesAndZMeanDropsAtEverySlip) {
  const auto s = testing::stick_slip(6, 60, 3, 0.04, {0.04, 0.06}, 5e-4, 5);
  const auto events = detect_slip_events(s.t, s.mu);
  ASSERT_EQ(events.size(), 6u);
  const RunResponse b = event_response(events, s.t, s.b_mean, {.window = 2e-3});
  ASSERT_EQ(b.events.size(), 6u);
  EXPECT_DOUBLE_EQ(b.spike_fraction, 1.0);
  for (const EventResponse& r : b.events) {
    EXPECT_TRUE(r.spike);
    EXPECT_NEAR(r.background, 3e-3, 1e-4);
    EXPECT_NEAR(r.ratio, 2.0, 0.1);
  }
  const RunResponse z =
      event_response(events, s.t, s.z_mean, {.direction = Direction::kDown, .window = 2e-3});
  EXPECT_DOUBLE_EQ(z.spike_fraction, 1.0);
  for (const EventResponse& r : z.events) {
    EXPECT_NEAR(r.peak, 4.5, 0.02);
    EXPECT_NEAR(r.recovery, 0.5, 0.03);  // back to 5 after the slip
  }
}

// Slips every few samples, as in a layer that slips every few hundred microseconds: no stick
// phase holds a background of its own, the baseline reaches back over several, leaving the
// slips out.
TEST(EventResponse, ShortStickPhasesAreTestedAgainstABaselineOverSeveral) {
  // Slips (4 samples, b-bar doubled) longer than the stick phases (3 samples): a background with
  // the slips in it would be the slips' b-bar.
  const auto s = testing::stick_slip(12, 3, 4, 0.04, {0.04, 0.06}, 1e-4, 8);
  const auto events = detect_slip_events(s.t, s.mu);
  ASSERT_EQ(events.size(), 12u);
  const ResponseOptions short_baseline{.window = 0.5e-3, .baseline = 1e-3};
  EXPECT_EQ(event_response(events, s.t, s.b_mean, short_baseline).tested, 0u);  // 2 samples
  const RunResponse b =
      event_response(events, s.t, s.b_mean, {.window = 0.5e-3, .baseline = 20e-3});
  EXPECT_EQ(b.tested, 11u);  // all but the first, with 2 stick samples before it
  EXPECT_DOUBLE_EQ(b.spike_fraction, 1.0);
  for (std::size_t k = 1; k < b.events.size(); ++k) {
    EXPECT_TRUE(b.events[k].spike) << k;
    EXPECT_NEAR(b.events[k].background, 3e-3, 1e-4) << k;  // the slips' 6e-3 left out
  }
}

// Samples taken beside a slip for it (layer/slip_recorder.hpp: up to the window before its peak
// and after its trough) are not stick: the background leaves them out.
TEST(EventResponse, SamplesBesideASlipAreLeftOutOfTheBackground) {
  auto s = testing::stick_slip(8, 10, 3, 0.04, {0.05}, 0.0, 9);
  const auto events = detect_slip_events(s.t, s.mu);
  ASSERT_EQ(events.size(), 8u);
  for (const SlipEvent& e : events) {
    for (std::size_t i = 1; i <= 3; ++i) s.b_mean[e.start - i] = s.b_mean[e.end + i] = 9e-3;
  }
  // 6 of the 9 stick samples of a phase lie beside a slip.
  const RunResponse beside =
      event_response(events, s.t, s.b_mean, {.window = 3.5e-3, .baseline = 50e-3});
  const RunResponse closer =
      event_response(events, s.t, s.b_mean, {.window = 0.5e-3, .baseline = 50e-3});
  for (std::size_t k = 1; k < events.size(); ++k) {
    EXPECT_NEAR(beside.events[k].background, 3e-3, 1e-4) << k;
    EXPECT_GT(closer.events[k].background, 5e-3) << k;  // half or more beside a slip
  }
}

TEST(EventResponse, FlatSignalHasNoSpikes) {
  const auto s = testing::stick_slip(4, 50, 3, 0.04, {0.05}, 0.0, 6);
  const auto events = detect_slip_events(s.t, s.mu);
  std::vector<double> flat(s.t.size(), 3e-3);
  for (std::size_t i = 0; i < flat.size(); ++i)
    flat[i] += 1e-5 * std::sin(0.7 * static_cast<double>(i));
  const RunResponse r = event_response(events, s.t, flat, {.window = 2e-3});
  EXPECT_DOUBLE_EQ(r.spike_fraction, 0.0);
}

TEST(SlipRateCorrelation, RecoversALag) {
  // x follows the slip rate two samples later: the best lag is +2 with r close to 1.
  const auto s = testing::stick_slip(6, 40, 3, 0.04, {0.05, 0.03}, 0.0, 7);
  const std::size_t n = s.t.size();
  std::vector<double> x(n, 0.0);
  for (std::size_t i = 2; i < n; ++i) {
    const std::size_t j = i - 2;
    const std::size_t lo = j == 0 ? 0 : j - 1;
    const std::size_t hi = j + 1 == n ? j : j + 1;
    x[i] = -(s.mu[hi] - s.mu[lo]) / (s.t[hi] - s.t[lo]);
  }
  const CrossCorrelation c = slip_rate_correlation(s.t, s.mu, s.t, x, 5);
  ASSERT_EQ(c.r.size(), 11u);
  EXPECT_EQ(c.best_lag, 2);
  EXPECT_GT(c.best_r, 0.99);
  EXPECT_LT(c.r[5], c.best_r);  // lag 0
}

TEST(SlipRateCorrelation, BMeanOfSyntheticRunCorrelatesPositively) {
  const auto s = testing::stick_slip(6, 60, 3, 0.04, {0.04, 0.06}, 5e-4, 8);
  const CrossCorrelation c = slip_rate_correlation(s.t, s.mu, s.t, s.b_mean, 3);
  EXPECT_GT(c.best_r, 0.5);
  EXPECT_LE(std::abs(c.best_lag), 1);
}

}  // namespace
}  // namespace gsx::network
