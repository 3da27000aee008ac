#pragma once
// A flat, rigid, immovable wall: the half-space boundary through `point` with unit `normal`
// pointing into the domain. A particle touches it when its distance to the plane is below its
// radius. Contacts use the same law as particle pairs with R* = r_i and m* = m_i; the wall's
// material enters Y* and G*. A frictionless wall exerts normal forces only.
#include "gsx/dem/types.hpp"

namespace gsx::dem {

struct Wall {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitY();  // normalised by World::add_wall
  int material = 0;
  bool frictional = true;  // false: no tangential force (the z walls of the layer)
};

}  // namespace gsx::dem
