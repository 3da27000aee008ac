// The AUC a signal adds to a logistic model of a baseline.
#include <gtest/gtest.h>

#include "gsx/network/precursor_skill.hpp"
#include "synthetic_epochs.hpp"

namespace gsx::network {
namespace {

using testing::make_run;
using testing::SyntheticRun;

struct Inputs {
  StickSamples samples;
  std::vector<double> ramp, noise;  // on the stick samples
};

// An informative ramp (over the last 200 us before each major onset, under noise) and plain noise.
Inputs inputs(const SyntheticRun& run) {
  const std::vector<double> ramp = testing::ramp_before_majors(run, 200e-6, 3.0);
  const std::vector<double> n = testing::noise(run.t.size(), 31);
  const std::vector<double> m = testing::noise(run.t.size(), 32);
  Inputs in{stick_samples(run.events, run.t), {}, {}};
  for (std::size_t i : in.samples.index) {
    in.ramp.push_back(ramp[i] + 0.5 * n[i]);
    in.noise.push_back(m[i]);
  }
  return in;
}

const PrecursorOptions kOptions{.horizons = {100e-6}, .bootstrap = 50};

TEST(PrecursorLogisticGain, AnInformativeSignalAddsToANoiseBase) {
  const SyntheticRun run = make_run({.events = 60});
  const Inputs in = inputs(run);
  const LogisticGain g =
      logistic_gain(in.samples, in.noise, in.ramp, run.events, run.major, kOptions).front();
  EXPECT_NEAR(g.auc_base, 0.5, 0.05);
  EXPECT_GT(g.auc_combined, 0.9);
  EXPECT_GT(g.delta, 0.2);
  EXPECT_GT(g.delta_band.lo, 0.2);
  EXPECT_LE(g.delta_band.lo, g.delta);
  EXPECT_GE(g.delta_band.hi, g.delta);
}

TEST(PrecursorLogisticGain, NoiseAddsNothingToAnInformativeBase) {
  const SyntheticRun run = make_run({.events = 60});
  const Inputs in = inputs(run);
  const LogisticGain g =
      logistic_gain(in.samples, in.ramp, in.noise, run.events, run.major, kOptions).front();
  EXPECT_GT(g.auc_base, 0.9);
  EXPECT_NEAR(g.delta, 0.0, 0.02);
  EXPECT_LT(g.delta_band.hi, 0.02);
  EXPECT_GT(g.delta_band.lo, -0.02);
}

TEST(PrecursorLogisticGain, LeavesOutNaNAndRefusesMismatchedInput) {
  const SyntheticRun run = make_run({.events = 60});
  Inputs in = inputs(run);
  const LogisticGain clean =
      logistic_gain(in.samples, in.noise, in.ramp, run.events, run.major, kOptions).front();
  in.ramp[10] = std::nan("");  // a sample without a value (a NaN feature) is left out
  const LogisticGain holed =
      logistic_gain(in.samples, in.noise, in.ramp, run.events, run.major, kOptions).front();
  EXPECT_FALSE(std::isnan(holed.delta));
  EXPECT_NEAR(holed.delta, clean.delta, 0.01);
  in.noise.pop_back();
  EXPECT_THROW(logistic_gain(in.samples, in.noise, in.ramp, run.events, run.major, kOptions),
               std::invalid_argument);
}

}  // namespace
}  // namespace gsx::network
