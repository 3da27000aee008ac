// Checking a done stage's artifacts (stages/artifact_check.hpp): damage is found whether or not
// the file was stamped; a stamped, unchanged file is not read again; --verify reads it anyway.
#include "stages/artifact_check.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "util/atomic_file.hpp"
#include "util/sha256.hpp"

namespace gsx::stages {
namespace {

namespace fs = std::filesystem;
using Check = ArtifactCheck;

class ArtifactCheckTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("gsx_artifact_check_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    util::write_file_atomically(dir_ / "a.txt", "hello");
    util::write_file_atomically(dir_ / "b.txt", "world!");
    manifest_.artifacts = {{"a.txt", util::sha256_hex("hello"), 5},
                           {"b.txt", util::sha256_hex("world!"), 6}};
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::vector<std::string> damaged(Check check) const {
    return check_artifacts(dir_, manifest_, check).damaged;
  }

  fs::path dir_;
  Manifest manifest_;
};

TEST_F(ArtifactCheckTest, HashesUnstampedFilesAndOffersTheirStamps) {
  const auto result = check_artifacts(dir_, manifest_, Check::unchanged_files_trusted);
  EXPECT_TRUE(result.damaged.empty());
  ASSERT_EQ(result.newly_hashed.size(), 2u);
  EXPECT_EQ(result.newly_hashed.at("a.txt").sha256, util::sha256_hex("hello"));
  record_artifact_stamps(dir_, result.newly_hashed);
  EXPECT_TRUE(
      check_artifacts(dir_, manifest_, Check::unchanged_files_trusted).newly_hashed.empty());
  EXPECT_EQ(check_artifacts(dir_, manifest_, Check::every_byte).newly_hashed.size(), 2u);
}

TEST_F(ArtifactCheckTest, AChangedStampedFileIsStillCaught) {
  record_artifact_stamps(dir_, stamps_of_written(dir_, manifest_));
  const auto written = fs::last_write_time(dir_ / "a.txt");
  std::ofstream(dir_ / "a.txt", std::ios::binary | std::ios::trunc) << "hellO";  // in place
  fs::last_write_time(dir_ / "a.txt", written);  // same size, inode and mtime: only ctime moves
  EXPECT_EQ(damaged(Check::unchanged_files_trusted), std::vector<std::string>{"a.txt"});
  fs::remove(dir_ / "b.txt");
  EXPECT_EQ(damaged(Check::unchanged_files_trusted), (std::vector<std::string>{"a.txt", "b.txt"}));
}

// A change the stamp cannot see (here, a stamp file that lies) passes the default check, which
// does not read the file, and is caught by every_byte (gsx run --verify).
TEST_F(ArtifactCheckTest, EveryByteReadsWhatTheStampVouchesFor) {
  util::write_file_atomically(dir_ / "a.txt", "hellO");
  auto stamps = stamps_of_written(dir_, manifest_);
  ASSERT_EQ(stamps.at("a.txt").sha256, util::sha256_hex("hello"));
  record_artifact_stamps(dir_, stamps);
  EXPECT_TRUE(damaged(Check::unchanged_files_trusted).empty());
  EXPECT_EQ(damaged(Check::every_byte), std::vector<std::string>{"a.txt"});
}

TEST_F(ArtifactCheckTest, PrunedArtifactsAreNotLookedForAndAMalformedStampFileCostsOnlyAHash) {
  manifest_.artifacts[1].pruned = true;
  fs::remove(dir_ / "b.txt");
  util::write_file_atomically(dir_ / kArtifactStampsFile, "{\"a.txt\": 3}");
  const auto result = check_artifacts(dir_, manifest_, Check::unchanged_files_trusted);
  EXPECT_TRUE(result.damaged.empty());
  EXPECT_EQ(result.newly_hashed.size(), 1u);
}

}  // namespace
}  // namespace gsx::stages
