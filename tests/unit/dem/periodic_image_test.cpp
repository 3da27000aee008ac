// PeriodicImage (the branch-free minimum image) against the textbook one (shift by a period when
// |d| > L / 2): the same bits for every separation not within rounding of half a period, on
// periodic and other axes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "gsx/dem/box.hpp"

namespace gsx::dem {
namespace {

Vec3 textbook_minimum_image(const Box& box, Vec3 d) {
  for (int a = 0; a < 3; ++a) {
    if (!box.periodic[a]) continue;
    const double l = box.hi[a] - box.lo[a];
    if (d[a] > 0.5 * l) {
      d[a] -= l;
    } else if (d[a] < -0.5 * l) {
      d[a] += l;
    }
  }
  return d;
}

TEST(PeriodicImage, SameBitsAsTheTextbookMinimumImageAwayFromHalfAPeriod) {
  Box box;
  box.lo = Vec3(-1.3e-3, 0.0, -2e-4);
  box.hi = Vec3(2.1e-3, 1.7e-3, 4e-4);
  box.periodic = {true, false, true};
  const PeriodicImage image(box);
  const Vec3 length = box.length();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(-1.45, 1.45);
  int wrapped = 0;
  for (int k = 0; k < 100000; ++k) {
    Vec3 d;
    for (int a = 0; a < 3; ++a) d[a] = unit(rng) * length[a];
    bool near_half = false;
    for (int a = 0; a < 3; ++a)
      near_half = near_half || std::abs(std::abs(d[a]) - 0.5 * length[a]) < 1e-12 * length[a];
    if (near_half) continue;
    const Vec3 expected = textbook_minimum_image(box, d);
    const Vec3 got = image(d);
    for (int a = 0; a < 3; ++a) {
      ASSERT_EQ(std::signbit(got[a]), std::signbit(expected[a])) << k << " axis " << a;
      ASSERT_EQ(got[a], expected[a]) << k << " axis " << a;
    }
    wrapped += expected[0] != d[0];
  }
  EXPECT_GT(wrapped, 10000);  // the periodic axis really wraps in this sample
}

TEST(PeriodicImage, KeepsTheSignOfZero) {
  Box box;
  box.hi = Vec3(1.0, 1.0, 1.0);
  box.periodic = {true, true, false};
  const Vec3 got = PeriodicImage(box)(Vec3(-0.0, 0.0, -0.0));
  EXPECT_TRUE(std::signbit(got[0]));
  EXPECT_FALSE(std::signbit(got[1]));
  EXPECT_TRUE(std::signbit(got[2]));
}

}  // namespace
}  // namespace gsx::dem
