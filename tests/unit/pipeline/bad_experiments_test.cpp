// The corpus of bad experiments (bad_experiments/*.json): each holds an experiment and the
// problems validation must report for it, in order, as "<JSON pointer>: <start of the reason>".
#include <gtest/gtest.h>

#include <filesystem>

#include "experiment/experiment.hpp"
#include "util/atomic_file.hpp"

namespace gsx::experiment {
namespace {

namespace fs = std::filesystem;

class BadExperiment : public ::testing::TestWithParam<std::string> {};

TEST_P(BadExperiment, ReportsExactlyTheExpectedProblems) {
  const auto corpus = nlohmann::json::parse(
      util::read_text_file(fs::path(GSX_BAD_EXPERIMENTS_DIR) / (GetParam() + ".json")));
  std::vector<std::string> found;
  try {
    parse_experiment(corpus["experiment"].dump(), GetParam());
    FAIL() << "accepted";
  } catch (const InvalidExperiment& e) {
    for (const auto& d : e.diagnostics().items()) found.push_back(d.path + ": " + d.reason);
  }
  const auto expected = corpus["expected"].get<std::vector<std::string>>();
  ASSERT_EQ(found.size(), expected.size()) << ::testing::PrintToString(found);
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(found[i].rfind(expected[i], 0), 0u) << "found: " << found[i];
  }
}

std::vector<std::string> corpus_names() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(GSX_BAD_EXPERIMENTS_DIR)) {
    names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadExperiment, ::testing::ValuesIn(corpus_names()),
                         [](const auto& test) { return test.param; });

TEST(ShippedExperiments, AllValidate) {
  for (const auto& entry : fs::directory_iterator(GSX_EXPERIMENTS_DIR)) {
    if (entry.path().extension() != ".json" ||
        entry.path().filename() == "experiment.schema.json") {
      continue;
    }
    EXPECT_NO_THROW(load_experiment_file(entry.path())) << entry.path();
  }
  EXPECT_NO_THROW(load_quickstart_experiment());
}

}  // namespace
}  // namespace gsx::experiment
