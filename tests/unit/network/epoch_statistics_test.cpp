// Superposed-epoch statistics on synthetic runs with known responses at the slips.
#include "gsx/network/epoch_statistics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "synthetic_epochs.hpp"

namespace gsx::network {
namespace {

using testing::make_run;
using testing::next_event;
using testing::noise;
using testing::SyntheticRun;

// x at every sample: unit noise plus f(sample time, the event whose slip or stick holds it).
template <typename F>
std::vector<double> signal(const SyntheticRun& run, std::uint64_t seed, F f) {
  std::vector<double> x = noise(run.t.size(), seed);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const std::size_t k = next_event(run, run.t[i]);
    if (k < run.events.size()) x[i] += f(run.t[i], run.events[k], k);
  }
  return x;
}

const ProfilePoint& peak(const std::vector<ProfilePoint>& profile) {
  return *std::max_element(profile.begin(), profile.end(), [](const auto& a, const auto& b) {
    return !(b.mean <= a.mean);  // NaN bins never win
  });
}

TEST(EpochStatistics, SpikeOverTheSecondHalfOfMajorSlipsIsScoredPositive) {
  const SyntheticRun run = make_run();
  const auto x = signal(run, 2, [](double t, const SlipEvent& e, std::size_t k) {
    const bool major = k % 3 == 0;
    return major && t >= 0.5 * (e.t_start + e.t_end) && t <= e.t_end ? 3.0 : 0.0;
  });
  const EpochResult r = epoch_statistics(run.majors, run.events, run.t, x, {});
  ASSERT_EQ(r.scores.size(), run.majors.size());
  EXPECT_EQ(r.positive.trials, run.majors.size());
  EXPECT_NEAR(r.noise, 1.0, 0.05);
  EXPECT_GT(r.positive.fraction, 0.9);
  EXPECT_GT(r.positive.lo, r.null_positive.hi);
  EXPECT_GT(r.mean_s_scaled_band.lo, 2.0);
  EXPECT_LE(r.mean_s_scaled_band.lo, r.mean_s_scaled);
  EXPECT_GE(r.mean_s_scaled_band.hi, r.mean_s_scaled);
  // The stacks peak where the spike is: 40-100 us after onset, the second half of the slip.
  const ProfilePoint& by_time = peak(r.by_time);
  EXPECT_GT(by_time.center, 40e-6);
  EXPECT_LT(by_time.center, 100e-6);
  EXPECT_GT(by_time.lo, 2.0);
  EXPECT_EQ(by_time.events, run.majors.size());
  const ProfilePoint& by_normalised = peak(r.by_normalised);
  EXPECT_GT(by_normalised.center, 0.5);
  EXPECT_LT(by_normalised.center, 1.0);
  EXPECT_EQ(r.by_normalised.size(), 30u);
  EXPECT_NEAR(r.by_time.front().center, -96e-6, 1e-12);
  EXPECT_NEAR(r.by_time.front().mean, 0.0, 0.3);  // x - mean W- before the slip
}

// Noise alone: the slip's mean tops both window means about one time in three, and so do the
// pseudo-events of the null, scored by the same code.
TEST(EpochStatistics, NoiseAloneScoresLikeItsNullNearOneThird) {
  const SyntheticRun run = make_run();
  const std::vector<double> x = noise(run.t.size(), 3);
  const EpochResult r = epoch_statistics(run.events, run.events, run.t, x, {});
  EXPECT_EQ(r.positive.trials, run.events.size());
  EXPECT_GT(r.positive.fraction, 0.2);
  EXPECT_LT(r.positive.fraction, 0.5);
  EXPECT_GT(r.null_positive.fraction, 0.25);
  EXPECT_LT(r.null_positive.fraction, 0.45);
  EXPECT_GT(r.null_positive.trials, run.events.size() * 9 / 10);  // one per stick, nearly all
  EXPECT_LE(r.positive.lo, r.null_positive.fraction);
  EXPECT_GE(r.positive.hi, r.null_positive.fraction);
  // The dip compares means of matched counts: for noise it centres on 0 at real and pseudo
  // events alike, however many samples a pseudo-slip holds.
  EXPECT_NEAR(r.null_mean_dip, 0.0, 0.15);
  EXPECT_NEAR(r.mean_dip, 0.0, 0.15);
  EXPECT_LT(r.mean_dip_band.lo, r.null_mean_dip);
  EXPECT_GT(r.mean_dip_band.hi, r.null_mean_dip);
  EXPECT_LT(r.mean_step_band.lo, 0.0);
  EXPECT_GT(r.mean_step_band.hi, 0.0);
}

// b-bar stepping down at every microslip and back up at every major slip.
TEST(EpochStatistics, StepDownAcrossMicroslipsGivesANegativeMeanStep) {
  const SyntheticRun run = make_run();
  std::vector<double> level(run.events.size() + 1, 0.0);  // after each event's midpoint
  for (std::size_t k = 0; k < run.events.size(); ++k)
    level[k + 1] = k % 3 == 0 ? 0.0 : level[k] - 0.5;
  const auto x = signal(run, 4, [&](double t, const SlipEvent& e, std::size_t k) {
    return t < 0.5 * (e.t_start + e.t_end) ? level[k] : level[k + 1];
  });
  const EpochResult micro = epoch_statistics(run.micros, run.events, run.t, x, {});
  EXPECT_NEAR(micro.mean_step, -0.5, 0.1);
  EXPECT_LT(micro.mean_step_band.hi, 0.0);
  const EpochResult major = epoch_statistics(run.majors, run.events, run.t, x, {});
  EXPECT_NEAR(major.mean_step, 1.0, 0.15);  // back from two microslips' -1
  EXPECT_GT(major.mean_step_band.lo, 0.0);
}

// The paper's z-bar at slip: a drop over the slip's first half, recovered in its second.
TEST(EpochStatistics, DipInTheSlipGoesBelowTheNullDip) {
  const SyntheticRun run = make_run();
  const auto x = signal(run, 5, [](double t, const SlipEvent& e, std::size_t k) {
    return k % 3 == 0 && t >= e.t_start && t < e.t_start + 0.5 * e.duration() ? -2.0 : 0.0;
  });
  const EpochResult r = epoch_statistics(run.majors, run.events, run.t, x, {});
  EXPECT_LT(r.mean_dip_band.hi, r.null_mean_dip);
  EXPECT_LT(r.mean_dip, r.null_mean_dip - 1.5);
  EXPECT_GT(r.mean_recovery, 1.5);
}

// Margins wider than the sticks: the windows, the pooled noise and the profiles stop at the
// neighbouring slips, whose huge values never enter.
TEST(EpochStatistics, WindowsStopAtNeighbouringSlips) {
  const SyntheticRun run = make_run();
  std::vector<double> x = noise(run.t.size(), 6);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] *= 0.1;
    if (testing::in_slip(run, run.t[i]) && next_event(run, run.t[i]) % 3 != 0) x[i] += 100.0;
  }
  const EpochResult r =
      epoch_statistics(run.majors, run.events, run.t, x, {.margin = 400e-6, .bootstrap = 50});
  EXPECT_NEAR(r.noise, 0.1, 0.01);
  for (const EventScore& s : r.scores) {
    ASSERT_TRUE(s.scored);
    EXPECT_NEAR(s.before, 0.0, 0.1);
    EXPECT_NEAR(s.after, 0.0, 0.1);
  }
  for (const ProfilePoint& p : r.by_time) EXPECT_TRUE(std::isnan(p.mean) || p.mean < 1.0);
  for (const ProfilePoint& p : r.by_normalised) EXPECT_TRUE(std::isnan(p.mean) || p.mean < 1.0);
}

TEST(EpochStatistics, EventsWithTooFewSamplesAreNotScored) {
  const SyntheticRun run = make_run({.events = 20});
  const std::vector<double> x = noise(run.t.size(), 7);
  std::vector<SlipEvent> events = run.majors;
  SlipEvent late;  // after the last sample: no window holds a sample
  late.t_start = run.t.back() + 1e-3;
  late.t_end = late.t_start + 90e-6;
  events.push_back(late);
  const EpochResult r = epoch_statistics(events, run.events, run.t, x, {.bootstrap = 50});
  ASSERT_EQ(r.scores.size(), events.size());
  EXPECT_FALSE(r.scores.back().scored);
  EXPECT_TRUE(std::isnan(r.scores.back().s));
  EXPECT_EQ(r.positive.trials, run.majors.size());
  // 25 samples in each window: a rule asking for 26 scores none.
  const EpochResult strict =
      epoch_statistics(run.majors, run.events, run.t, x, {.min_window_samples = 26});
  EXPECT_EQ(strict.positive.trials, 0u);
  EXPECT_TRUE(std::isnan(strict.mean_s_scaled));
}

TEST(EpochStatistics, RefusesMismatchedSeries) {
  const SyntheticRun run = make_run({.events = 5});
  const std::vector<double> x(run.t.size() - 1, 0.0);
  EXPECT_THROW(epoch_statistics(run.events, run.events, run.t, x, {}), std::invalid_argument);
}

}  // namespace
}  // namespace gsx::network
