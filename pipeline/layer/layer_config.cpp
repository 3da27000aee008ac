#include "layer/layer_config.hpp"

namespace gsx::layer {

using nlohmann::json;

dem::LayerSpec packing(const json& c) {
  dem::LayerSpec spec;
  spec.grain_count = c.at("particles").at("count").get<std::size_t>();
  spec.d_min = c.at("particles").at("diameter_min").get<double>();
  spec.d_max = c.at("particles").at("diameter_max").get<double>();
  spec.loose_solid_fraction = c.at("particles").at("loose_solid_fraction").get<double>();
  spec.length_x = c.at("box").at("lx").get<double>();
  spec.thickness_y = c.at("box").at("ly").get<double>();
  spec.depth_z = c.at("box").at("lz").get<double>();
  spec.seed = c.at("seed").get<std::uint64_t>();
  spec.grain = dem::Material{c.at("material").at("youngs_modulus").get<double>(),
                             c.at("material").at("poisson_ratio").get<double>(),
                             c.at("material").at("density").get<double>()};
  spec.restitution = c.at("material").at("restitution").get<double>();
  spec.friction = c.at("material").at("friction").get<double>();
  spec.plate_spacing = c.at("plates").value("spacing", 0.0);
  spec.plate_mass = c.at("plates").value("mass", 0.0);
  spec.timestep = c.at("timestep").get<double>();
  spec.skin = c.at("neighbour_skin").get<double>();
  return spec;
}

dem::LayerLoad loading(const json& c) {
  const json& l = c.at("loading");
  dem::LayerLoad load;
  const bool constant_force = l.at("protocol").get<std::string>() == "constant_force";
  load.protocol = constant_force ? dem::LoadingProtocol::kConstantForce
                                 : dem::LoadingProtocol::kConstantPressure;
  load.normal_stress = l.at("confining_stress").get<double>();
  load.normal_force = constant_force ? l.at("normal_force").get<double>() : 0.0;
  return load;
}

dem::ConsolidationParams consolidation(const json& c) {
  const json& k = c.at("consolidation");
  dem::ConsolidationParams params;
  params.compression_speed = k.at("compression_speed").get<double>();
  params.kinetic_energy_tolerance = k.at("kinetic_energy_tolerance").get<double>();
  params.plate_speed_tolerance = k.at("plate_speed_tolerance").get<double>();
  params.force_tolerance = k.at("force_tolerance").get<double>();
  params.check_interval = k.at("check_interval").get<double>();
  params.consecutive_checks = k.at("consecutive_checks").get<int>();
  params.max_duration = k.at("max_duration").get<double>();
  if (k.contains("friction")) params.friction = k.at("friction").get<double>();
  params.sample_interval = c.at("outputs").at("sample_interval").get<double>();
  return params;
}

dem::ShearParams shear(const json& c) {
  dem::ShearParams params;
  params.velocity = c.at("shear").at("velocity").get<double>();
  params.drive_stiffness = c.at("shear").at("drive_stiffness").get<double>();
  params.sample_interval = c.at("outputs").at("sample_interval").get<double>();
  params.snapshot_interval = c.at("outputs").at("snapshot_interval").get<double>();
  return params;
}

SlipSampling slip_sampling(const json& c) {
  const json& o = c.at("outputs");
  // A configuration an older gsx recorded has no slip_margin: it kept one sample interval.
  return {o.at("slip_snapshot_interval").get<double>(), o.at("slip_trigger_drop").get<double>(),
          o.value("slip_margin", 0.0), o.at("slip_snapshots").get<std::size_t>()};
}

LayerConfig layer_config(const json& c) {
  return {packing(c), loading(c), consolidation(c), shear(c),
          c.at("shear").at("displacement").get<double>(),
          c.at("shear").at("segment_displacement").get<double>(), slip_sampling(c),
          // A configuration an older gsx recorded (gsx export reads them) has no vtk.
          c.at("outputs").value("vtk", true)};
}

}  // namespace gsx::layer
