// The claims statistics of a run (stages/claims_statistics.hpp) on a synthetic stick-slip run:
// events classed by their drop, only the steady part used, b-bar's spike in the major slips
// found against its null, the tables written with a row per class and signal. The statistics
// themselves are tested in tests/unit/network (epoch_statistics, stick_trend, precursor_skill).
#include "stages/claims_statistics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../network/synthetic_signals.hpp"
#include "stages/claims_tables.hpp"

namespace gsx::stages {
namespace {

// mu, h, z-bar every 1 ms with their snapshots at the same times; b-bar doubles inside every
// slip (synthetic_signals.hpp), ln(l - 1) carries the spike, f_conn stays put. The shear
// displacement reaches strain 0.3 at a third of the run.
RunSignals synthetic_run(const network::testing::StickSlip& s) {
  RunSignals r;
  r.t = s.t;
  r.mu = s.mu;
  r.z_mean = s.z_mean;
  const double h = 1e-3;
  const double end = s.t.back();
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    r.thickness.push_back(h);
    r.normal_stress.push_back(5e5);
    r.shear_displacement.push_back(0.9 * h * s.t[i] / end);
  }
  r.snapshot_t = s.t;
  r.b_mean = s.b_mean;
  for (const double b : s.b_mean) {
    r.mean_path_length.push_back(1.0 + b / 3e-3 * 12.0);
    r.connected_fraction.push_back(0.9);
  }
  r.snapshot_z_mean = s.z_mean;
  r.z_bulk = s.z_mean;
  r.z_load_bearing = s.z_mean;
  r.z_non_rattler = s.z_mean;
  return r;
}

TEST(ClaimsStatistics, ClassesTheEventsAndTestsTheSteadyPartOnly) {
  // 30 cycles of a 20-ms stick and a 4-ms slip, drops alternating 0.05 (major) and 0.015 (micro).
  const auto s = network::testing::stick_slip(30, 20, 4, 0.02, {0.05, 0.015}, 1e-4, 3);
  const RunSignals run = synthetic_run(s);
  const auto events = network::detect_slip_events(run.t, run.mu, {.min_drop = 0.01});
  ASSERT_EQ(events.size(), 30u);
  ClaimsOptions options;
  options.steady_strain = 0.3;
  options.epoch.margin = 8e-3;
  options.epoch.bin_width = 1e-3;
  options.trend.bootstrap = options.epoch.bootstrap = options.precursor.bootstrap = 50;
  options.precursor.horizons = {5e-3};
  const ClaimsStatistics claims = claims_statistics(run, events, options);
  ASSERT_EQ(claims.event_classes.size(), 30u);
  for (std::size_t k = 0; k < events.size(); ++k) {
    EXPECT_EQ(claims.event_classes[k], events[k].drop() >= 0.04 ? "major" : "micro") << k;
  }
  const auto epoch = [&](const std::string& cls, const std::string& signal) {
    const auto it = std::find_if(claims.epochs.begin(), claims.epochs.end(), [&](const auto& e) {
      return e.event_class == cls && e.signal == signal;
    });
    EXPECT_NE(it, claims.epochs.end()) << cls << " " << signal;
    return *it;
  };
  // Only the events from strain 0.3 on (a third of the run): 20 of the 30, alternating.
  const ClassEpochs major = epoch("major", "b_mean");
  EXPECT_EQ(major.events.size(), 10u);
  for (const std::size_t k : major.events) EXPECT_GE(events[k].t_start, s.t.back() / 3.0) << k;
  // b-bar doubles inside every slip: every scored event has S > 0, far above its null.
  EXPECT_EQ(major.result.positive.fraction, 1.0);
  EXPECT_GT(major.result.positive.lo, major.result.null_positive.hi);
  EXPECT_EQ(epoch("all", "b_mean").events.size(), 20u);
  EXPECT_GT(epoch("major", "ln_path").result.mean_s_scaled, 0.0);
  EXPECT_FALSE(std::any_of(claims.epochs.begin(), claims.epochs.end(),
                           [](const auto& e) { return e.event_class == "intermediate"; }));
  // One precursor row per score, one horizon each, and a gain over mu for all but mu.
  ASSERT_EQ(claims.precursors.size(), 6u);
  for (const PrecursorRow& row : claims.precursors) {
    EXPECT_EQ(row.skill.size(), 1u) << row.score;
    EXPECT_EQ(row.gain.size(), row.score == "mu" ? 0u : 1u) << row.score;
  }
  // The tables: a header and a row per class and signal; undefined values empty, never "nan".
  const std::string statistics = epoch_statistics_tsv(claims);
  EXPECT_EQ(std::count(statistics.begin(), statistics.end(), '\n'), 1 + 3 * 9);
  for (const std::string& text :
       {statistics, slip_event_scores_tsv(claims), epoch_profiles_tsv(claims),
        stick_trends_tsv(claims), precursor_skill_tsv(claims), precursor_roc_tsv(claims)}) {
    EXPECT_EQ(text.find("nan"), std::string::npos);
    EXPECT_EQ(text.find("inf"), std::string::npos);
  }
}

TEST(ClaimsStatistics, EventClassesFollowTheThresholds) {
  ClaimsOptions options;
  options.major_mu_drop = 0.04;
  options.micro_mu_drop = 0.02;
  EXPECT_EQ(event_class(0.04, options), "major");
  EXPECT_EQ(event_class(0.039, options), "intermediate");
  EXPECT_EQ(event_class(0.02, options), "intermediate");
  EXPECT_EQ(event_class(0.0199, options), "micro");
}

}  // namespace
}  // namespace gsx::stages
