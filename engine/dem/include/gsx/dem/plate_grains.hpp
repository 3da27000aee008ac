#pragma once
// The grains of a corrugated plate: one layer of spheres on a regular x-z grid in the plane
// y = const, with diameters drawn uniform in [d_min, d_max], later glued to a rigid body.
// The x spacing divides length_x exactly, so the plate is seamless across the periodic x faces;
// the rows span z in [d_max/2, depth_z - d_max/2], clear of the z walls.
#include <cstdint>

#include "gsx/dem/packing.hpp"

namespace gsx::dem {

struct PlateGrainLayout {
  double length_x = 0.0;  // m, the periodic x length of the layer
  double depth_z = 0.0;   // m, the distance between the z walls
  double y = 0.0;         // m, the plane of the grain centres
  double d_min = 90e-6;   // m
  double d_max = 150e-6;  // m
  // Target centre-to-centre distance; 0 means the mean diameter, which leaves every gap between
  // neighbouring plate grains narrower than d_min so no gouge grain passes through the plate.
  double spacing = 0.0;
  std::uint64_t seed = 1;
};

// Grains ordered by x index, then z index.
SpherePacking make_plate_grains(const PlateGrainLayout& layout);

}  // namespace gsx::dem
