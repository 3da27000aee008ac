// Workdirs on media that refuse writes (issue 15): a disk that fills up during a run, and a
// read-only mount. Real filesystems, mounted by the test (tmpfs with a size, a read-only bind
// mount); the tests need the right to mount (root, as in CI) and are skipped without it, or fail
// when GSX_REQUIRE_MOUNTS=1. The runs use gsx_synthetic (test-double stages, seconds each).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <set>

#include "gsx_process.hpp"

namespace gsx::testing {
namespace {

namespace fs = std::filesystem;

const std::string kGsx = GSX_SYNTHETIC_BINARY;

// A filesystem mounted on `target` for the life of the object.
class Mount {
 public:
  Mount(const fs::path& target, const std::vector<std::string>& mount_args) : target_(target) {
    fs::create_directories(target);
    std::vector<std::string> argv{"/usr/bin/mount"};
    argv.insert(argv.end(), mount_args.begin(), mount_args.end());
    argv.push_back(target.string());
    const ProcessResult r = run_process(argv);
    mounted_ = r.exit_code == 0;
    error_ = r.output;
  }
  ~Mount() {
    if (mounted_) run_process({"/usr/bin/umount", "-l", target_.string()});
  }
  Mount(const Mount&) = delete;
  Mount& operator=(const Mount&) = delete;
  bool mounted() const { return mounted_; }
  const std::string& error() const { return error_; }
  bool remount(const std::string& options) const {
    return run_process({"/usr/bin/mount", "-o", "remount," + options, target_.string()})
               .exit_code == 0;
  }

 private:
  fs::path target_;
  bool mounted_ = false;
  std::string error_;
};

// Every file and directory under `root`, relative to it.
std::set<std::string> listing(const fs::path& root) {
  std::set<std::string> names;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    names.insert(fs::relative(entry.path(), root).string());
  }
  return names;
}

std::uintmax_t bytes_under(const fs::path& root) {
  std::uintmax_t bytes = 0;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (entry.is_regular_file()) bytes += entry.file_size();
  }
  return bytes;
}

class Media : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("gsx_media_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
    experiment_ = root_ / "sweep.json";
    std::ofstream(experiment_) << R"({
      "name": "media",
      "base": {
        "particles": {"count": 300},
        "box": {"lx": "2 mm", "ly": "0.5 mm", "lz": "0.8 mm"},
        "shear": {"velocity": "6 mm/s", "displacement": "0.03 mm", "segment_displacement": "0.01 mm"},
        "outputs": {"sample_interval": "1 us", "snapshot_interval": "0.5 ms"}
      },
      "sweep": {"loading.confining_stress": ["1 MPa", "2 MPa", "3 MPa"]}
    })";
  }
  void TearDown() override { fs::remove_all(root_); }

  // Skips (or fails, with GSX_REQUIRE_MOUNTS=1) when this machine does not let the test mount.
  bool can_use(const Mount& mount) {
    if (mount.mounted()) return true;
    const char* required = std::getenv("GSX_REQUIRE_MOUNTS");
    if (required != nullptr && std::string(required) == "1") {
      ADD_FAILURE() << "cannot mount: " << mount.error();
    }
    return false;
  }
  ProcessResult gsx(std::vector<std::string> args) {
    args.insert(args.begin(), kGsx);
    return run_process(args);
  }
  ProcessResult run(const fs::path& workdir) {
    return gsx({"run", experiment_.string(), "--workdir", workdir.string(), "--jobs", "2",
                "--progress", "log"});
  }

  fs::path root_;
  fs::path experiment_;
};

// The disk fills up part way: the run stops with exit 5 naming the path and the cause, leaves no
// temporary file or lock behind, and once there is room again the same command finishes with the
// results of a run that never ran out of space.
TEST_F(Media, ADiskThatFillsUpStopsTheRunCleanlyAndItFinishesOnceThereIsRoom) {
  const fs::path roomy = root_ / "roomy";
  const auto reference = run(roomy);
  ASSERT_EQ(reference.exit_code, 0) << reference.output;
  const std::uintmax_t needed = bytes_under(roomy);

  // Full at several points: while stages write their files, and while the database is written.
  for (const double fraction : {0.15, 0.5, 0.85}) {
    const fs::path disk = root_ / ("disk " + std::to_string(fraction));
    const auto size = static_cast<std::uintmax_t>(fraction * static_cast<double>(needed));
    const Mount tmpfs(disk, {"-t", "tmpfs", "-o", "size=" + std::to_string(size), "tmpfs"});
    if (!can_use(tmpfs)) GTEST_SKIP() << "cannot mount a tmpfs here: " << tmpfs.error();
    const fs::path w = disk / "w";
    const auto full = run(w);
    EXPECT_EQ(full.exit_code, 5) << fraction << ": " << full.output;
    EXPECT_NE(full.output.find("No space left on device"), std::string::npos) << full.output;
    EXPECT_NE(full.output.find(w.string()), std::string::npos) << full.output;
    EXPECT_EQ(full.output.find("internal error"), std::string::npos) << full.output;
    for (const std::string& name : listing(w)) {
      const std::string file = fs::path(name).filename().string();
      EXPECT_FALSE(file.starts_with(".tmp.")) << fraction << ": " << name;
      EXPECT_NE(file, "gsx.lock") << fraction << ": " << name;
      EXPECT_NE(file, ".worker.lock") << fraction << ": " << name;
    }
    ASSERT_TRUE(tmpfs.remount("size=" + std::to_string(4 * needed + (16 << 20))));
    const auto again = run(w);
    ASSERT_EQ(again.exit_code, 0) << fraction << ": " << again.output;
    EXPECT_EQ(dump_results(w / "gsx.sqlite"), dump_results(roomy / "gsx.sqlite")) << fraction;
  }
}

// A finished workdir on a read-only mount: status and query work and leave the directory as they
// found it; run refuses with exit 5 naming the path and the cause.
TEST_F(Media, StatusAndQueryWorkOnReadOnlyMediaAndRunRefusesClearly) {
  const fs::path source = root_ / "source";
  ASSERT_EQ(run(source / "w").exit_code, 0);
  const std::set<std::string> before = listing(source);

  const fs::path media = root_ / "media";
  const Mount bind(media, {"--bind", source.string()});
  if (!can_use(bind)) GTEST_SKIP() << "cannot bind-mount here: " << bind.error();
  ASSERT_TRUE(bind.remount("bind,ro"));
  const fs::path w = media / "w";
  ASSERT_FALSE(::access(w.c_str(), W_OK) == 0 && std::ofstream(w / "probe").good())
      << "the mount is writable";

  const auto status = gsx({"status", "--workdir", w.string()});
  EXPECT_EQ(status.exit_code, 0) << status.output;
  const auto query =
      gsx({"query", "--workdir", w.string(), "--format", "csv", "SELECT count(*) AS n FROM runs"});
  EXPECT_EQ(query.exit_code, 0) << query.output;
  EXPECT_EQ(query.output, "n\n3\n");
  const auto refused = run(w);
  EXPECT_EQ(refused.exit_code, 5) << refused.output;
  EXPECT_NE(refused.output.find("Read-only file system"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find(w.string()), std::string::npos) << refused.output;
  EXPECT_EQ(listing(source), before);
}

}  // namespace
}  // namespace gsx::testing
