#include <algorithm>

#include "scene/scene.hpp"

namespace gsx::scene {

dem::Box default_box(const std::vector<dem::ParticleSpec>& particles) {
  dem::Box box;
  if (particles.empty()) {
    box.lo = dem::Vec3::Constant(-1);
    box.hi = dem::Vec3::Constant(1);
    return box;
  }
  box.lo = box.hi = particles.front().position;
  double r_max = 0;
  for (const auto& p : particles) {
    box.lo = box.lo.cwiseMin(p.position);
    box.hi = box.hi.cwiseMax(p.position);
    r_max = std::max(r_max, p.radius);
  }
  box.lo -= dem::Vec3::Constant(4 * r_max);
  box.hi += dem::Vec3::Constant(4 * r_max);
  return box;
}

dem::World build_world(const Scene& scene, int threads) {
  dem::WorldParams params;
  params.box = scene.box ? *scene.box : default_box(scene.particles);
  params.gravity = scene.gravity;
  params.timestep = scene.timestep;
  params.skin = scene.skin;
  params.threads = threads;
  dem::World world(scene.materials, params);
  for (const auto& p : scene.particles) world.add_particle(p);
  for (const auto& w : scene.walls) world.add_wall(w);
  world.initialize();
  return world;
}

}  // namespace gsx::scene
