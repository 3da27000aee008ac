// Writes the benchmark layer (layer_bench_system.hpp) as a LIGGGHTS data file plus a file of
// LIGGGHTS variables, so that bench/liggghts runs exactly the same grains, plates and box.
// Usage: dem_layer_to_liggghts OUT.data OUT.vars
// Atom types: 1 gouge, 2 bottom plate, 3 top plate (type 4 is the frictionless z walls).
#include <cstdio>
#include <fstream>
#include <iostream>

#include "gsx/dem/world.hpp"
#include "layer_bench_system.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: dem_layer_to_liggghts OUT.data OUT.vars\n";
    return 2;
  }
  const gsx::dem::ShearedLayer layer = gsx::bench::bench_layer(1);
  const gsx::dem::World& world = layer.world();
  const gsx::dem::Particles& p = world.particles();
  const gsx::dem::LayerSpec& spec = layer.spec();
  double y_lo = 0;
  double y_hi = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    y_lo = std::min(y_lo, p.position[i].y() - p.radius[i]);
    y_hi = std::max(y_hi, p.position[i].y() + p.radius[i]);
  }
  // Room for the top plate to move; a LIGGGHTS atom leaving a fixed boundary is lost.
  y_lo -= spec.d_max;
  y_hi += 4 * spec.d_max;
  std::ofstream data(argv[1]);
  data.precision(17);
  data << "LIGGGHTS data file: the gsx benchmark layer\n\n"
       << p.size() << " atoms\n4 atom types\n\n"
       << "0 " << spec.length_x << " xlo xhi\n"
       << y_lo << " " << y_hi << " ylo yhi\n"
       << "0 " << spec.depth_z << " zlo zhi\n\nAtoms\n\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    const int type = p.body[i] + 2;  // -1 gouge -> 1, plates 0, 1 -> 2, 3
    data << i + 1 << " " << type << " " << 2 * p.radius[i] << " " << spec.grain.density << " "
         << p.position[i].x() << " " << p.position[i].y() << " " << p.position[i].z() << "\n";
  }
  data << "\nVelocities\n\n";
  for (std::size_t i = 0; i < p.size(); ++i) {
    data << i + 1 << " " << p.velocity[i].x() << " " << p.velocity[i].y() << " "
         << p.velocity[i].z() << " " << p.angular_velocity[i].x() << " "
         << p.angular_velocity[i].y() << " " << p.angular_velocity[i].z() << "\n";
  }
  std::ofstream vars(argv[2]);
  vars.precision(17);
  vars << "variable lz equal " << spec.depth_z << "\n"
       << "variable youngs equal " << spec.grain.youngs_modulus << "\n"
       << "variable poisson equal " << spec.grain.poisson_ratio << "\n"
       << "variable restitution equal " << spec.restitution << "\n"
       << "variable friction equal " << spec.friction << "\n"
       << "variable dt equal " << spec.timestep << "\n"
       << "variable skin equal " << spec.skin << "\n"
       << "variable vshear equal " << layer.shear_params().velocity << "\n";
  std::cout << "atoms=" << p.size() << " grains=" << spec.grain_count << "\n";
  return data && vars ? 0 : 1;
}
