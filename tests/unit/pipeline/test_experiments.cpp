#include "test_experiments.hpp"

namespace gsx::testing {

nlohmann::json small_experiment() {
  return nlohmann::json::parse(R"({
    "name": "small",
    "base": {
      "particles": {"count": 300},
      "box": {"lx": "2 mm", "ly": "0.5 mm", "lz": "0.8 mm"},
      "loading": {"confining_stress": "500 kPa"},
      "shear": {"velocity": "6 mm/s", "displacement": "0.03 mm", "segment_displacement": "0.01 mm"},
      "outputs": {"sample_interval": "1 us", "snapshot_interval": "0.5 ms"}
    }
  })");
}

}  // namespace gsx::testing
