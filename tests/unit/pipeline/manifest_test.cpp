#include "stages/manifest.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "util/atomic_file.hpp"
#include "util/sha256.hpp"

namespace gsx::stages {
namespace {

namespace fs = std::filesystem;

TEST(Manifest, RoundTripsAndRefusesAMalformedOne) {
  const fs::path dir = fs::temp_directory_path() / ("gsx_manifest_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  util::write_file_atomically(dir / "a.txt", "hello");
  Manifest m;
  m.stage_key = "k";
  m.kind = "pack";
  m.artifacts = {{"a.txt", util::sha256_hex("hello"), 5}};
  m.tables = {{"time_series", "a.txt"}};
  m.worker.host = "h";
  m.worker.wall_seconds = 1.5;
  EXPECT_FALSE(read_manifest(dir).has_value());
  write_manifest(dir, m);
  const auto back = read_manifest(dir);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->artifacts.size(), 1u);
  EXPECT_EQ(back->tables.at("time_series"), "a.txt");
  EXPECT_EQ(back->worker.wall_seconds, 1.5);
  EXPECT_EQ(back->worker.host, "h");
  util::write_file_atomically(dir / kManifestFile, "{\"stage_key\": 3}");
  EXPECT_THROW(read_manifest(dir), std::runtime_error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gsx::stages
