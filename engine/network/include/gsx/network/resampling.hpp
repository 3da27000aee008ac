#pragma once
// Small statistical tools shared by the event statistics: binomial intervals, percentile
// intervals, quantiles and a seeded resampler whose draws are the same with every standard
// library (std:: distributions are not: their algorithms are unspecified).
#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace gsx::network {

// The value of a statistic that is not defined (no data, or too few).
inline constexpr double kUndefined = std::numeric_limits<double>::quiet_NaN();

struct Proportion {
  std::size_t successes = 0;
  std::size_t trials = 0;
  double fraction = kUndefined;  // successes / trials
  double lo = 0.0;               // Wilson score interval
  double hi = 1.0;
};

// Wilson score interval at the given two-sided confidence; trials 0 -> fraction NaN, [0, 1].
Proportion wilson_interval(std::size_t successes, std::size_t trials, double confidence = 0.95);

struct Interval {
  double lo = kUndefined;
  double hi = kUndefined;
};

// Quantile p in [0, 1] by linear interpolation between order statistics (Hyndman-Fan type 7, the
// default of R and numpy). NaN values are dropped; none left -> NaN.
double quantile(std::vector<double> values, double p);

// [quantile((1 - c)/2), quantile((1 + c)/2)] of the values: the percentile bootstrap
// interval when `values` are bootstrap replicates. NaN values are dropped; empty -> NaNs.
Interval percentile_interval(std::vector<double> values, double confidence);

// Inverse of the standard normal CDF, p in (0, 1) (NaN outside); full double precision.
double normal_quantile(double p);
// z with P(|Z| < z) = confidence: 1.959963985 for 0.95.
double two_sided_z(double confidence);

// Seeded draws for bootstraps and null models; bitwise reproducible across platforms.
class Resampler {
 public:
  explicit Resampler(std::uint64_t seed) : rng_(seed) {}
  // Uniform in [0, n), n > 0. The modulo bias, n / 2^64, is negligible for any n used here.
  std::size_t index(std::size_t n) { return static_cast<std::size_t>(rng_() % n); }
  // Uniform in [0, 1), on the grid of 2^-53.
  double uniform() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }
  // One bootstrap replicate of n units: how often each unit is drawn in n draws with replacement.
  std::vector<double> multiplicities(std::size_t n);

 private:
  std::mt19937_64 rng_;
};

}  // namespace gsx::network
