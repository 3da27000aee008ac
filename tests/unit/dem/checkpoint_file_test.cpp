#include "gsx/dem/checkpoint_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace gsx::dem {
namespace {

std::filesystem::path temp_path(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("gsx_checkpoint_test_" + std::to_string(::getpid()) + "_" + name);
}

CheckpointFile sample() {
  ByteWriter a;
  a.put(std::uint64_t{7});
  a.put(3.25);
  a.put(Eigen::Vector3d(1, -2, 0.5));
  a.put(std::string("hertz"));
  CheckpointFile file;
  file.add("alpha", a.take());
  file.add("empty", {});
  return file;
}

std::string error_of(const Bytes& bytes) {
  try {
    CheckpointFile::decode(bytes, "test");
  } catch (const CheckpointError& e) {
    return e.what();
  }
  return "";
}

TEST(Fnv1a64, MatchesReferenceValues) {
  EXPECT_EQ(fnv1a64(nullptr, 0), 0xcbf29ce484222325ULL);
  const std::string a = "a";
  EXPECT_EQ(fnv1a64(reinterpret_cast<const std::byte*>(a.data()), 1), 0xaf63dc4c8601ec8cULL);
}

TEST(CheckpointFile, RoundTripsSectionsThroughAFile) {
  const auto path = temp_path("round_trip");
  sample().write(path);
  const CheckpointFile back = CheckpointFile::read(path);
  std::filesystem::remove(path);
  ASSERT_EQ(back.sections().size(), 2u);
  ByteReader r(back.section("alpha"), "alpha");
  EXPECT_EQ(r.get<std::uint64_t>(), 7u);
  EXPECT_EQ(r.get<double>(), 3.25);
  EXPECT_EQ(r.get_vector3(), Eigen::Vector3d(1, -2, 0.5));
  EXPECT_EQ(r.get_string(), "hertz");
  r.expect_end();
  EXPECT_TRUE(back.section("empty").empty());
  EXPECT_THROW(back.section("missing"), CheckpointError);
}

TEST(CheckpointFile, LeavesNoTemporaryFileBehind) {
  const auto dir = temp_path("dir");
  std::filesystem::create_directories(dir);
  sample().write(dir / "c.bin");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);
  std::filesystem::remove_all(dir);
}

TEST(CheckpointFile, RefusesEveryFlippedByte) {
  const Bytes good = sample().encode();
  ASSERT_EQ(error_of(good), "");
  for (std::size_t i = 0; i < good.size(); ++i) {
    Bytes bad = good;
    bad[i] ^= std::byte{0x01};
    EXPECT_NE(error_of(bad), "") << "byte " << i;
  }
  Bytes bad = good;
  bad[good.size() / 2] ^= std::byte{0x10};
  EXPECT_NE(error_of(bad).find("checksum"), std::string::npos);
}

TEST(CheckpointFile, RefusesTruncationBadMagicAndOtherVersions) {
  const Bytes good = sample().encode();
  for (std::size_t n : {std::size_t{0}, std::size_t{10}, good.size() - 1}) {
    EXPECT_NE(error_of(Bytes(good.begin(), good.begin() + static_cast<long>(n))).find("truncated"),
              std::string::npos);
  }
  Bytes magic = good;
  magic[0] = std::byte{'X'};
  EXPECT_NE(error_of(magic).find("magic"), std::string::npos);
  Bytes version = good;
  version[8] = std::byte{99};
  EXPECT_NE(error_of(version).find("format version 99"), std::string::npos);
}

TEST(CheckpointFile, ReadingAMissingFileNamesIt) {
  try {
    CheckpointFile::read("/nonexistent/gsx.ckpt");
    FAIL();
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/gsx.ckpt"), std::string::npos);
  }
}

TEST(ByteReader, RefusesToReadPastItsSection) {
  ByteWriter w;
  w.put(std::uint32_t{1});
  const Bytes b = w.take();
  ByteReader r(b, "tiny");
  EXPECT_THROW(r.get<double>(), CheckpointError);
  ByteWriter huge;
  huge.put(std::uint64_t{1} << 60);
  const Bytes h = huge.take();
  ByteReader rh(h, "huge");
  EXPECT_THROW(rh.get_count(8), CheckpointError);
}

}  // namespace
}  // namespace gsx::dem
