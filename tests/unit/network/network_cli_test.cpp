// `gsx network` end to end through its CLI11 registration: outputs, and bad input reported with
// file, line and reason, with nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.hpp"

namespace {

namespace fs = std::filesystem;

class NetworkCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("gsx_network_cli_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }

  // Runs `gsx network ARGS`; returns the exit code, or rethrows UserError.
  int run(std::vector<std::string> args) {
    CLI::App app;
    int exit_code = -1;
    gsx::cli::add_network_command(app, exit_code);
    args.insert(args.begin(), "network");
    std::reverse(args.begin(), args.end());  // CLI11 takes the vector in reverse order
    app.parse(args);
    return exit_code;
  }

  static std::string read(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

  // The UserError message of a run expected to fail; also checks that nothing was written.
  std::string error_of(const std::vector<std::string>& args) {
    try {
      run(args);
    } catch (const gsx::cli::UserError& e) {
      EXPECT_FALSE(fs::exists(dir_ / "out")) << "output written despite the error";
      return e.what();
    }
    ADD_FAILURE() << "no error";
    return {};
  }

  fs::path dir_;
};

TEST_F(NetworkCommand, PathWithForcesAndAnIsolatedNode) {
  // Path 0-1-2-3 plus isolated 4: N = 5, 6 pairs of others; node 1 lies between 2 pairs
  // (0-2, 0-3), node 2 between 2 (0-3, 1-3).
  const std::string contacts = write("contacts.csv",
                                     "i,j,fn,ft,kn,kt,extra\n"
                                     "0,1,2,0,4,1,x\n"
                                     "1,2,1,1,1,1,y\r\n"
                                     "\n"
                                     "3, 2 ,0,0,1,1,z\n");
  ASSERT_EQ(run({"--contacts", contacts, "--nodes", "5", "--out", (dir_ / "out").string()}), 0);
  EXPECT_EQ(read(dir_ / "out" / "particles.csv"),
            "id,b,z,pe\n"
            "0,0,1,0.5\n"
            "1,0.33333333333333331,2,1.5\n"
            "2,0.33333333333333331,2,1\n"
            "3,0,1,0\n"
            "4,0,0,0\n");
  const auto summary = nlohmann::json::parse(read(dir_ / "out" / "summary.json"));
  EXPECT_EQ(summary["nodes"], 5);
  EXPECT_EQ(summary["contacts"], 3);
  EXPECT_DOUBLE_EQ(summary["b_mean"].get<double>(), 2.0 / 15.0);
  EXPECT_DOUBLE_EQ(summary["b_max"].get<double>(), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(summary["z_mean"].get<double>(), 6.0 / 5.0);
  EXPECT_EQ(summary["components"], 2);
  EXPECT_EQ(summary["largest_component"], 4);
  EXPECT_DOUBLE_EQ(summary["pe_total"].get<double>(), 3.0);
  EXPECT_DOUBLE_EQ(summary["mean_path_length"].get<double>(), 20.0 / 12.0);
  EXPECT_EQ(summary["b_ccdf"]["b"].size(), summary["b_ccdf"]["fraction_at_least"].size());
  EXPECT_FALSE(fs::exists(dir_ / "out" / "particles.csv.tmp"));
}

TEST_F(NetworkCommand, ParticlesFileWithSparseIdsAndPlateGrains) {
  // Star around 10 with leaves 20, 30, 40; 99 is a plate grain touching 20.
  const std::string particles = write("p.csv", "id,plate\n40,0\n10,0\n99,1\n30,0\n20,0\n");
  const std::string contacts = write("c.csv", "j,i\n10,20\n30,10\n10,40\n20,99\n");
  ASSERT_EQ(
      run({"--contacts", contacts, "--particles", particles, "--out", (dir_ / "out").string()}), 0);
  EXPECT_EQ(read(dir_ / "out" / "particles.csv"), "id,b,z\n10,1,3\n20,0,1\n30,0,1\n40,0,1\n");
  const auto summary = nlohmann::json::parse(read(dir_ / "out" / "summary.json"));
  EXPECT_FALSE(summary.contains("pe_total"));
  EXPECT_EQ(summary["nodes"], 4);
}

TEST_F(NetworkCommand, MalformedInputNamesFileLineAndReason) {
  const std::string out = (dir_ / "out").string();
  struct Case {
    std::string contacts;
    std::string expected;
  };
  const std::vector<Case> cases{
      {"i,j\n0,1\n1,x\n", "c.csv:3: column 'j': 'x' is not a non-negative integer id"},
      {"i,j\n0,1\n1,-2\n", "c.csv:3: column 'j': '-2' is not a non-negative integer id"},
      {"i,k\n0,1\n", "c.csv:1: the header has no column 'j'"},
      {"i,j\n0,1\n1,0\n", "c.csv:3: contact 1,0 already listed on line 2"},
      {"i,j\n0,1\n2,2\n", "c.csv:3: particle 2 in contact with itself"},
      {"i,j\n0,9\n", "c.csv:2: column 'j': particle 9 is not among the 4 particles of --nodes"},
      {"i,j\n0,1,2\n", "c.csv:2: 3 fields, the header has 2"},
      {"i,j,fn,kn\n0,1,1,1\n", "c.csv:1: columns fn, ft, kn, kt go together"},
      {"i,j,fn,ft,kn,kt\n0,1,1,0,0,1\n", "c.csv:2: column 'kn': must be > 0"},
      {"i,j,fn,ft,kn,kt\n0,1,1,nan,1,1\n", "c.csv:2: column 'ft': 'nan' is not a finite number"},
      {"", "c.csv: empty file"},
  };
  for (const Case& c : cases) {
    const std::string contacts = write("c.csv", c.contacts);
    const std::string message = error_of({"--contacts", contacts, "--nodes", "4", "--out", out});
    EXPECT_NE(message.find(c.expected), std::string::npos) << "input:\n"
                                                           << c.contacts << "message: " << message;
  }
}

TEST_F(NetworkCommand, MalformedParticlesFile) {
  const std::string out = (dir_ / "out").string();
  const std::string contacts = write("c.csv", "i,j\n1,2\n");
  const std::string repeated = write("p.csv", "id\n1\n2\n1\n");
  EXPECT_NE(error_of({"--contacts", contacts, "--particles", repeated, "--out", out})
                .find("p.csv:4: particle id 1 already listed on line 2"),
            std::string::npos);
  const std::string missing = write("q.csv", "id\n1\n3\n");
  EXPECT_NE(error_of({"--contacts", contacts, "--particles", missing, "--out", out})
                .find("c.csv:2: column 'j': particle 2 is not in"),
            std::string::npos);
  EXPECT_NE(error_of({"--contacts", (dir_ / "absent.csv").string(), "--nodes", "3", "--out", out})
                .find("cannot open"),
            std::string::npos);
}

TEST_F(NetworkCommand, NeedsParticlesOrNodes) {
  const std::string contacts = write("c.csv", "i,j\n0,1\n");
  try {
    run({"--contacts", contacts, "--out", (dir_ / "out").string()});
    ADD_FAILURE() << "no error";
  } catch (const gsx::cli::UserError& e) {
    EXPECT_EQ(e.exit_code(), gsx::cli::kUsage);
  }
  EXPECT_THROW(run({"--contacts", contacts, "--nodes", "2", "--particles", contacts, "--out", "x"}),
               CLI::ParseError);
}

}  // namespace
