// The layer's file formats: the time series' columns are the time_series table's, a snapshot
// reads back bit for bit (version 2) and version 1 files still read.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "layer/snapshot_file.hpp"
#include "layer/time_series.hpp"
#include "store/results_store.hpp"
#include "util/atomic_file.hpp"
#include "util/tsv.hpp"

namespace gsx::layer {
namespace {

namespace fs = std::filesystem;

dem::LayerSnapshot two_grains_on_a_plate() {
  dem::LayerSnapshot s;
  s.step = 42;
  s.time = 1.0 / 3.0;
  s.shear_displacement = 2e-6 / 3.0;
  s.grain_count = 2;
  s.position = {{0.1, 0.2, 0.3}, {1.0 / 7.0, 0.25, 0.5}, {0.1, -1e-4, 0.3}};
  s.radius = {6e-5, 5.5e-5, 7e-5};
  s.velocity = {{1e-3, 0, -2e-3}, {0, 0, 0}, {0.6e-3, 0, 0}};
  s.angular_velocity = {{0, 1.5, 0}, {0, 0, 0}, {0, 0, 0}};
  s.body = {-1, -1, 0};
  dem::ContactRecord c;
  c.i = 0;
  c.j = 1;
  c.overlap = 1.0 / 3e7;
  c.fn = 0.1 / 3.0;
  c.ft = 0.01;
  c.kn = 1e5 / 7.0;
  c.kt = 9e4;
  dem::ContactRecord wall = c;
  wall.j = -1;  // a z wall: not in the file
  dem::ContactRecord plate = c;
  plate.i = 2;
  plate.j = 0;
  s.contacts = {c, wall, plate};
  return s;
}

class LayerFiles : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("gsx_layer_files_" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
};

TEST_F(LayerFiles, ASnapshotReadsBackBitForBit) {
  const dem::LayerSnapshot s = two_grains_on_a_plate();
  util::write_file_atomically(dir / "s.tsv", format_snapshot(s));
  const SnapshotData d = read_snapshot(dir / "s.tsv");
  EXPECT_EQ(d.step, 42u);
  EXPECT_EQ(d.time, s.time);
  EXPECT_EQ(d.shear_displacement, s.shear_displacement);
  EXPECT_EQ(d.grain_count, 2u);
  ASSERT_EQ(d.position.size(), 3u);
  for (std::size_t p = 0; p < 3; ++p) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(d.position[p][k], s.position[p][k]);
      EXPECT_EQ(d.velocity[p][k], s.velocity[p][k]);
      EXPECT_EQ(d.angular_velocity[p][k], s.angular_velocity[p][k]);
    }
    EXPECT_EQ(d.radius[p], s.radius[p]);
  }
  EXPECT_EQ(d.network.is_plate, (std::vector<std::uint8_t>{0, 0, 1}));
  ASSERT_EQ(d.network.contacts.size(), 2u);  // the wall contact is left out
  EXPECT_EQ(d.network.contacts[1].i, 2u);
  EXPECT_EQ(d.overlap[0], 1.0 / 3e7);
  EXPECT_EQ(d.network.forces[0].fn, 0.1 / 3.0);
  EXPECT_EQ(d.network.forces[0].kn, 1e5 / 7.0);
}

TEST_F(LayerFiles, VersionOneSnapshotsStillRead) {
  util::write_file_atomically(dir / "v1.tsv",
                              "gsx-snapshot\t1\t7\t0.5\t1e-06\t2\t2\t1\n"
                              "0\t0\t0\t6e-05\t-1\n1e-4\t0\t0\t6e-05\t-1\n"
                              "0\t1\t0.5\t0.1\t1000\t900\n");
  const SnapshotData d = read_snapshot(dir / "v1.tsv");
  EXPECT_EQ(d.step, 7u);
  EXPECT_EQ(d.network.forces.at(0).kt, 900);
  EXPECT_EQ(d.overlap.at(0), 0.0);
  EXPECT_EQ(d.velocity.at(1)[0], 0.0);
}

TEST_F(LayerFiles, BrokenSnapshotsNameTheFileAndTheFault) {
  util::write_file_atomically(dir / "cut.tsv",
                              format_snapshot(two_grains_on_a_plate()).substr(0, 90));
  try {
    read_snapshot(dir / "cut.tsv");
    FAIL() << "a truncated snapshot was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cut.tsv"), std::string::npos) << e.what();
  }
  util::write_file_atomically(dir / "other.tsv", "id,x\n0,1\n");
  EXPECT_THROW(read_snapshot(dir / "other.tsv"), std::runtime_error);
}

TEST_F(LayerFiles, TheTimeSeriesColumnsAreTheTablesAndItsRowsIngest) {
  dem::LayerSample sample;
  sample.step = 100;
  sample.time = 2.5;
  sample.phase = dem::LayerPhase::kShearing;
  sample.mu = 0.3;
  sample.plate_velocity_x = 6e-3;
  {
    TimeSeriesWriter writer(dir / "time_series.tsv");
    writer.write(sample, 0.5);
    writer.sync();
  }
  const util::TsvTable table = util::read_tsv(dir / "time_series.tsv");
  ASSERT_EQ(table.rows.size(), 1u);
  EXPECT_EQ(table.rows[0][table.column("phase")], "shearing");
  EXPECT_EQ(table.numbers("time")[0], 2.0);
  auto store = store::ResultsStore::open_for_writing(dir / "gsx.sqlite");
  store.database().execute(
      "INSERT INTO stages (stage_key, kind, params_json, physics_version, threads, status) "
      "VALUES ('k', 'shear', '{}', 'v', 1, 'done')");
  EXPECT_EQ(store::ingest_table_rows(store.database(), "time_series", "k", dir / "time_series.tsv"),
            1u);
}

}  // namespace
}  // namespace gsx::layer
