// ShearedLayer::save / load: the World's sections plus the layer's own (layer.hpp).
#include <string>

#include "gsx/dem/checkpoint_world.hpp"
#include "gsx/dem/layer.hpp"
#include "layer_state.hpp"

namespace gsx::dem {
namespace {

constexpr const char* kKind = "gsx.sheared_layer";

Bytes encode_spec(const LayerSpec& s) {
  ByteWriter w;
  w.put(std::string(kKind));
  w.put(static_cast<std::uint64_t>(s.grain_count));
  for (double v :
       {s.d_min, s.d_max, s.length_x, s.thickness_y, s.depth_z, s.loose_solid_fraction}) {
    w.put(v);
  }
  w.put(s.seed);
  for (double v : {s.grain.youngs_modulus, s.grain.poisson_ratio, s.grain.density, s.restitution,
                   s.friction, s.plate_spacing, s.plate_mass, s.timestep, s.skin}) {
    w.put(v);
  }
  return w.take();
}

LayerSpec decode_spec(const Bytes& bytes) {
  ByteReader r(bytes, "layer.spec");
  const std::string kind = r.get_string();
  if (kind != kKind) {
    throw CheckpointError("checkpoint holds a '" + kind + "', not a sheared layer");
  }
  LayerSpec s;
  s.grain_count = static_cast<std::size_t>(r.get<std::uint64_t>());
  for (double* v :
       {&s.d_min, &s.d_max, &s.length_x, &s.thickness_y, &s.depth_z, &s.loose_solid_fraction}) {
    *v = r.get<double>();
  }
  s.seed = r.get<std::uint64_t>();
  for (double* v :
       {&s.grain.youngs_modulus, &s.grain.poisson_ratio, &s.grain.density, &s.restitution,
        &s.friction, &s.plate_spacing, &s.plate_mass, &s.timestep, &s.skin}) {
    *v = r.get<double>();
  }
  r.expect_end();
  return s;
}

Bytes encode_state(const detail::LayerState& s) {
  ByteWriter w;
  w.put(static_cast<std::uint8_t>(s.phase));
  w.put(static_cast<std::uint8_t>(s.load.protocol));
  w.put(s.load.normal_stress);
  w.put(s.load.normal_force);
  const ConsolidationParams& c = s.consolidation;
  for (double v : {c.compression_speed, c.kinetic_energy_tolerance, c.plate_speed_tolerance,
                   c.force_tolerance, c.check_interval, c.max_duration, c.sample_interval}) {
    w.put(v);
  }
  w.put(static_cast<std::int32_t>(c.consecutive_checks));
  for (double v : {s.shear.velocity, s.shear.drive_stiffness, s.shear.sample_interval,
                   s.shear.snapshot_interval}) {
    w.put(v);
  }
  w.put(s.consolidation_start_step);
  w.put(static_cast<std::int32_t>(s.consecutive_checks_met));
  w.put(s.shear_start_step);
  w.put(s.plate_x_at_shear_start);
  w.put(static_cast<std::uint8_t>(s.quasi_static));
  w.put(s.max_inertial_number);
  return w.take();
}

void decode_state(const Bytes& bytes, detail::LayerState& s) {
  ByteReader r(bytes, "layer.state");
  const auto phase = r.get<std::uint8_t>();
  if (phase > static_cast<std::uint8_t>(LayerPhase::kShearing)) {
    throw CheckpointError("checkpoint section 'layer.state': unknown phase " +
                          std::to_string(phase));
  }
  s.phase = static_cast<LayerPhase>(phase);
  const auto protocol = r.get<std::uint8_t>();
  if (protocol > static_cast<std::uint8_t>(LoadingProtocol::kConstantForce)) {
    throw CheckpointError("checkpoint section 'layer.state': unknown loading protocol " +
                          std::to_string(protocol));
  }
  s.load.protocol = static_cast<LoadingProtocol>(protocol);
  s.load.normal_stress = r.get<double>();
  s.load.normal_force = r.get<double>();
  ConsolidationParams& c = s.consolidation;
  for (double* v : {&c.compression_speed, &c.kinetic_energy_tolerance, &c.plate_speed_tolerance,
                    &c.force_tolerance, &c.check_interval, &c.max_duration, &c.sample_interval}) {
    *v = r.get<double>();
  }
  c.consecutive_checks = r.get<std::int32_t>();
  for (double* v : {&s.shear.velocity, &s.shear.drive_stiffness, &s.shear.sample_interval,
                    &s.shear.snapshot_interval}) {
    *v = r.get<double>();
  }
  s.consolidation_start_step = r.get<std::uint64_t>();
  s.consecutive_checks_met = r.get<std::int32_t>();
  s.shear_start_step = r.get<std::uint64_t>();
  s.plate_x_at_shear_start = r.get<double>();
  s.quasi_static = r.get<std::uint8_t>() != 0;
  s.max_inertial_number = r.get<double>();
  r.expect_end();
}

}  // namespace

void ShearedLayer::save(const std::filesystem::path& checkpoint) const {
  CheckpointFile file;
  file.add("layer.spec", encode_spec(state_->spec));
  file.add("layer.state", encode_state(*state_));
  write_world_sections(*state_->world, file);
  file.write(checkpoint);
}

ShearedLayer ShearedLayer::load(const std::filesystem::path& checkpoint, int threads) {
  const CheckpointFile file = CheckpointFile::read(checkpoint);
  auto state = std::make_unique<detail::LayerState>();
  state->spec = decode_spec(file.section("layer.spec"));
  decode_state(file.section("layer.state"), *state);
  WorldRestoreOptions options;
  options.threads = threads;
  detail::LayerState* s = state.get();
  options.before_resume = [s](World& world) { detail::install_top_plate_control(*s, world); };
  state->world = read_world_sections(file, options);
  const std::size_t bodies = state->world->bodies().size();
  if (bodies != 2 || state->spec.grain_count >= state->world->particles().size()) {
    throw CheckpointError("checkpoint " + checkpoint.string() +
                          ": not a sheared layer (plates or grains missing)");
  }
  detail::compute_derived(*state);
  return ShearedLayer(std::move(state));
}

}  // namespace gsx::dem
