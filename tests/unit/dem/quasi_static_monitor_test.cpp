#include "gsx/dem/quasi_static_monitor.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace gsx::dem {
namespace {

TEST(InertialNumber, PaperShearIsQuasiStatic) {
  // notes/stick-slip.md: 0.6 mm/s over a 1.5 mm layer, d = 120 um, 0.5 MPa, glass: ~7e-6.
  const double rate = 0.6e-3 / 1.5e-3;
  const double i = inertial_number(rate, 120e-6, 0.5e6, 2900);
  EXPECT_NEAR(i, rate * 120e-6 / std::sqrt(0.5e6 / 2900), 1e-18);
  EXPECT_LT(i, kQuasiStaticLimit);
}

TEST(QuasiStaticMonitor, ReportsLeavingAndReenteringOnce) {
  std::vector<RegimeChange> changes;
  QuasiStaticMonitor monitor([&](const RegimeChange& c) { changes.push_back(c); });
  monitor.update(1, 1e-8, 1e-4);
  monitor.update(2, 2e-8, 2e-3);  // leaves
  monitor.update(3, 3e-8, 5e-3);  // still out: no new report
  monitor.update(4, 4e-8, 1e-3);  // exactly the limit counts as quasi-static: re-enters
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_FALSE(changes[0].quasi_static);
  EXPECT_EQ(changes[0].step, 2u);
  EXPECT_DOUBLE_EQ(changes[0].inertial_number, 2e-3);
  EXPECT_TRUE(changes[1].quasi_static);
  EXPECT_EQ(changes[1].step, 4u);
  EXPECT_EQ(monitor.samples_above(), 2u);
  EXPECT_DOUBLE_EQ(monitor.max_inertial_number(), 5e-3);
  EXPECT_TRUE(monitor.quasi_static());
}

}  // namespace
}  // namespace gsx::dem
