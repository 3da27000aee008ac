#pragma once
// Scenes for `gsx simulate`: one DEM run of an explicit set of materials, particles, walls and a
// box, as a LIGGGHTS input script is one run (see docs/simulate.md). Parsing collects every
// problem with its JSON pointer before failing; the engine never sees JSON.
// A scene with a "layer" section is the sheared layer of an experiment instead
// (layer/layer_scene.hpp).
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "experiment/diagnostics.hpp"
#include "gsx/dem/world.hpp"

namespace gsx::scene {

using experiment::Diagnostics;

struct Scene {
  dem::MaterialTable materials;
  std::vector<dem::ParticleSpec> particles;
  std::vector<dem::Wall> walls;
  std::optional<dem::Box> box;  // absent: a closed box around the particles
  dem::Vec3 gravity = dem::Vec3::Zero();
  double timestep = 0;      // s
  double duration = 0;      // s
  double output_every = 0;  // s; 0 when absent (then only the first and last states)
  bool output_vtk = true;   // output.vtk: VTK files of every output and particles.pvd
  double skin = 0;          // m; 0: the engine's default (0.1 x largest diameter)

  std::uint64_t steps() const;            // duration / timestep, rounded to nearest
  std::uint64_t output_interval() const;  // output_every / timestep, rounded, >= 1
};

// Parses a scene document. Problems go to `diagnostics` (the returned Scene is then incomplete).
Scene parse_scene(const nlohmann::json& document, Diagnostics& diagnostics);

// A scene file with problems: what() lists every one as "<file>: <path>: <reason>".
class InvalidScene : public std::runtime_error {
 public:
  InvalidScene(const std::string& source, const Diagnostics& diagnostics);
  const Diagnostics& diagnostics() const { return diagnostics_; }

 private:
  Diagnostics diagnostics_;
};

// Reads and parses a scene file; throws InvalidScene (also for unreadable files or bad JSON).
Scene load_scene(const std::filesystem::path& path);

// The World of an explicit scene, initialised. threads = 0: OMP_NUM_THREADS.
// Throws dem::ConfigError for what the engine refuses.
dem::World build_world(const Scene& scene, int threads);
// The box used when the scene gives none: the particles' bounding box grown by two of the
// largest diameters on every side.
dem::Box default_box(const std::vector<dem::ParticleSpec>& particles);

}  // namespace gsx::scene
