// The slip detector on synthetic friction signals with known events, with and without noise.
#include "gsx/network/slip_events.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "synthetic_signals.hpp"

namespace gsx::network {
namespace {

TEST(SlipEvents, FindsEveryEventOfANoiselessSawtooth) {
  const auto s = testing::stick_slip(5, 50, 3, 0.05, {0.05, 0.02, 0.08}, 0.0, 1);
  const auto events = detect_slip_events(s.t, s.mu);
  ASSERT_EQ(events.size(), 5u);
  for (std::size_t k = 0; k < events.size(); ++k) {
    EXPECT_EQ(events[k].start, s.slip_start[k]) << "event " << k;
    EXPECT_EQ(events[k].end, s.slip_end[k]) << "event " << k;
    EXPECT_NEAR(events[k].drop(), s.drop[k], 1e-12) << "event " << k;
    EXPECT_NEAR(events[k].duration(), 3e-3, 1e-12);
    EXPECT_DOUBLE_EQ(events[k].mu_before, s.mu[s.slip_start[k]]);
  }
}

TEST(SlipEvents, NoiseBelowThresholdNeitherAddsNorLosesEvents) {
  // Noise std 1e-3 (peak to peak a few 1e-3) against min_drop 0.01 and drops >= 0.02.
  const auto s = testing::stick_slip(8, 80, 4, 0.04, {0.03, 0.02, 0.06, 0.1}, 1e-3, 2);
  const auto events = detect_slip_events(s.t, s.mu, {.min_drop = 0.01});
  ASSERT_EQ(events.size(), 8u);
  for (std::size_t k = 0; k < events.size(); ++k) {
    // Noise can move the extreme sample by a few samples around the true peak and trough.
    EXPECT_LE(std::abs(static_cast<double>(events[k].start) - static_cast<double>(s.slip_start[k])),
              6.0);
    EXPECT_LE(std::abs(static_cast<double>(events[k].end) - static_cast<double>(s.slip_end[k])),
              6.0);
    EXPECT_NEAR(events[k].drop(), s.drop[k], 8e-3) << "event " << k;
  }
}

TEST(SlipEvents, ThresholdSelectsLargeEvents) {
  const auto s = testing::stick_slip(6, 60, 3, 0.03, {0.005, 0.05}, 2e-4, 3);
  EXPECT_EQ(detect_slip_events(s.t, s.mu, {.min_drop = 0.02}).size(), 3u);
  EXPECT_EQ(detect_slip_events(s.t, s.mu, {.min_drop = 0.004}).size(), 6u);
}

TEST(SlipEvents, PureNoiseHasNoEvents) {
  const auto s = testing::stick_slip(0, 500, 1, 0.0, {0.0}, 1e-3, 4);
  EXPECT_TRUE(detect_slip_events(s.t, s.mu).empty());
}

TEST(SlipEvents, RejectsBadSeries) {
  const std::vector<double> t{0.0, 1.0, 1.0};
  const std::vector<double> mu{0.1, 0.2, 0.3};
  EXPECT_THROW(detect_slip_events(t, mu), std::invalid_argument);
  EXPECT_THROW(detect_slip_events(std::vector<double>{0.0}, mu), std::invalid_argument);
  EXPECT_THROW(detect_slip_events(mu, mu, {.min_drop = 0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace gsx::network
