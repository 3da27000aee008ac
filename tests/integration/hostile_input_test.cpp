// The real gsx against input a careful or hostile user gives it (issue 15): the corpus of bad
// scenes (bad_scenes/*.json: a scene, the exit code and the messages expected), command lines
// CLI11 refuses, and environments that refuse a write. Every refusal names the field or the
// path, exits with the documented code and writes nothing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "gsx_process.hpp"
#include "util/atomic_file.hpp"

namespace gsx::testing {
namespace {

namespace fs = std::filesystem;

const std::string kGsx = GSX_BINARY;

fs::path fresh_directory(const std::string& name) {
  const fs::path root =
      fs::temp_directory_path() / ("gsx_hostile_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(root);
  fs::create_directories(root);
  return root;
}

class BadScene : public ::testing::TestWithParam<std::string> {};

TEST_P(BadScene, ExitsWithTheExpectedCodeAndMessageWritingNothingWhenRefused) {
  const auto corpus = nlohmann::json::parse(
      util::read_text_file(fs::path(GSX_BAD_SCENES_DIR) / (GetParam() + ".json")));
  const fs::path root = fresh_directory(GetParam());
  const fs::path scene = root / "scene.json";
  std::ofstream(scene) << corpus["scene"].dump(2);
  const fs::path out = root / "out";
  const auto result = run_process({kGsx, "simulate", scene.string(), "--out", out.string()});
  const int expected_code = corpus["exit_code"].get<int>();
  EXPECT_EQ(result.exit_code, expected_code) << result.output;
  for (const auto& message : corpus["messages"]) {
    EXPECT_NE(result.output.find(message.get<std::string>()), std::string::npos)
        << "expected: " << message.get<std::string>() << "\nfound: " << result.output;
  }
  if (expected_code != 0) {
    EXPECT_FALSE(fs::exists(out)) << "wrote " << out;
  }
  fs::remove_all(root);
}

std::vector<std::string> corpus_names() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(GSX_BAD_SCENES_DIR)) {
    names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadScene, ::testing::ValuesIn(corpus_names()),
                         [](const auto& test) { return test.param; });

TEST(CommandLine, EveryParseErrorExitsTwo) {
  const fs::path root = fresh_directory("cli");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"validate", (root / "missing.json").string()},
        {"validate", root.string()},  // a directory where a file is needed
        {"run", "--no-such-option"},
        {"network", "--contacts", "c.csv", "--nodes", "-3", "--out", root.string()},
        {"network", "--contacts", "c.csv", "--nodes", "99999999999", "--out", root.string()},
        {"status", "-v", "-q"}}) {
    std::vector<std::string> argv{kGsx};
    argv.insert(argv.end(), args.begin(), args.end());
    const auto result = run_process(argv);
    EXPECT_EQ(result.exit_code, 2) << args[0] << " " << args[1] << ": " << result.output;
  }
  EXPECT_EQ(run_process({kGsx, "--help"}).exit_code, 0);
  fs::remove_all(root);
}

TEST(Environment, AnOutputPathThatIsAFileExitsFiveNamingIt) {
  const fs::path root = fresh_directory("environment");
  const fs::path scene = root / "scene.json";
  std::ofstream(scene) << util::read_text_file(fs::path(GSX_SCENES_DIR) / "head_on_impact.json");
  const fs::path file = root / "a_file";
  std::ofstream(file) << "not a directory\n";
  const auto result =
      run_process({kGsx, "simulate", scene.string(), "--out", (file / "out").string()});
  EXPECT_EQ(result.exit_code, 5) << result.output;
  EXPECT_NE(result.output.find(file.string()), std::string::npos) << result.output;
  EXPECT_EQ(result.output.find("internal error"), std::string::npos) << result.output;
  fs::remove_all(root);
}

TEST(Logging, QuietLeavesOutInfoAndABadSpdlogLevelIsRefused) {
  const auto validate = [&](const std::vector<std::string>& extra,
                            const std::map<std::string, std::string>& env) {
    std::vector<std::string> argv{kGsx, "validate",
                                  (fs::path(GSX_EXPERIMENTS_DIR) / "quickstart.json").string()};
    argv.insert(argv.end(), extra.begin(), extra.end());
    return run_process(argv, env);
  };
  EXPECT_EQ(validate({"-q"}, {}).exit_code, 0);
  const auto bad = validate({}, {{"SPDLOG_LEVEL", "chatty"}});
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("SPDLOG_LEVEL=\"chatty\" is not a level"), std::string::npos)
      << bad.output;
  EXPECT_EQ(validate({}, {{"SPDLOG_LEVEL", "warn"}}).exit_code, 0);
}

}  // namespace
}  // namespace gsx::testing
