// Per-particle and per-snapshot measures on snapshots small enough to check by hand.
#include "gsx/network/measures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <gsx/network/coordination.hpp>

namespace gsx::network {
namespace {

// Particles 0-5 and 7 are gouge, 6 a plate grain. Contacts: a star 0-1, 0-2, 0-3, a separate
// pair 4-5, and 3-6 with the plate; particle 7 touches nothing.
Snapshot small_snapshot() {
  Snapshot s;
  s.particle_count = 8;
  s.is_plate = {0, 0, 0, 0, 0, 0, 1, 0};
  s.contacts = {{0, 1}, {0, 2}, {0, 3}, {4, 5}, {3, 6}};
  s.forces = {{2.0, 1.0, 4.0, 2.0},
              {1.0, 0.0, 1.0, 0.0},
              {3.0, 3.0, 9.0, 9.0},
              {1.0, 1.0, 1.0, 1.0},
              {2.0, 0.0, 2.0, 1.0}};
  return s;
}

TEST(Measures, PotentialEnergySharesEachContactEvenly) {
  const Snapshot s = small_snapshot();
  const ContactGraph g = ContactGraph::from_snapshot(s);
  const std::vector<double> pe = potential_energy(s, g);
  // Contact energies: 4/4 + 1/2 = 1.5; 1; 1 + 1 = 2; 1 + 1 = 2; plate contact 4/2 = 2.
  ASSERT_EQ(pe.size(), 7u);  // particle 7 is a gouge particle without contacts
  EXPECT_DOUBLE_EQ(pe[0], 0.5 * (1.5 + 1.0 + 2.0));
  EXPECT_DOUBLE_EQ(pe[1], 0.75);
  EXPECT_DOUBLE_EQ(pe[2], 0.5);
  EXPECT_DOUBLE_EQ(pe[3], 0.5 * (2.0 + 2.0));
  EXPECT_DOUBLE_EQ(pe[4], 1.0);
  EXPECT_DOUBLE_EQ(pe[5], 1.0);
  EXPECT_DOUBLE_EQ(pe[6], 0.0);
}

TEST(Measures, RejectsNonPositiveStiffness) {
  Snapshot s = small_snapshot();
  s.forces[1].kn = 0.0;
  EXPECT_THROW(potential_energy(s, ContactGraph::from_snapshot(s)), std::invalid_argument);
}

TEST(Measures, SummaryOfStarPairAndRattler) {
  const SnapshotAnalysis a = analyze_snapshot(small_snapshot());
  const SnapshotSummary& m = a.summary;
  // Nodes: particles 0-5 and 7. N = 7, 15 unordered pairs of others for each node.
  ASSERT_EQ(m.nodes, 7u);
  EXPECT_EQ(m.contacts, 4u);
  // The star centre lies between 3 pairs of leaves: b = 3/15; everything else 0.
  EXPECT_DOUBLE_EQ(a.particles.b[0], 3.0 / 15.0);
  EXPECT_DOUBLE_EQ(m.b_max, 3.0 / 15.0);
  EXPECT_DOUBLE_EQ(m.b_mean, 3.0 / 15.0 / 7.0);
  EXPECT_EQ(a.particles.z, (std::vector<std::uint32_t>{3, 1, 1, 1, 1, 1, 0}));
  EXPECT_DOUBLE_EQ(m.z_mean, 8.0 / 7.0);
  EXPECT_DOUBLE_EQ(m.rattler_fraction_z_below_2, 6.0 / 7.0);
  EXPECT_DOUBLE_EQ(m.rattler_fraction_z0, 1.0 / 7.0);
  EXPECT_EQ(m.components, 3u);
  EXPECT_EQ(m.largest_component, 4u);
  // Ordered reachable pairs: star 12 (6 at 1 hop, 6 at 2), pair 2 at 1 hop: 20 hops / 14.
  EXPECT_DOUBLE_EQ(m.mean_path_length, 20.0 / 14.0);
  EXPECT_TRUE(m.has_pe);
  EXPECT_DOUBLE_EQ(m.pe_total, 2.25 + 0.75 + 0.5 + 2.0 + 1.0 + 1.0);
  // Quantile 0.999 of six zeros and 0.2 interpolates between the top two order statistics.
  EXPECT_DOUBLE_EQ(m.b_quantiles[1], 0.0);
  EXPECT_NEAR(m.b_quantiles[4], (0.999 * 6.0 - 5.0) * 0.2, 1e-12);
}

TEST(Measures, CcdfOnFixedGrid) {
  const std::vector<double> grid = ccdf_grid();
  ASSERT_EQ(grid.size(), 81u);
  EXPECT_DOUBLE_EQ(grid.front(), 1e-8);
  EXPECT_DOUBLE_EQ(grid.back(), 1.0);
  const std::vector<double> c = ccdf({0.0, 1e-3, 1e-3, 0.5}, grid);
  EXPECT_DOUBLE_EQ(c.front(), 0.75);  // three values >= 1e-8
  EXPECT_DOUBLE_EQ(c[50], 0.75);      // 1e-3
  EXPECT_DOUBLE_EQ(c[51], 0.25);      // just above 1e-3
  EXPECT_DOUBLE_EQ(c.back(), 0.0);
}

TEST(Measures, NoForcesNoPe) {
  Snapshot s = small_snapshot();
  s.forces.clear();
  const SnapshotAnalysis a = analyze_snapshot(s);
  EXPECT_FALSE(a.summary.has_pe);
  EXPECT_TRUE(a.particles.pe.empty());
}

// b-bar in parts: on a random graph with a giant component and rattlers, the exact betweenness's
// mean equals connected_fraction x (l - 1)/(N - 2) once the small components are cut off, and
// b_mean_giant is the b-bar of the giant component analysed alone.
TEST(Measures, BbarSplitsIntoConnectedFractionAndPathLength) {
  Snapshot s;
  s.particle_count = 40;
  // A 6 x 5 grid (nodes 0-29) with a diagonal or two, then 10 isolated rattlers (30-39).
  for (ParticleId r = 0; r < 6; ++r) {
    for (ParticleId c = 0; c < 5; ++c) {
      const ParticleId v = 5 * r + c;
      if (c + 1 < 5) s.contacts.push_back({v, v + 1});
      if (r + 1 < 6) s.contacts.push_back({v, v + 5});
    }
  }
  s.contacts.push_back({0, 6});
  s.contacts.push_back({13, 19});
  const SnapshotSummary all = analyze_snapshot(s).summary;
  ASSERT_EQ(all.largest_component, 30u);
  EXPECT_DOUBLE_EQ(all.connected_fraction, 30.0 * 29.0 / (40.0 * 39.0));
  EXPECT_NEAR(all.b_mean, all.connected_fraction * (all.mean_path_length - 1) / 38.0,
              1e-12 * all.b_mean);
  Snapshot giant = s;
  giant.particle_count = 30;
  const SnapshotSummary alone = analyze_snapshot(giant).summary;
  EXPECT_DOUBLE_EQ(alone.connected_fraction, 1.0);
  EXPECT_NEAR(all.b_mean_giant, alone.b_mean, 1e-12 * alone.b_mean);
}

// The coordination variants on the star, pair and rattler: Thornton's (2C - N1)/(N - N0 - N1)
// keeps only the star's centre (2 x 4 - 5 ends of z = 1 grains over 7 - 1 - 5 grains); the
// load-bearing contacts are those above 0.1 of the mean f_n of the gouge contacts (all four).
TEST(Measures, CoordinationWithoutRattlersAndOfLoadBearingContacts) {
  Snapshot s = small_snapshot();
  SnapshotSummary m = analyze_snapshot(s).summary;
  EXPECT_DOUBLE_EQ(m.z_non_rattler, (8.0 - 5.0) / 1.0);
  EXPECT_DOUBLE_EQ(m.z_load_bearing, 8.0 / 7.0);
  s.forces[3].fn = 0.1;  // mean f_n 1.525: the pair 4-5 carries less than a tenth of it
  m = analyze_snapshot(s).summary;
  EXPECT_DOUBLE_EQ(m.z_load_bearing, 6.0 / 7.0);
  s.contacts.push_back({1, 0});  // listed twice: still one contact
  s.forces.push_back({100.0, 0.0, 1.0, 1.0});
  EXPECT_DOUBLE_EQ(analyze_snapshot(s).summary.z_load_bearing, 6.0 / 7.0);
  const ContactGraph g = ContactGraph::from_snapshot(s);
  const std::vector<std::uint8_t> centre_and_pair{1, 0, 0, 0, 1, 1, 0};
  EXPECT_DOUBLE_EQ(mean_degree(g, centre_and_pair), 5.0 / 3.0);
  EXPECT_THROW(mean_degree(g, std::vector<std::uint8_t>(3, 1)), std::invalid_argument);
}

}  // namespace
}  // namespace gsx::network
