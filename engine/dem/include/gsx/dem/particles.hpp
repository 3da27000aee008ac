#pragma once
// Particle state, as tightly packed arrays (one entry per particle; the index is the particle's
// stable id and never changes). All of it is public so that checkpoints can write and restore it
// bit-exactly; during a run only World writes it.
#include <array>
#include <cstdint>
#include <vector>

#include "gsx/dem/types.hpp"

namespace gsx::dem {

// What a user gives to create a particle; mass = rho 4/3 pi r^3 and inertia = 2/5 m r^2 follow.
struct ParticleSpec {
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();
  double radius = 0;
  int material = 0;
};

struct Particles {
  std::vector<Vec3> position;  // wrapped into the box on periodic axes
  std::vector<Vec3> velocity;
  std::vector<Vec3> angular_velocity;
  std::vector<Vec3> force;   // total force of the latest evaluation (contacts, gravity)
  std::vector<Vec3> torque;  // total torque of the latest evaluation
  std::vector<std::array<std::int32_t, 3>> image;  // periodic crossings (unwrapped = x + image L)
  std::vector<double> radius;
  std::vector<double> mass;
  std::vector<double> inertia;  // 2/5 m r^2
  std::vector<std::int32_t> material;
  std::vector<std::int32_t> body;  // -1: free grain; k >= 0: member of rigid body k

  std::size_t size() const { return position.size(); }
  bool is_free(std::size_t i) const { return body[i] < 0; }
  // Unwrapped position (x + image * L on periodic axes).
  Vec3 unwrapped_position(std::size_t i, const Vec3& box_length) const {
    Vec3 x = position[i];
    for (int a = 0; a < 3; ++a) x[a] += image[i][a] * box_length[a];
    return x;
  }
};

}  // namespace gsx::dem
