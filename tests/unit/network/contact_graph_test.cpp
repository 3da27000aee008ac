#include "gsx/network/contact_graph.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace gsx::network {
namespace {

TEST(ContactGraph, DropsPlateGrainsAndRenumbersNodes) {
  Snapshot s;
  s.particle_count = 5;
  s.is_plate = {0, 1, 0, 0, 1};
  s.contacts = {{0, 1}, {0, 2}, {3, 2}, {4, 3}, {2, 0}};
  const ContactGraph g = ContactGraph::from_snapshot(s);
  ASSERT_EQ(g.node_count(), 3u);
  EXPECT_EQ(std::vector<ParticleId>(g.particle_of_node().begin(), g.particle_of_node().end()),
            (std::vector<ParticleId>{0, 2, 3}));
  // Contacts 0-2 (listed twice) and 2-3; plate contacts are not edges.
  EXPECT_EQ(g.edge_count(), 2u);
  EXPECT_EQ(g.degree(0), 1u);
  EXPECT_EQ(g.degree(1), 2u);
  EXPECT_EQ(g.neighbours(1)[0], 0u);
  EXPECT_EQ(g.neighbours(1)[1], 2u);
}

TEST(ContactGraph, RejectsBadContacts) {
  Snapshot s;
  s.particle_count = 3;
  s.contacts = {{0, 3}};
  EXPECT_THROW(ContactGraph::from_snapshot(s), std::invalid_argument);
  s.contacts = {{1, 1}};
  EXPECT_THROW(ContactGraph::from_snapshot(s), std::invalid_argument);
  s.contacts = {{0, 1}};
  s.forces = {{}, {}};
  EXPECT_THROW(ContactGraph::from_snapshot(s), std::invalid_argument);
  s.forces.clear();
  s.is_plate = {0};
  EXPECT_THROW(ContactGraph::from_snapshot(s), std::invalid_argument);
}

}  // namespace
}  // namespace gsx::network
