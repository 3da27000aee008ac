#pragma once
// Cell list + Verlet list with a skin. The list holds every pair i < j whose (minimum-image)
// distance is below r_i + r_j + skin, except two members of the same rigid body; it is rebuilt
// when the largest displacement since the last build exceeds skin / 2, so no pair can come into
// contact unseen. Pairs are sorted by (i, j).
#include <cstdint>
#include <vector>

#include "gsx/dem/box.hpp"
#include "gsx/dem/particles.hpp"

namespace gsx::dem {

class NeighborList {
 public:
  // Builds the list with `threads` OpenMP threads (the result does not depend on it).
  void build(const Particles& particles, const Box& box, double skin, int threads);
  // The squared distance particle i moved since the last build if it is now at x (minimum
  // image: a wrap is not a move). For the integrator's loop, which knows the positions first.
  double squared_displacement(std::size_t i, const Vec3& x, const PeriodicImage& image) const {
    return image(x - position_at_build_[i]).squaredNorm();
  }
  // True when the largest squared displacement of the n particles since the last build exceeds
  // (skin / 2)^2, or the list was never built for n particles.
  bool needs_rebuild(double largest_squared_displacement, std::size_t n) const {
    return !built_for(n) || largest_squared_displacement > 0.25 * skin_ * skin_;
  }
  bool built_for(std::size_t n) const { return builds_ > 0 && position_at_build_.size() == n; }

  std::size_t pair_count() const { return first_.size(); }
  const std::vector<std::int32_t>& first() const { return first_; }    // i of each pair
  const std::vector<std::int32_t>& second() const { return second_; }  // j of each pair, j > i
  // Pairs whose first particle is i: [pair_begin()[i], pair_begin()[i + 1]).
  const std::vector<std::int32_t>& pair_begin() const { return pair_begin_; }
  double skin() const { return skin_; }
  std::uint64_t builds() const { return builds_; }

 private:
  std::vector<std::int32_t> first_, second_, pair_begin_;
  std::vector<Vec3> position_at_build_;
  // Cell grid scratch (kept to avoid reallocating at every build).
  std::vector<std::int32_t> cell_begin_, cell_particles_, particle_cell_, count_;
  double skin_ = 0;
  std::uint64_t builds_ = 0;
};

}  // namespace gsx::dem
