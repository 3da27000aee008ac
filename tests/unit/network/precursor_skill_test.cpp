// Stick samples, causal features and the skill of a score as a warning of the major slips.
#include "gsx/network/precursor_skill.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "synthetic_epochs.hpp"

namespace gsx::network {
namespace {

using testing::make_run;
using testing::noise;
using testing::SyntheticRun;

std::vector<double> on(const StickSamples& s, const std::vector<double>& x) {
  std::vector<double> out;
  for (std::size_t i : s.index) out.push_back(x[i]);
  return out;
}

HorizonSkill skill_at(const StickSamples& s, const std::vector<double>& score,
                      const SyntheticRun& run, double horizon, std::size_t bootstrap = 200) {
  return precursor_skill(s, score, run.events, run.major,
                         {.horizons = {horizon}, .bootstrap = bootstrap})
      .front();
}

TEST(PrecursorSkill, RampBeforeMajorOnsetsWarns) {
  const SyntheticRun run = make_run();
  std::vector<double> x = testing::ramp_before_majors(run, 200e-6, 3.0);
  const std::vector<double> n = noise(x.size(), 21);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] += 0.3 * n[i];
  const StickSamples s = stick_samples(run.events, run.t);
  const HorizonSkill h = skill_at(s, on(s, x), run, 100e-6);
  EXPECT_GT(h.positives, 0u);
  EXPECT_GT(h.negatives, h.positives);
  EXPECT_GT(h.auc, 0.95);
  EXPECT_GT(h.auc_band.lo, 0.9);
  ASSERT_GE(h.roc.size(), 2u);
  EXPECT_LE(h.roc.size(), 101u);
  EXPECT_EQ(h.roc.front().false_positive_rate, 0.0);
  EXPECT_EQ(h.roc.front().true_positive_rate, 0.0);
  EXPECT_DOUBLE_EQ(h.roc.back().false_positive_rate, 1.0);
  EXPECT_DOUBLE_EQ(h.roc.back().true_positive_rate, 1.0);
  EXPECT_GT(h.warned.fraction, 0.9);
}

// The same ramps ending at random times instead of at the major onsets. (Reassigning which
// events are targets would not do: positives are always the ends of sticks, where any ramp tied
// to onsets lies, so such a score keeps some skill.)
TEST(PrecursorSkill, RampsAtRandomTimesHaveNoSkill) {
  const SyntheticRun run = make_run();
  testing::Gaussian g(22);
  std::vector<double> ends;
  for (std::size_t k = 0; k < run.major.size(); ++k) ends.push_back(g.uniform() * run.t.back());
  std::vector<double> x = noise(run.t.size(), 23);
  for (std::size_t i = 0; i < x.size(); ++i) {
    x[i] *= 0.3;
    for (double end : ends) {
      const double tau = end - run.t[i];
      if (tau >= 0.0 && tau <= 200e-6) x[i] += 3.0 * (1.0 - tau / 200e-6);
    }
  }
  const StickSamples s = stick_samples(run.events, run.t);
  const HorizonSkill h = skill_at(s, on(s, x), run, 100e-6);
  EXPECT_LT(h.auc_band.lo, 0.5);
  EXPECT_GT(h.auc_band.hi, 0.5);
  EXPECT_NEAR(h.auc, 0.5, 0.05);
}

// Noise in stick, huge values inside the slips: the slips' samples never enter, so no skill.
TEST(PrecursorSkill, SlipSamplesNeverEnter) {
  const SyntheticRun run = make_run();
  std::vector<double> x = noise(run.t.size(), 24);
  std::size_t inside = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!testing::in_slip(run, run.t[i])) continue;
    x[i] += 1e3;
    ++inside;
  }
  const StickSamples s = stick_samples(run.events, run.t);
  EXPECT_EQ(s.t.size(), run.t.size() - inside);
  for (double t : s.t) EXPECT_FALSE(testing::in_slip(run, t));
  const HorizonSkill h = skill_at(s, on(s, x), run, 100e-6);
  EXPECT_LT(h.auc_band.lo, 0.5);
  EXPECT_GT(h.auc_band.hi, 0.5);
  // The threshold flags a tenth of the negatives' time, and so about a tenth of the onsets.
  EXPECT_LT(h.warned.lo, 0.1);
  EXPECT_GT(h.warned.hi, 0.1);
}

TEST(PrecursorSkill, RefusesSlipSamplesAndMismatchedInput) {
  const SyntheticRun run = make_run({.events = 10});
  const StickSamples s = stick_samples(run.events, run.t);
  const std::vector<double> score(s.t.size(), 0.0);
  EXPECT_NO_THROW(precursor_skill(s, score, run.events, run.major, {.bootstrap = 5}));
  StickSamples forged = s;
  const auto j = static_cast<std::size_t>(
      std::upper_bound(s.cycle.begin(), s.cycle.end(), std::size_t{3}) - s.cycle.begin() - 1);
  forged.t[j] = 0.5 * (run.events[3].t_start + run.events[3].t_end);  // into the next slip
  EXPECT_THROW(precursor_skill(forged, score, run.events, run.major, {}), std::invalid_argument);
  forged = s;
  forged.t[5] = run.events[0].t_start;  // the slip's own ends are in it
  EXPECT_THROW(precursor_skill(forged, score, run.events, run.major, {}), std::invalid_argument);
  const std::vector<double> short_score(s.t.size() - 1, 0.0);
  EXPECT_THROW(precursor_skill(s, short_score, run.events, run.major, {}), std::invalid_argument);
  const std::vector<std::size_t> bad_target{run.events.size()};
  EXPECT_THROW(precursor_skill(s, score, run.events, bad_target, {}), std::invalid_argument);
  std::vector<double> t = run.t;
  t[7] = t[6];
  EXPECT_THROW(stick_samples(run.events, t), std::invalid_argument);
}

// A score symmetric about the middle of every stick, cos(2 pi phase), against an onset within
// half a stick: positive and negative time hold the same scores, no skill. A dense cluster of
// samples at the start of each stick, where the score is high and the label negative, pulls an
// unweighted AUC far below 0.5, and leaves the time-weighted one where it was.
TEST(PrecursorSkill, WeightsMakeTheAucOneOfTime) {
  constexpr double kUnit = 0.25e-6;  // every time a whole number of units
  constexpr long kStick = 840;       // units (210 us), with slips of 360 units every 1200
  std::vector<SlipEvent> events;
  for (int k = 0; k < 20; ++k) {
    SlipEvent e;
    e.t_start = (1200.0 * k + 400.0) * kUnit;
    e.t_end = e.t_start + 360.0 * kUnit;
    events.push_back(e);
  }
  // Samples in the sticks between the first and the last event: every 20 units, halfway between
  // the multiples of 20 (no sample on the label's edge, half a stick before the onset), and for
  // `clustered` every unit over the first 40 units of each stick as well.
  std::vector<double> uniform, clustered;
  for (int n = 760; n < 1200 * 19 + 400; ++n) {
    const int in_stick = (n - 760) % 1200;
    if (in_stick >= kStick) continue;
    if (n % 20 == 10) uniform.push_back(n * kUnit);
    if (n % 20 == 10 || (in_stick > 0 && in_stick < 40)) clustered.push_back(n * kUnit);
  }
  std::vector<std::size_t> targets(events.size());
  for (std::size_t k = 0; k < targets.size(); ++k) targets[k] = k;
  auto auc = [&](const std::vector<double>& t, bool weighted) {
    StickSamples s = stick_samples(events, t);
    if (!weighted) s.weight.assign(s.t.size(), 1.0);
    std::vector<double> score;
    for (std::size_t j = 0; j < s.t.size(); ++j) {
      // From the whole units into the stick, mirrored, so that ties are exact.
      const long at = std::lround((s.t[j] - events[s.cycle[j] - 1].t_end) / kUnit);
      const double mirrored = static_cast<double>(std::min(at, kStick - at));
      score.push_back(std::cos(2.0 * std::numbers::pi * mirrored / kStick));
    }
    return precursor_skill(s, score, events, targets, {.horizons = {105e-6}, .bootstrap = 0})
        .front()
        .auc;
  };
  EXPECT_NEAR(auc(uniform, true), 0.5, 1e-9);
  EXPECT_NEAR(auc(uniform, false), 0.5, 1e-9);
  EXPECT_NEAR(auc(clustered, true), 0.5, 0.01);
  EXPECT_LT(auc(clustered, false), 0.3);
}

// A steep ramp (1 per us) from 160 us before every major onset, over unit noise: the score stays
// above the threshold from where the ramp crosses it, which the lead recovers to a sample.
TEST(PrecursorSkill, LeadTimeIsWhereTheRampCrossesTheThreshold) {
  const SyntheticRun run = make_run();
  std::vector<double> x = testing::ramp_before_majors(run, 160e-6, 160.0);
  const std::vector<double> n = noise(x.size(), 25);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] += n[i];
  const StickSamples s = stick_samples(run.events, run.t);
  const HorizonSkill h = skill_at(s, on(s, x), run, 100e-6, 0);
  EXPECT_DOUBLE_EQ(h.warned.fraction, 1.0);
  EXPECT_GT(h.threshold, 3.0);  // the top tenth of negative time: the early ramp, not the noise
  const double crossing = 160e-6 - h.threshold * 1e-6;
  EXPECT_NEAR(h.median_lead, crossing, 4e-6);
  EXPECT_NEAR(h.lead_quartiles.lo, crossing, 8e-6);
  EXPECT_NEAR(h.lead_quartiles.hi, crossing, 8e-6);
}

TEST(PrecursorFeatures, AreCausalAndStayInTheirStick) {
  const SyntheticRun run = make_run({.events = 30});
  std::vector<double> x(run.t.size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = 2.0 * run.t[i] / 1e-6;  // 2 per us
  const StickSamples s = stick_samples(run.events, run.t);
  const std::vector<double> slope = causal_slope(s, x, 20e-6);
  const std::vector<double> detrended = running_median_detrended(s, on(s, x), 42e-6);
  const std::vector<double> since = time_since_last_slip(s, run.events);
  ASSERT_EQ(slope.size(), s.t.size());
  EXPECT_TRUE(std::isnan(detrended.front()));  // no past
  for (std::size_t j = 0; j < s.t.size(); ++j) {
    const bool stick_start = j == 0 || s.cycle[j - 1] != s.cycle[j];
    if (j >= 2 && s.cycle[j - 2] == s.cycle[j] && s.t[j] - s.t[j - 2] <= 20e-6) {
      EXPECT_NEAR(slope[j], 2e6, 1e-3) << j;
    }
    if (stick_start) {
      EXPECT_TRUE(std::isnan(slope[j])) << j;
    }
    // A rising line sits above the median of its past: ten samples 4 us apart, 22 us back.
    if (j >= 10 && s.t[j] - s.t[j - 10] < 41e-6) {
      EXPECT_NEAR(detrended[j], 2.0 * 22.0, 1e-6) << j;
    }
    if (s.cycle[j] == 0) {
      EXPECT_TRUE(std::isnan(since[j]));
    } else {
      EXPECT_DOUBLE_EQ(since[j], s.t[j] - run.events[s.cycle[j] - 1].t_end);
    }
  }
  EXPECT_THROW(causal_slope(s, std::vector<double>(3), 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace gsx::network
