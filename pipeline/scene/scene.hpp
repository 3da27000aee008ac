#pragma once
// Scenes for `gsx simulate`: one DEM run of an explicit set of materials, particles, walls and a
// box, as a LIGGGHTS input script is one run (see docs/simulate.md). Parsing collects every
// problem with its JSON pointer before failing; the engine never sees JSON.
//
// Other kinds of scene content (the sheared layer: packing, plates, loading) plug in as extra
// top-level sections: parse_scene() hands each such key to its SectionParser and reports the
// remaining unknown keys. When an extra section is present, the explicit keys become optional
// (a generated layer needs no "particles" list); the section parser checks what it needs.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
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
  double skin = 0;          // m; 0: the engine's default (0.1 x largest diameter)
  std::vector<std::string> extra_sections;  // keys handled by SectionParsers, in file order

  std::uint64_t steps() const;            // duration / timestep, rounded to nearest
  std::uint64_t output_interval() const;  // output_every / timestep, rounded, >= 1
};

// Parses one extra top-level section (e.g. "layer"), adding problems to `diagnostics` with
// paths under `path`.
using SectionParser =
    std::function<void(const nlohmann::json& value, const std::string& path, Diagnostics&)>;
struct SceneSection {
  std::string key;
  SectionParser parse;
};

// Parses a scene document. Problems go to `diagnostics` (the returned Scene is then incomplete).
Scene parse_scene(const nlohmann::json& document, Diagnostics& diagnostics,
                  std::span<const SceneSection> extra_sections = {});

// A scene file with problems: what() lists every one as "<file>: <path>: <reason>".
class InvalidScene : public std::runtime_error {
 public:
  InvalidScene(const std::string& source, const Diagnostics& diagnostics);
  const Diagnostics& diagnostics() const { return diagnostics_; }

 private:
  Diagnostics diagnostics_;
};

// Reads and parses a scene file; throws InvalidScene (also for unreadable files or bad JSON).
Scene load_scene(const std::filesystem::path& path,
                 std::span<const SceneSection> extra_sections = {});

// The World of an explicit scene, initialised. threads = 0: OMP_NUM_THREADS.
// Throws dem::ConfigError for what the engine refuses.
dem::World build_world(const Scene& scene, int threads);
// The box used when the scene gives none: the particles' bounding box grown by two of the
// largest diameters on every side.
dem::Box default_box(const std::vector<dem::ParticleSpec>& particles);

}  // namespace gsx::scene
