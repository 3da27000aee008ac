#include "scene/layer_scene.hpp"

#include <fstream>
#include <optional>

#include "gsx/dem/packing.hpp"
#include "scene/scene_json.hpp"

namespace gsx::scene {
namespace {

using nlohmann::json;

// Reads the optional quantity `key` of `object` into `target` (unchanged when absent).
bool read(JsonReader& in, const json& object, const std::string& path, const std::string& key,
          std::string_view unit, double& target, bool required = false) {
  const json* v = in.member(object, path, key, required);
  if (v == nullptr) return false;
  const auto q = in.quantity(*v, child(path, key), unit);
  if (q) target = *q;
  return q.has_value();
}

void positive(JsonReader& in, const std::string& path, double value, bool zero_allowed = false) {
  if (zero_allowed ? !(value >= 0) : !(value > 0)) {
    in.problem(path, zero_allowed ? "must be >= 0" : "must be > 0");
  }
}

std::optional<std::uint64_t> whole_number(JsonReader& in, const json& value,
                                          const std::string& path) {
  if (!value.is_number_unsigned()) {
    in.problem(path, "must be a whole number >= 0");
    return std::nullopt;
  }
  return value.get<std::uint64_t>();
}

void parse_grains(JsonReader& in, const json& g, const std::string& path, LayerScene& out) {
  if (!in.object(g, path)) return;
  in.no_unknown_keys(g, path,
                     {"count", "diameter_min", "diameter_max", "seed", "loose_solid_fraction"});
  if (const json* v = in.member(g, path, "count", true)) {
    const auto n = whole_number(in, *v, child(path, "count"));
    if (n && *n == 0) in.problem(child(path, "count"), "must be > 0");
    if (n) out.spec.grain_count = static_cast<std::size_t>(*n);
  }
  if (read(in, g, path, "diameter_min", "m", out.spec.d_min)) {
    positive(in, child(path, "diameter_min"), out.spec.d_min);
  }
  read(in, g, path, "diameter_max", "m", out.spec.d_max);
  if (out.spec.d_max < out.spec.d_min) {
    in.problem(child(path, "diameter_max"), "must be >= diameter_min");
  }
  if (const json* v = in.member(g, path, "seed", false)) {
    if (const auto s = whole_number(in, *v, child(path, "seed"))) out.spec.seed = *s;
  }
  if (read(in, g, path, "loose_solid_fraction", "", out.spec.loose_solid_fraction)) {
    const double f = out.spec.loose_solid_fraction;
    if (!(f > 0 && f <= dem::kMaxLooseSolidFraction)) {
      in.problem(child(path, "loose_solid_fraction"),
                 "must be in (0, " + std::to_string(dem::kMaxLooseSolidFraction) + "]");
    }
  }
}

void parse_size(JsonReader& in, const json& s, const std::string& path, LayerScene& out) {
  if (!in.object(s, path)) return;
  in.no_unknown_keys(s, path, {"lx", "ly", "lz"});
  if (read(in, s, path, "lx", "m", out.spec.length_x, true)) {
    positive(in, child(path, "lx"), out.spec.length_x);
  }
  if (read(in, s, path, "ly", "m", out.spec.thickness_y, true)) {
    positive(in, child(path, "ly"), out.spec.thickness_y);
  }
  if (read(in, s, path, "lz", "m", out.spec.depth_z, true)) {
    positive(in, child(path, "lz"), out.spec.depth_z);
  }
}

void parse_plates(JsonReader& in, const json& p, const std::string& path, LayerScene& out) {
  if (!in.object(p, path)) return;
  in.no_unknown_keys(p, path, {"mass", "spacing"});
  if (read(in, p, path, "mass", "kg", out.spec.plate_mass)) {
    positive(in, child(path, "mass"), out.spec.plate_mass);
  }
  if (read(in, p, path, "spacing", "m", out.spec.plate_spacing)) {
    positive(in, child(path, "spacing"), out.spec.plate_spacing);
  }
}

void parse_loading(JsonReader& in, const json& l, const std::string& path, LayerScene& out) {
  if (!in.object(l, path)) return;
  in.no_unknown_keys(l, path, {"protocol", "confining_stress", "normal_force"});
  const json* p = in.member(l, path, "protocol", true);
  const auto protocol = p ? in.string(*p, child(path, "protocol")) : std::nullopt;
  if (!protocol) return;
  if (*protocol == "constant_pressure") {
    out.load.protocol = dem::LoadingProtocol::kConstantPressure;
    if (read(in, l, path, "confining_stress", "Pa", out.load.normal_stress, true)) {
      positive(in, child(path, "confining_stress"), out.load.normal_stress);
    }
    if (l.contains("normal_force")) {
      in.problem(child(path, "normal_force"),
                 "not used by constant_pressure (give confining_stress)");
    }
  } else if (*protocol == "constant_force") {
    out.load.protocol = dem::LoadingProtocol::kConstantForce;
    if (read(in, l, path, "normal_force", "N", out.load.normal_force, true)) {
      positive(in, child(path, "normal_force"), out.load.normal_force);
    }
    if (l.contains("confining_stress")) {
      in.problem(child(path, "confining_stress"), "not used by constant_force (give normal_force)");
    }
  } else {
    in.problem(child(path, "protocol"),
               "unknown protocol \"" + *protocol + "\"; use constant_pressure or constant_force");
  }
}

void parse_consolidation(JsonReader& in, const json& c, const std::string& path, LayerScene& out) {
  if (!in.object(c, path)) return;
  in.no_unknown_keys(
      c, path,
      {"compression_speed", "kinetic_energy_tolerance", "plate_speed_tolerance", "force_tolerance",
       "check_interval", "consecutive_checks", "max_duration", "friction"});
  dem::ConsolidationParams& p = out.consolidation;
  const std::pair<const char*, std::pair<std::string_view, double*>> fields[] = {
      {"compression_speed", {"m/s", &p.compression_speed}},
      {"kinetic_energy_tolerance", {"", &p.kinetic_energy_tolerance}},
      {"plate_speed_tolerance", {"m/s", &p.plate_speed_tolerance}},
      {"force_tolerance", {"", &p.force_tolerance}},
      {"check_interval", {"s", &p.check_interval}},
      {"max_duration", {"s", &p.max_duration}}};
  for (const auto& [key, field] : fields) {
    if (read(in, c, path, key, field.first, *field.second)) {
      positive(in, child(path, key), *field.second);
    }
  }
  if (const json* v = in.member(c, path, "consecutive_checks", false)) {
    const auto n = whole_number(in, *v, child(path, "consecutive_checks"));
    if (n && *n == 0) in.problem(child(path, "consecutive_checks"), "must be >= 1");
    if (n) p.consecutive_checks = static_cast<int>(*n);
  }
  double friction = 0;
  if (read(in, c, path, "friction", "", friction)) {
    positive(in, child(path, "friction"), friction, true);
    p.friction = friction;
  }
}

void parse_shear(JsonReader& in, const json& s, const std::string& path, LayerScene& out) {
  if (!in.object(s, path)) return;
  in.no_unknown_keys(s, path, {"velocity", "drive_stiffness", "duration"});
  if (read(in, s, path, "velocity", "m/s", out.shear.velocity, true)) {
    positive(in, child(path, "velocity"), out.shear.velocity, true);
  }
  if (read(in, s, path, "drive_stiffness", "N/m", out.shear.drive_stiffness)) {
    positive(in, child(path, "drive_stiffness"), out.shear.drive_stiffness);
  }
  if (read(in, s, path, "duration", "s", out.shear_duration, true)) {
    positive(in, child(path, "duration"), out.shear_duration);
  }
}

void parse_output(JsonReader& in, const json& o, const std::string& path, LayerScene& out) {
  if (!in.object(o, path)) return;
  in.no_unknown_keys(o, path, {"timeseries_every", "snapshots_every", "checkpoints_every"});
  if (read(in, o, path, "timeseries_every", "s", out.shear.sample_interval, true)) {
    positive(in, child(path, "timeseries_every"), out.shear.sample_interval);
  }
  out.shear.snapshot_interval = 0;
  if (read(in, o, path, "snapshots_every", "s", out.shear.snapshot_interval)) {
    positive(in, child(path, "snapshots_every"), out.shear.snapshot_interval);
  }
  if (read(in, o, path, "checkpoints_every", "s", out.checkpoint_every)) {
    positive(in, child(path, "checkpoints_every"), out.checkpoint_every);
  }
}

void parse_layer(const json& value, const std::string& path, Diagnostics& diagnostics,
                 LayerScene& out) {
  JsonReader in(diagnostics);
  if (!in.object(value, path)) return;
  in.no_unknown_keys(
      value, path,
      {"material", "grains", "size", "plates", "loading", "consolidation", "shear", "output"});
  if (const json* v = in.member(value, path, "material", true)) {
    if (const auto name = in.string(*v, child(path, "material"))) out.material = *name;
  }
  if (const json* v = in.member(value, path, "grains", true)) {
    parse_grains(in, *v, child(path, "grains"), out);
  }
  if (const json* v = in.member(value, path, "size", true)) {
    parse_size(in, *v, child(path, "size"), out);
  }
  if (const json* v = in.member(value, path, "plates", false)) {
    parse_plates(in, *v, child(path, "plates"), out);
  }
  if (const json* v = in.member(value, path, "loading", true)) {
    parse_loading(in, *v, child(path, "loading"), out);
  }
  if (const json* v = in.member(value, path, "consolidation", false)) {
    parse_consolidation(in, *v, child(path, "consolidation"), out);
  }
  if (const json* v = in.member(value, path, "shear", true)) {
    parse_shear(in, *v, child(path, "shear"), out);
  }
  if (const json* v = in.member(value, path, "output", true)) {
    parse_output(in, *v, child(path, "output"), out);
  }
  // Consolidation rows go to the same time series, at the same interval.
  out.consolidation.sample_interval = out.shear.sample_interval;
}

}  // namespace

SceneSection layer_section(LayerScene& out) {
  return {"layer", [&out](const json& value, const std::string& path, Diagnostics& diagnostics) {
            parse_layer(value, path, diagnostics, out);
          }};
}

void resolve_layer(const Scene& scene, LayerScene& layer, Diagnostics& diagnostics) {
  JsonReader in(diagnostics);
  const char* unused = "not used by a layer scene, which generates its grains, plates and walls";
  if (!scene.particles.empty()) in.problem("/particles", unused);
  if (!scene.walls.empty()) in.problem("/walls", unused);
  if (scene.box) in.problem("/box", unused);
  if (scene.duration > 0)
    in.problem("/duration", "not used by a layer scene; give /layer/shear/duration");
  if (scene.output_every > 0)
    in.problem("/output", "not used by a layer scene; give /layer/output");
  if (scene.gravity != dem::Vec3::Zero()) in.problem("/gravity", "a layer scene has no gravity");
  if (scene.timestep > 0) {
    layer.spec.timestep = scene.timestep;
  } else {
    in.problem("/timestep", "required for a layer scene (the paper's is 15 ns)");
  }
  if (scene.skin > 0) layer.spec.skin = scene.skin;
  if (layer.material.empty()) return;
  const auto m = scene.materials.find(layer.material);
  if (!m) {
    in.problem("/layer/material",
               "unknown material \"" + layer.material + "\"; define it in /materials");
    return;
  }
  layer.spec.grain = scene.materials.material(*m);
  if (!scene.materials.has_pair(*m, *m)) {
    in.problem("/pairs", "needs an entry for [\"" + layer.material + "\", \"" + layer.material +
                             "\"] (the layer's grain-grain and grain-plate contacts)");
    return;
  }
  layer.spec.restitution = scene.materials.pair(*m, *m).restitution;
  layer.spec.friction = scene.materials.pair(*m, *m).friction;
}

LoadedScene load_scene_file(const std::filesystem::path& path) {
  LayerScene layer;
  const SceneSection section = layer_section(layer);
  LoadedScene loaded;
  loaded.scene = load_scene(path, {&section, 1});
  std::ifstream file(path);
  loaded.document = json::parse(file);  // load_scene has read and parsed it already
  if (!loaded.document.contains("layer")) return loaded;
  Diagnostics diagnostics;
  resolve_layer(loaded.scene, layer, diagnostics);
  if (!diagnostics.empty()) throw InvalidScene(path.string(), diagnostics);
  loaded.layer = std::move(layer);
  return loaded;
}

}  // namespace gsx::scene
