// The experiment parser on arbitrary text: it must give an Experiment or InvalidExperiment (every
// problem with its JSON path). Any other exception, a crash or a sanitizer report is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "experiment/experiment.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    gsx::experiment::parse_experiment(text, "fuzz.json");
  } catch (const gsx::experiment::InvalidExperiment&) {
    // The answer to bad input.
  }
  return 0;
}
