// Reading LIGGGHTS' dumps (network_io/liggghts_dump.hpp): the ITEM: blocks of several timesteps,
// where pair/gran/local puts each keyword's values (LIGGGHTS' fixed order, whatever order the
// keywords are given in; the history takes what the others leave), and refusals that name the
// file, the line or what does not fit. tests/integration/liggghts_dumps_test.py reads real dumps.
#include "network_io/liggghts_dump.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "network_io/input_error.hpp"

namespace gsx::network_io {
namespace {

namespace fs = std::filesystem;

fs::path write(const std::string& name, const std::string& text) {
  const fs::path path =
      fs::temp_directory_path() / ("gsx_liggghts_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path) << text;
  return path;
}

const char* kTwoTimesteps =
    "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ENTRIES\n1\nITEM: BOX BOUNDS pp ff pp\n0 1\n0 2\n0 3\n"
    "ITEM: ENTRIES c_c[1] c_c[2] c_c[3]\n1 2 0\n"
    "ITEM: TIMESTEP\n500\nITEM: NUMBER OF ENTRIES\n2\nITEM: BOX BOUNDS pp ff pp\n0 1\n0 2\n0 3\n"
    "ITEM: ENTRIES c_c[1] c_c[2] c_c[3]\n1 2 0\n2 3 1\n";

TEST(LiggghtsDump, ReadsEveryTimestepWithItsBoxAndRows) {
  const fs::path path = write("two.dump", kTwoTimesteps);
  EXPECT_TRUE(is_dump_file(path));
  const auto frames = read_dump(path);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[1].timestep, 500u);
  EXPECT_EQ(frames[1].rows(), 2u);
  EXPECT_EQ(frames[1].at(1, 2), 1.0);
  EXPECT_EQ(frames[0].periodic, (std::array<bool, 3>{true, false, true}));
  EXPECT_EQ(frames[0].bounds[2][1], 3.0);
  fs::remove(path);
}

TEST(LiggghtsDump, ARowOfTheWrongLengthIsRefusedWithItsLine) {
  std::string text = kTwoTimesteps;
  text.replace(text.rfind("2 3 1"), 5, "2 3");
  const fs::path path = write("short.dump", text);
  try {
    read_dump(path);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string() + ":21: 2 values, the header names 3"),
              std::string::npos)
        << e.what();
  }
  fs::remove(path);
}

TEST(LiggghtsDump, BoxBoundsWrittenHighBeforeLowAreRefusedWithTheirLine) {
  std::string text = kTwoTimesteps;
  text.replace(text.rfind("0 2\n"), 4, "2 0\n");
  const fs::path path = write("bounds.dump", text);
  try {
    read_dump(path);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string() + ":17: box bounds 2 0 along y"),
              std::string::npos)
        << e.what();
  }
  fs::remove(path);
}

// Timesteps 0 500 1000 1000 (repeated) in the atoms, 500 1000 1500 in the contacts: 500 and 1000
// paired; 0, 1500 and the repeat named; a file whose timesteps go back is refused with its line.
TEST(LiggghtsDump, FramesArePairedByTimestepAndNoneIsLeftOutWithoutAWord) {
  const auto frame = [](std::uint64_t step) {
    DumpFrame f;
    f.timestep = step;
    f.timestep_line = 1 + step / 100;
    return f;
  };
  const std::vector<DumpFrame> atoms{frame(0), frame(500), frame(1000), frame(1000)};
  const std::vector<DumpFrame> contacts{frame(500), frame(1000), frame(1500)};
  const auto paired = pair_frames_by_timestep(atoms, "a.dump", contacts, "c.dump");
  EXPECT_EQ(paired.pairs, (std::vector<std::pair<std::size_t, std::size_t>>{{1, 0}, {2, 1}}));
  EXPECT_EQ(paired.left_out, (std::vector<std::string>{
                                 "a.dump line 11: timestep 1000 repeated, its first frame kept",
                                 "a.dump line 1: timestep 0 is not in c.dump, left out",
                                 "c.dump line 16: timestep 1500 is not in a.dump, left out"}));
  const std::vector<DumpFrame> back{frame(500), frame(0)};
  try {
    pair_frames_by_timestep(atoms, "a.dump", back, "c.dump");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("c.dump:1: timestep 0 follows timestep 500"),
              std::string::npos)
        << e.what();
  }
}

TEST(LiggghtsDump, KeywordsTakeLiggghtsFixedOrderWhateverTheOrderGiven) {
  // As Debian's LIGGGHTS 3.8 writes "delta force id vel": vel 6, id 3, force 3, delta 1.
  const auto a = pair_gran_local_columns({"delta", "force", "id", "vel"}, 13);
  EXPECT_EQ(a.id1, 6u);
  EXPECT_EQ(a.id2, 7u);
  EXPECT_EQ(a.force, 9u);
  EXPECT_EQ(a.delta, 12u);
  EXPECT_FALSE(a.position.has_value());
  // "id history contactArea delta contactPoint": the history is what the others leave (3 here).
  const auto b = pair_gran_local_columns({"contactPoint", "delta", "contactArea", "history", "id"},
                                         3 + 3 + 1 + 1 + 3);
  EXPECT_EQ(b.id1, 0u);
  EXPECT_EQ(b.delta, 7u);
  // No keyword: LIGGGHTS' default set (25 columns with tangential history, measured).
  const auto d = pair_gran_local_columns({}, 25);
  EXPECT_EQ(d.id1, 12u);
  EXPECT_EQ(d.force, 15u);
  EXPECT_FALSE(d.delta.has_value());
  const auto c = pair_gran_local_columns({"pos", "id", "force_normal", "force_tangential"}, 15);
  EXPECT_EQ(c.position, 0u);
  EXPECT_EQ(c.id1, 6u);
  EXPECT_EQ(c.force_normal, 9u);
  EXPECT_EQ(c.force_tangential, 12u);
}

TEST(LiggghtsDump, KeywordsThatDoNotFitAreRefusedSayingWhy) {
  const auto message = [](const std::vector<std::string>& keywords, std::size_t columns) {
    try {
      pair_gran_local_columns(keywords, columns);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message({"id", "force"}, 7).find("make 6 columns, the dump has 7"), std::string::npos);
  EXPECT_NE(message({"force", "delta"}, 4).find("no \"id\""), std::string::npos);
  EXPECT_NE(message({"id", "forces"}, 6).find("\"forces\" is not a pair/gran/local keyword"),
            std::string::npos);
}

TEST(LiggghtsDump, TheComputesKeywordsAreReadFromTheInputScript) {
  const fs::path script = write("in.script",
                                "# a comment\ncompute c all pair/gran/local id force &\n"
                                "  delta   # the overlap\ndump d all local 500 f c_c[1]\n");
  EXPECT_EQ(pair_gran_local_keywords(script), (std::vector<std::string>{"id", "force", "delta"}));
  const fs::path none = write("none.script", "run 10\n");
  EXPECT_THROW(pair_gran_local_keywords(none), std::invalid_argument);
  fs::remove(script);
  fs::remove(none);
}

}  // namespace
}  // namespace gsx::network_io
