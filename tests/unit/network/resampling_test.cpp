// Wilson and percentile intervals, the normal quantile and the seeded resampler.
#include "gsx/network/resampling.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

namespace gsx::network {
namespace {

TEST(Resampling, WilsonIntervalMatchesKnownValues) {
  const Proportion half = wilson_interval(5, 10);
  EXPECT_DOUBLE_EQ(half.fraction, 0.5);
  EXPECT_NEAR(half.lo, 0.2366, 1e-4);
  EXPECT_NEAR(half.hi, 0.7634, 1e-4);
  const Proportion none = wilson_interval(0, 10);
  EXPECT_DOUBLE_EQ(none.lo, 0.0);
  EXPECT_NEAR(none.hi, 0.2775, 1e-4);
  const Proportion all = wilson_interval(10, 10);
  EXPECT_NEAR(all.lo, 0.7225, 1e-4);
  EXPECT_DOUBLE_EQ(all.hi, 1.0);
  EXPECT_NEAR(wilson_interval(5, 10, 0.99).lo, 0.18423, 1e-5);
  const Proportion empty = wilson_interval(0, 0);
  EXPECT_TRUE(std::isnan(empty.fraction));
  EXPECT_EQ(empty.lo, 0.0);
  EXPECT_EQ(empty.hi, 1.0);
}

TEST(Resampling, NormalQuantileToFullPrecision) {
  EXPECT_NEAR(two_sided_z(0.95), 1.959963985, 1e-9);
  EXPECT_NEAR(two_sided_z(0.99), 2.575829304, 1e-9);
  EXPECT_NEAR(normal_quantile(0.5), 0.0, 1e-15);
  EXPECT_NEAR(normal_quantile(1e-10), -6.361340902, 1e-8);  // the lower tail branch
  EXPECT_NEAR(normal_quantile(0.99), 2.326347874, 1e-9);    // the upper tail branch
  EXPECT_TRUE(std::isnan(normal_quantile(0.0)));
  EXPECT_TRUE(std::isnan(normal_quantile(1.0)));
}

TEST(Resampling, PercentileIntervalInterpolatesAndDropsNaN) {
  std::vector<double> values(100);
  std::iota(values.begin(), values.end(), 1.0);
  const Interval band = percentile_interval(values, 0.95);
  // Type 7: positions 0.025 * 99 and 0.975 * 99 between the order statistics 1..100.
  EXPECT_NEAR(band.lo, 3.475, 1e-12);
  EXPECT_NEAR(band.hi, 97.525, 1e-12);
  values.insert(values.begin() + 10, std::nan(""));
  values.push_back(std::nan(""));
  const Interval with_nan = percentile_interval(values, 0.95);
  EXPECT_NEAR(with_nan.lo, 3.475, 1e-12);
  EXPECT_NEAR(with_nan.hi, 97.525, 1e-12);
  const Interval empty = percentile_interval({std::nan("")}, 0.95);
  EXPECT_TRUE(std::isnan(empty.lo) && std::isnan(empty.hi));
  EXPECT_DOUBLE_EQ(quantile({3.0, 1.0, 2.0}, 0.5), 2.0);
}

TEST(Resampling, ResamplerIsSeededAndInRange) {
  Resampler a(7), b(7), c(8);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const double u = a.uniform();
    EXPECT_EQ(u, b.uniform());
    differs = differs || u != c.uniform();
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
    const std::size_t k = a.index(13);
    EXPECT_EQ(k, b.index(13));
    c.index(13);
    EXPECT_LT(k, 13u);
  }
  EXPECT_TRUE(differs);
  const std::vector<double> m = a.multiplicities(50);
  EXPECT_EQ(m, b.multiplicities(50));
  EXPECT_DOUBLE_EQ(std::accumulate(m.begin(), m.end(), 0.0), 50.0);
}

}  // namespace
}  // namespace gsx::network
