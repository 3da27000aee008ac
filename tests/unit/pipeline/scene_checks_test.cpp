// What gsx simulate checks of a running scene (scene/scene_checks.hpp): a state that stops being
// finite, or a grain that outruns its material, ends the run naming the particle and the step.
#include "scene/scene_checks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

namespace gsx::scene {
namespace {

dem::World two_grains_world() {
  Diagnostics diagnostics;
  const Scene scene = parse_scene(nlohmann::json::parse(R"({
    "materials": {"glass": {"youngs_modulus": 65e9, "poisson_ratio": 0.25, "density": 2900}},
    "pairs": [{"materials": ["glass", "glass"], "restitution": 0.87, "friction": 0.5}],
    "particles": [{"material": "glass", "radius": 6e-5, "position": [0, 6.005e-5, 0]},
                  {"material": "glass", "radius": 6e-5, "position": [0, -6.005e-5, 0]}],
    "timestep": 1e-9, "duration": 1e-6
  })"),
                                  diagnostics);
  EXPECT_TRUE(diagnostics.empty());
  return build_world(scene, 1);
}

std::string divergence_of(const dem::World& world) {
  try {
    check_state_sound(world);
  } catch (const SceneRunDiverged& e) {
    return e.what();
  }
  return "";
}

TEST(SceneChecks, ASoundStateIsAccepted) {
  dem::World world = two_grains_world();
  world.run(20);
  EXPECT_EQ(divergence_of(world), "");
}

TEST(SceneChecks, ANonFiniteVelocityMidRunNamesTheParticleTheStepAndALikelyCause) {
  dem::World world = two_grains_world();
  world.run(20);
  world.mutable_particles().velocity[1].x() = std::nan("");
  const std::string message = divergence_of(world);
  EXPECT_NE(message.find("particle 1 has a position or velocity that is not a finite number at "
                         "step 20"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("likely"), std::string::npos) << message;
}

TEST(SceneChecks, AGrainFasterThanItsMaterialsWaveSpeedMidRunIsADivergence) {
  dem::World world = two_grains_world();
  world.run(20);
  world.mutable_particles().velocity[0].y() = 2000.0;  // sqrt(65e9 / 2900) = 4734 m/s; limit 473
  const std::string message = divergence_of(world);
  EXPECT_NE(message.find("particle 0 moves at 2e+03 m/s at step 20"), std::string::npos) << message;
  EXPECT_NE(message.find("the integration has broken down"), std::string::npos) << message;
}

}  // namespace
}  // namespace gsx::scene
