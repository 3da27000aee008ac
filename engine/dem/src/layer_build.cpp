// ShearedLayer::pack: the generated packing between two corrugated plates (layer.hpp).
#include <algorithm>
#include <stdexcept>
#include <string>

#include "gsx/dem/layer.hpp"
#include "gsx/dem/packing.hpp"
#include "gsx/dem/plate_grains.hpp"
#include "layer_state.hpp"

namespace gsx::dem {
namespace {

using detail::require;

void validate(const LayerSpec& s) {
  require(s.grain_count > 0, "layer.grain_count", "must be > 0");
  require(s.d_min > 0, "layer.d_min", "must be > 0");
  require(s.d_max >= s.d_min, "layer.d_max", "must be >= d_min");
  require(s.length_x >= 3 * s.d_max, "layer.length_x", "must be at least 3 d_max");
  require(s.depth_z >= s.d_max, "layer.depth_z", "must be at least d_max");
  require(s.thickness_y > 0, "layer.thickness_y", "must be > 0");
  require(s.loose_solid_fraction > 0 && s.loose_solid_fraction <= kMaxLooseSolidFraction,
          "layer.loose_solid_fraction",
          "must be in (0, " + std::to_string(kMaxLooseSolidFraction) + "]");
  require(s.restitution > 0 && s.restitution <= 1, "layer.restitution", "must be in (0, 1]");
  require(s.friction >= 0, "layer.friction", "must be >= 0");
  require(s.plate_spacing >= 0, "layer.plate_spacing", "must be >= 0");
  require(s.plate_mass >= 0, "layer.plate_mass", "must be >= 0 (0: the mass of its grains)");
  require(s.timestep > 0, "layer.timestep", "must be > 0");
  require(s.skin >= 0, "layer.skin", "must be >= 0");
}

void add_grains(World& world, const SpherePacking& grains, std::vector<std::int32_t>* ids) {
  for (std::size_t i = 0; i < grains.radii.size(); ++i) {
    ParticleSpec p;
    p.position = grains.positions[i];
    p.radius = grains.radii[i];
    const int id = world.add_particle(p);
    if (ids != nullptr) ids->push_back(id);
  }
}

}  // namespace

ShearedLayer ShearedLayer::pack(const LayerSpec& spec, int threads) {
  validate(spec);
  // The gouge sits above the bottom plate's grains (centres at y = 0, radii <= d_max / 2).
  const double y0 = 0.5 * spec.d_max;
  const double loose_height = static_cast<double>(spec.grain_count) *
                              mean_sphere_volume(spec.d_min, spec.d_max) /
                              (spec.loose_solid_fraction * spec.length_x * spec.depth_z);
  const double height = std::max(spec.thickness_y, loose_height);
  PackingParams packing;
  packing.count = spec.grain_count;
  packing.d_min = spec.d_min;
  packing.d_max = spec.d_max;
  packing.lo = Vec3(0, y0, 0);
  packing.hi = Vec3(spec.length_x, y0 + height, spec.depth_z);
  packing.periodic = {true, false, false};
  packing.seed = spec.seed;
  const SpherePacking gouge = generate_packing(packing);

  PlateGrainLayout plate;
  plate.length_x = spec.length_x;
  plate.depth_z = spec.depth_z;
  plate.d_min = spec.d_min;
  plate.d_max = spec.d_max;
  plate.spacing = spec.plate_spacing;
  plate.y = 0;
  plate.seed = spec.seed + 1;
  const SpherePacking bottom = make_plate_grains(plate);
  plate.y = y0 + height + 0.5 * spec.d_max;
  plate.seed = spec.seed + 2;
  const SpherePacking top = make_plate_grains(plate);

  MaterialTable materials;
  const int glass = materials.add_material("grain", spec.grain);  // detail::kGrainMaterial
  materials.set_pair(glass, glass, {spec.restitution, spec.friction});
  WorldParams params;
  params.box.lo = Vec3(0, -spec.d_max, 0);
  params.box.hi = Vec3(spec.length_x, plate.y + spec.d_max, spec.depth_z);
  params.box.periodic = {true, false, false};
  params.timestep = spec.timestep;
  params.skin = spec.skin;
  params.threads = threads;

  auto state = std::make_unique<detail::LayerState>();
  state->spec = spec;
  state->world = std::make_unique<World>(std::move(materials), params);
  World& world = *state->world;
  add_grains(world, gouge, nullptr);
  RigidBodySpec bottom_body;
  add_grains(world, bottom, &bottom_body.members);
  RigidBodySpec top_body;
  add_grains(world, top, &top_body.members);
  // Frictionless flat walls bound the depth (Fig. 1a).
  world.add_wall({Vec3(0, 0, 0), Vec3::UnitZ(), glass, false});
  world.add_wall({Vec3(0, 0, spec.depth_z), -Vec3::UnitZ(), glass, false});

  world.add_body(bottom_body);  // all axes fixed
  top_body.motion = {AxisMotion::kPrescribed, AxisMotion::kPrescribed, AxisMotion::kFixed};
  top_body.mass = spec.plate_mass;
  if (top_body.mass == 0) {
    for (std::int32_t m : top_body.members) top_body.mass += world.particles().mass[m];
  }
  world.add_body(top_body);
  detail::install_top_plate_control(*state, world);
  world.initialize();
  detail::compute_derived(*state);
  return ShearedLayer(std::move(state));
}

}  // namespace gsx::dem
