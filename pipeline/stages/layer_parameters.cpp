#include "stages/layer_parameters.hpp"

namespace gsx::stages {

using nlohmann::json;

dem::LayerSpec layer_spec(const json& p) {
  dem::LayerSpec spec;
  spec.grain_count = p["particles"]["count"].get<std::size_t>();
  spec.d_min = p["particles"]["diameter_min"].get<double>();
  spec.d_max = p["particles"]["diameter_max"].get<double>();
  spec.loose_solid_fraction = p["particles"]["loose_solid_fraction"].get<double>();
  spec.length_x = p["box"]["lx"].get<double>();
  spec.thickness_y = p["box"]["ly"].get<double>();
  spec.depth_z = p["box"]["lz"].get<double>();
  spec.seed = p["seed"].get<std::uint64_t>();
  spec.grain = dem::Material{p["material"]["youngs_modulus"].get<double>(),
                             p["material"]["poisson_ratio"].get<double>(),
                             p["material"]["density"].get<double>()};
  spec.restitution = p["material"]["restitution"].get<double>();
  spec.friction = p["material"]["friction"].get<double>();
  spec.plate_spacing = p["plates"].value("spacing", 0.0);
  spec.plate_mass = p["plates"].value("mass", 0.0);
  spec.timestep = p["timestep"].get<double>();
  spec.skin = p["neighbour_skin"].get<double>();
  return spec;
}

dem::LayerLoad layer_load(const json& loading) {
  dem::LayerLoad load;
  const bool constant_force = loading["protocol"].get<std::string>() == "constant_force";
  load.protocol = constant_force ? dem::LoadingProtocol::kConstantForce
                                 : dem::LoadingProtocol::kConstantPressure;
  load.normal_stress = loading["confining_stress"].get<double>();
  load.normal_force = constant_force ? loading["normal_force"].get<double>() : 0.0;
  return load;
}

dem::ConsolidationParams consolidation_params(const json& p) {
  const json& c = p["consolidation"];
  dem::ConsolidationParams params;
  params.compression_speed = c["compression_speed"].get<double>();
  params.kinetic_energy_tolerance = c["kinetic_energy_tolerance"].get<double>();
  params.plate_speed_tolerance = c["plate_speed_tolerance"].get<double>();
  params.force_tolerance = c["force_tolerance"].get<double>();
  params.check_interval = c["check_interval"].get<double>();
  params.consecutive_checks = c["consecutive_checks"].get<int>();
  params.max_duration = c["max_duration"].get<double>();
  if (c.contains("friction")) params.friction = c["friction"].get<double>();
  params.sample_interval = p["sample_interval"].get<double>();
  return params;
}

dem::ShearParams shear_params(const json& p) {
  dem::ShearParams params;
  params.velocity = p["velocity"].get<double>();
  params.drive_stiffness = p["drive_stiffness"].get<double>();
  params.sample_interval = p["outputs"]["sample_interval"].get<double>();
  params.snapshot_interval = p["outputs"]["snapshot_interval"].get<double>();
  return params;
}

}  // namespace gsx::stages
