// Pruning a segment's snapshots (exec/snapshot_pruning.hpp): the manifest marks them pruned with
// their hashes and no longer looks for them; a recomputed segment is checked against them.
#include "exec/snapshot_pruning.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include "stages/artifact_check.hpp"
#include "util/atomic_file.hpp"
#include "util/sha256.hpp"

namespace gsx::exec {
namespace {

namespace fs = std::filesystem;

TEST(SnapshotPruning, MarksTheSnapshotsPrunedAndChecksARecomputedSegmentAgainstThem) {
  const fs::path dir = fs::temp_directory_path() / ("gsx_pruning_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "snapshots");
  util::write_file_atomically(dir / "layer.ckpt", "state");
  util::write_file_atomically(dir / "snapshots" / "snapshot_000000.tsv", "grains");
  stages::Manifest m;
  m.stage_key = "k";
  m.kind = "shear";
  m.artifacts = {{"layer.ckpt", util::sha256_hex("state"), 5},
                 {"snapshots/snapshot_000000.tsv", util::sha256_hex("grains"), 6}};
  stages::write_manifest(dir, m);

  EXPECT_EQ(prune_snapshots(dir), 6u);
  EXPECT_FALSE(fs::exists(dir / "snapshots" / "snapshot_000000.tsv"));
  EXPECT_TRUE(fs::exists(dir / "layer.ckpt"));
  const auto pruned = stages::read_manifest(dir);
  ASSERT_TRUE(pruned);
  EXPECT_TRUE(has_pruned_artifacts(*pruned));
  EXPECT_FALSE(pruned->artifacts[0].pruned);
  EXPECT_EQ(pruned->artifacts[1].sha256, util::sha256_hex("grains"));
  EXPECT_TRUE(
      stages::check_artifacts(dir, *pruned, stages::ArtifactCheck::every_byte).damaged.empty());
  EXPECT_EQ(prune_snapshots(dir), 0u);  // nothing left to prune

  // Recomputed: the same bytes pass (and the original is dropped), other bytes are named.
  fs::rename(dir / stages::kManifestFile, dir / kPrunedManifestFile);
  stages::Manifest other = m;
  other.artifacts[1].sha256 = util::sha256_hex("grainz");
  EXPECT_EQ(differs_from_pruned_original(dir, other), "snapshots/snapshot_000000.tsv");
  EXPECT_TRUE(fs::exists(dir / kPrunedManifestFile));
  EXPECT_EQ(differs_from_pruned_original(dir, m), std::nullopt);
  EXPECT_FALSE(fs::exists(dir / kPrunedManifestFile));
  EXPECT_EQ(differs_from_pruned_original(dir, other), std::nullopt);  // nothing to check against
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gsx::exec
