#include "gsx/dem/packing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "gsx/dem/packing_random.hpp"
#include "gsx/dem/plate_grains.hpp"

namespace gsx::dem {
namespace {

PackingParams layer_box(std::size_t count) {
  PackingParams p;
  p.count = count;
  p.lo = {0, 0, 0};
  p.hi = {2e-3, 3e-3, 0.8e-3};
  p.periodic = {true, false, false};
  p.seed = 42;
  return p;
}

TEST(PackingRandom, MatchesReferenceXoshiro256StarStar) {
  // xoshiro256** seeded with splitmix64(0): the first outputs of the reference implementation.
  PackingRandom r(0);
  EXPECT_EQ(r.next(), 0x99ec5f36cb75f2b4ULL);
  EXPECT_EQ(r.next(), 0xbf6e1f784956452aULL);
}

TEST(PackingRandom, UniformStaysInUnitInterval) {
  PackingRandom r(7);
  double sum = 0;
  for (int i = 0; i < 100000; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / 100000, 0.5, 0.005);
}

TEST(Packing, PlacesEverySphereWithoutOverlapInsideTheBox) {
  const PackingParams p = layer_box(1200);
  const SpherePacking s = generate_packing(p);
  ASSERT_EQ(s.positions.size(), p.count);
  const double lx = p.hi.x() - p.lo.x();
  for (std::size_t i = 0; i < p.count; ++i) {
    const double r = s.radii[i];
    EXPECT_GE(2 * r, p.d_min);
    EXPECT_LE(2 * r, p.d_max);
    EXPECT_GE(s.positions[i].y() - r, p.lo.y());
    EXPECT_LE(s.positions[i].y() + r, p.hi.y());
    EXPECT_GE(s.positions[i].z() - r, p.lo.z());
    EXPECT_LE(s.positions[i].z() + r, p.hi.z());
    for (std::size_t j = 0; j < i; ++j) {
      Eigen::Vector3d d = s.positions[i] - s.positions[j];
      d.x() -= lx * std::round(d.x() / lx);
      ASSERT_GE(d.norm(), r + s.radii[j]) << i << " overlaps " << j;
    }
  }
}

TEST(Packing, DiametersAreUniform) {
  const SpherePacking s = generate_packing(layer_box(1200));
  double mean = 0;
  for (double r : s.radii) mean += 2 * r;
  mean /= static_cast<double>(s.radii.size());
  // Uniform on [90, 150] um: mean 120 um, standard error 17.3 / sqrt(1200) = 0.5 um.
  EXPECT_NEAR(mean, 120e-6, 2e-6);
}

TEST(Packing, SameSeedSameBitsOtherSeedOtherPacking) {
  const SpherePacking a = generate_packing(layer_box(500));
  const SpherePacking b = generate_packing(layer_box(500));
  PackingParams other = layer_box(500);
  other.seed = 43;
  const SpherePacking c = generate_packing(other);
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.radii, b.radii);
  EXPECT_NE(a.positions[0], c.positions[0]);
}

TEST(Packing, RefusesBadInputNamingTheField) {
  PackingParams p = layer_box(0);
  EXPECT_THROW(
      {
        try {
          generate_packing(p);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("packing.count"), std::string::npos);
          throw;
        }
      },
      std::invalid_argument);
  p = layer_box(10);
  p.d_max = 80e-6;
  EXPECT_THROW(generate_packing(p), std::invalid_argument);
  // 20000 spheres would fill this box beyond what random placement reaches.
  EXPECT_THROW(generate_packing(layer_box(20000)), std::invalid_argument);
}

TEST(Packing, MeanSphereVolumeMatchesTheUniformDiameterIntegral) {
  // pi/6 (150^4 - 90^4) / (4 * 60) um^3 = 9.6133e5 um^3.
  EXPECT_NEAR(mean_sphere_volume(90e-6, 150e-6), 9.61327e-13, 1e-18);
  EXPECT_DOUBLE_EQ(mean_sphere_volume(1.0, 1.0), std::acos(-1.0) / 6.0);
}

TEST(PlateGrains, TileThePlaneSeamlesslyWithNarrowGaps) {
  PlateGrainLayout layout;
  layout.length_x = 11e-3;
  layout.depth_z = 0.8e-3;
  layout.y = 1e-3;
  const SpherePacking g = make_plate_grains(layout);
  // 92 columns of 120 um; rows at z = 75 .. 725 um, 6 of them 130 um apart.
  ASSERT_EQ(g.positions.size(), 92u * 6u);
  const double dx = 11e-3 / 92;
  for (std::size_t i = 0; i < g.positions.size(); ++i) {
    EXPECT_EQ(g.positions[i].y(), 1e-3);
    EXPECT_GE(g.positions[i].z() - g.radii[i], 0.0);
    EXPECT_LE(g.positions[i].z() + g.radii[i], layout.depth_z);
    EXPECT_GE(2 * g.radii[i], layout.d_min);
    EXPECT_LE(2 * g.radii[i], layout.d_max);
  }
  // The first and last columns are one spacing apart across the periodic face.
  EXPECT_NEAR(g.positions.front().x() + 11e-3 - g.positions.back().x(), dx, 1e-15);
  // The widest hole, in the middle of four grains, is narrower than the smallest gouge grain.
  const double dz = g.positions[1].z() - g.positions[0].z();
  EXPECT_NEAR(dz, 130e-6, 1e-12);
  EXPECT_LT(std::hypot(dx / 2, dz / 2) - layout.d_min / 2, layout.d_min / 2);
}

}  // namespace
}  // namespace gsx::dem
