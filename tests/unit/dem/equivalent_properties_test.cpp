#include "gsx/dem/equivalent_properties.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace gsx::dem {
namespace {

const Material kGlass{65e9, 0.25, 2900};

TEST(EquivalentProperties, PaperGlassMatchesLiggghts) {
  // notes/liggghts.md: Y* = 3.4667e10 Pa and G* = 7.4286e9 Pa for the paper's glass.
  EXPECT_NEAR(equivalent_youngs_modulus(kGlass, kGlass), 3.4667e10, 1e6);
  EXPECT_NEAR(equivalent_shear_modulus(kGlass, kGlass), 7.4286e9, 1e5);
}

TEST(EquivalentProperties, MixedMaterialsFollowThePaperFormulas) {
  const Material steel{200e9, 0.3, 7800};
  const double y = 1 / ((1 - 0.25 * 0.25) / 65e9 + (1 - 0.3 * 0.3) / 200e9);
  const double g = 1 / (2 * (2 - 0.25) * 1.25 / 65e9 + 2 * (2 - 0.3) * 1.3 / 200e9);
  EXPECT_DOUBLE_EQ(equivalent_youngs_modulus(kGlass, steel), y);
  EXPECT_DOUBLE_EQ(equivalent_shear_modulus(kGlass, steel), g);
  EXPECT_DOUBLE_EQ(equivalent_youngs_modulus(kGlass, steel),
                   equivalent_youngs_modulus(steel, kGlass));
}

TEST(EquivalentProperties, RadiusAndMass) {
  EXPECT_DOUBLE_EQ(equivalent_radius(2.0, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(equivalent_radius(1.0, 3.0), 0.75);
  EXPECT_DOUBLE_EQ(equivalent_mass(4.0, 4.0), 2.0);
}

TEST(EquivalentProperties, DampingPrefactor) {
  EXPECT_EQ(damping_prefactor(1.0), 0.0);
  const double e = 0.87;
  const double expected =
      -2 * std::sqrt(5.0 / 6.0) * std::log(e) /
      std::sqrt(std::log(e) * std::log(e) + std::numbers::pi * std::numbers::pi);
  EXPECT_DOUBLE_EQ(damping_prefactor(e), expected);
  EXPECT_GT(damping_prefactor(0.5), damping_prefactor(0.87));
}

}  // namespace
}  // namespace gsx::dem
