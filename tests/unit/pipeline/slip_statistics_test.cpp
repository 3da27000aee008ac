// The slip statistics of a run (stages/slip_statistics.hpp) on synthetic stick-slip signals
// with known events: every event found with its drops of mu, h and z-bar; b-bar's spike found
// when the window reaches it (a snapshot cadence coarser than the slip puts the peak after the
// slip's end) and missed when it does not; the spike test; the per-run summary.
#include "stages/slip_statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "../network/synthetic_signals.hpp"

namespace gsx::stages {
namespace {

// The synthetic run: mu, h and z-bar on a 1 ms grid; b-bar every 3 ms, spiking (x2) in the
// 3 ms after each slip's end, as a coarse snapshot cadence sees a spike that came during it.
RunSignals synthetic_run(const network::testing::StickSlip& s) {
  RunSignals r;
  r.t = s.t;
  r.mu = s.mu;
  r.z_mean = s.z_mean;
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    r.thickness.push_back(1e-3 + 1e-6 * s.mu[i]);  // dilates with mu, compacts at slip
    r.normal_stress.push_back(5e5);
  }
  for (std::size_t i = 0; i < s.t.size(); i += 3) {
    bool after_slip = false;
    for (const std::size_t end : s.slip_end) after_slip |= i > end && i <= end + 3;
    r.snapshot_t.push_back(s.t[i]);
    r.b_mean.push_back((after_slip ? 6e-3 : 3e-3) *
                       (1.0 + 0.01 * std::sin(7.0 * static_cast<double>(i))));
  }
  return r;
}

TEST(SlipStatistics, FindsEveryEventWithItsDropsAndBbarSpike) {
  const auto s = network::testing::stick_slip(6, 40, 3, 0.05, {0.03, 0.06}, 1e-4, 7);
  const RunSignals run = synthetic_run(s);
  SlipStatisticsOptions options;
  options.window = 3e-3;     // one snapshot interval
  options.baseline = 30e-3;  // ten snapshots of the 40-ms stick phase before
  const RunSlipStatistics stats = slip_statistics(run, options);
  ASSERT_EQ(stats.events.size(), 6u);
  for (std::size_t k = 0; k < 6; ++k) {
    const SlipEventStatistics& e = stats.events[k];
    EXPECT_NEAR(e.event.drop(), s.drop[k] + 0.05 / 40, 3e-3) << k;
    EXPECT_LT(e.thickness_change, 0) << k;  // compaction at slip
    EXPECT_LT(e.z_mean_change, 0) << k;     // contacts lost at slip
    ASSERT_TRUE(e.b_mean_before.has_value()) << k;
    EXPECT_NEAR(*e.b_mean_before, 3e-3, 1e-4) << k;
    ASSERT_TRUE(e.b_mean_peak.has_value()) << k;
    EXPECT_NEAR(*e.b_mean_peak, 6e-3, 2e-4) << k;
    EXPECT_GT(*e.b_peak_delay, e.event.duration()) << k;  // seen after the slip's end
    EXPECT_EQ(e.b_peak_above_stick, true) << k;
    EXPECT_GT(*e.b_peak_robust_z, 10) << k;
  }
  EXPECT_EQ(stats.peak_above_stick_fraction, 1.0);
  EXPECT_NEAR(*stats.mean_mu_drop, 0.045 + 0.05 / 40, 3e-3);
  EXPECT_EQ(stats.mean_normal_stress, 5e5);
  ASSERT_TRUE(stats.b_slip_rate_r.has_value());
  EXPECT_GT(*stats.b_slip_rate_r, 0.5);  // b-bar rises with the slip rate
}

TEST(SlipStatistics, AWindowShorterThanTheSnapshotCadenceMissesTheSpike) {
  const auto s = network::testing::stick_slip(6, 40, 3, 0.05, {0.03, 0.06}, 1e-4, 7);
  SlipStatisticsOptions options;
  options.window = 0;  // only snapshots inside [t_start, t_end]: there are none after the peak
  const RunSlipStatistics stats = slip_statistics(synthetic_run(s), options);
  ASSERT_EQ(stats.events.size(), 6u);
  int spikes = 0;
  for (const SlipEventStatistics& e : stats.events) spikes += e.b_peak_above_stick.value_or(false);
  EXPECT_EQ(spikes, 0);
  EXPECT_EQ(stats.peak_above_stick_fraction, 0.0);
}

TEST(SlipStatistics, ARunWithoutSlipsHasNoEventsAndStillItsMeans) {
  RunSignals run;
  for (int i = 0; i < 100; ++i) {
    run.t.push_back(1e-4 * i);
    run.mu.push_back(0.3 + 1e-4 * i);
    run.thickness.push_back(1e-3);
    run.z_mean.push_back(4.5);
    run.normal_stress.push_back(2.9e7);
  }
  const RunSlipStatistics stats = slip_statistics(run, {});
  EXPECT_TRUE(stats.events.empty());
  EXPECT_FALSE(stats.mean_mu_drop.has_value());
  EXPECT_EQ(stats.peak_above_stick_fraction, 0.0);
  EXPECT_DOUBLE_EQ(stats.mean_normal_stress, 2.9e7);
}

}  // namespace
}  // namespace gsx::stages
