// A LIGGGHTS layer read as gsx's (liggghts/dump_layer.hpp), on two timesteps written by hand:
// the plates told apart by height, gsx's particle order, the top plate's forces as stresses and
// mu, the thickness and porosity, z-bar, and the top plate followed through the periodic x
// boundary. tests/integration/liggghts_dumps_test.py imports real LIGGGHTS runs.
#include "liggghts/dump_layer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "layer/time_series.hpp"
#include "network_io/input_error.hpp"

namespace gsx::liggghts {
namespace {

using network_io::DumpFrame;

DumpFrame atoms_at(std::uint64_t step, double top_x) {
  DumpFrame f;
  f.timestep = step;
  f.columns = {"id", "type", "x", "y", "z", "radius"};
  // Two gouge grains (type 1) at y = 0.5 mm, a plate grain (type 2) below and one above.
  f.values = {5, 1, 0.5e-3, 0.5e-3,  0.5e-3, 1e-4,  //
              2, 1, 0.3e-3, 0.5e-3,  0.5e-3, 1e-4,  //
              1, 2, 0.5e-3, 0.32e-3, 0.5e-3, 1e-4,  //
              9, 2, top_x,  0.68e-3, 0.5e-3, 1e-4};
  f.bounds = {{{0, 1e-3}, {-1e-3, 2e-3}, {0, 1e-3}}};
  f.periodic = {true, false, true};
  f.first_line = 10;
  return f;
}

DumpFrame contacts_at(std::uint64_t step) {
  DumpFrame f;
  f.timestep = step;
  f.columns.assign(7, "c_c[k]");
  // id1 id2 periodic-flag, the force on id1, delta
  f.values = {9, 5, 0, -0.2, 0.5,  0, 1e-6,  // on the top plate: (-0.2, 0.5)
              2, 9, 0, 0.1,  -0.3, 0, 1e-6,  // on the top plate: (-0.1, 0.3)
              1, 5, 0, 0,    -0.4, 0, 1e-6,  // the bottom plate
              2, 5, 0, 0.05, 0,    0, 1e-6,  // gouge-gouge
              2, 1, 0, 0,    0,    0, 0};    // listed, not touching: left out
  f.first_line = 10;
  return f;
}

// The tab-separated fields of one line (its newline dropped).
std::vector<std::string> fields(std::string line) {
  if (!line.empty() && line.back() == '\n') line.pop_back();
  std::vector<std::string> out(1);
  for (const char c : line) {
    if (c == '\t') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

DumpLayerReader reader() {
  const auto layout = network_io::pair_gran_local_columns({"id", "force", "delta"}, 7);
  return DumpLayerReader({{1}, {65e9, 0.25, 2650}, 1e-6, 1e6, 0.01}, layout);
}

TEST(DumpLayer, PlatesByHeightInGsxOrderAndTheTopPlatesForcesAsStresses) {
  auto r = reader();
  const DumpLayerFrame frame =
      r.read(atoms_at(200, 0.95e-3), "atoms.dump", contacts_at(200), "contacts.dump");
  const auto& s = frame.snapshot;
  EXPECT_EQ(s.grain_count, 2u);
  EXPECT_EQ(s.body, (std::vector<std::int32_t>{-1, -1, 0, 1}));  // ids 2, 5, 1, 9
  EXPECT_DOUBLE_EQ(s.position[0].x(), 0.3e-3);
  ASSERT_EQ(s.contacts.size(), 4u);  // the pair without overlap left out
  EXPECT_EQ(s.contacts[0].i, 3);     // atom 9
  EXPECT_EQ(s.contacts[0].j, 1);     // atom 5
  EXPECT_EQ(s.contacts[0].overlap, 1e-6);
  EXPECT_GT(s.contacts[0].kn, 0);

  const auto& m = frame.sample;
  EXPECT_EQ(m.time, 0.0);
  EXPECT_NEAR(m.normal_force, 0.8, 1e-15);
  EXPECT_NEAR(m.shear_force, 0.3, 1e-15);
  EXPECT_NEAR(m.normal_stress, 0.8 / 1e-6, 1e-6);
  EXPECT_NEAR(m.mu, 0.3 / (1e6 * 1e-6), 1e-12);  // tau over the applied 1 MPa
  EXPECT_NEAR(m.thickness, 0.36e-3, 1e-15);
  const double gouge = 2 * 4.0 / 3.0 * std::numbers::pi * 1e-12;
  EXPECT_NEAR(m.porosity, 1 - gouge / (1e-6 * (0.36e-3 - 2e-4)), 1e-12);
  EXPECT_DOUBLE_EQ(m.coordination, 1.0);  // one gouge-gouge contact, two grains
  EXPECT_EQ(m.kinetic_energy, 0.0);       // no velocities in the dump

  // No vx vy vz: the plate's velocity is NULL, not zero; the drive's displacement always is.
  const auto names = fields(layer::time_series_header());
  const auto row = fields(time_series_row(frame));
  ASSERT_EQ(row.size(), names.size());
  const auto field = [&](const std::string& name) {
    return row[static_cast<std::size_t>(std::find(names.begin(), names.end(), name) -
                                        names.begin())];
  };
  EXPECT_EQ(field("plate_velocity_x"), "");
  EXPECT_EQ(field("drive_displacement"), "");
  EXPECT_EQ(field("phase"), "shearing");
  EXPECT_EQ(field("step"), "200");
}

TEST(DumpLayer, TheTopPlateIsFollowedThroughThePeriodicBoundary) {
  auto r = reader();
  r.read(atoms_at(200, 0.95e-3), "atoms.dump", contacts_at(200), "contacts.dump");
  // 0.1 mm later the plate grain is at x = 0.05 mm, across the boundary.
  const DumpLayerFrame later =
      r.read(atoms_at(300, 0.05e-3), "atoms.dump", contacts_at(300), "contacts.dump");
  EXPECT_NEAR(later.sample.shear_displacement, 0.1e-3, 1e-15);
  EXPECT_NEAR(later.sample.time, 100 * 1e-6, 1e-18);
  EXPECT_EQ(later.snapshot.shear_displacement, later.sample.shear_displacement);
}

TEST(DumpLayer, ALayerWithoutATopPlateOrWithoutForcesIsRefused) {
  auto r = reader();
  DumpFrame atoms = atoms_at(0, 0.95e-3);
  atoms.values[3 * 6 + 3] = 0.1e-3;  // atom 9 below the gouge too
  EXPECT_THROW(r.read(atoms, "atoms.dump", contacts_at(0), "contacts.dump"),
               network_io::InputError);
  const auto no_force = network_io::pair_gran_local_columns({"id", "delta"}, 4);
  EXPECT_THROW(DumpLayerReader({{1}, {65e9, 0.25, 2650}, 1e-6, 1e6, 0.01}, no_force),
               std::invalid_argument);
}

}  // namespace
}  // namespace gsx::liggghts
