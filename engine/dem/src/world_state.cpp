// Enumerating and restoring contact state, contact records and energies.
#include <algorithm>
#include <cmath>

#include "gsx/dem/world.hpp"

namespace gsx::dem {

std::vector<ContactHistoryEntry> World::contact_history() const {
  return history_.entries(neighbors_);
}

void World::restore_contact_history(std::span<const ContactHistoryEntry> entries) {
  if (initialized_) throw ConfigError("restore_contact_history after initialize() or resume()");
  history_.set_pending(entries);
}

std::vector<ContactRecord> World::contacts() const {
  std::vector<ContactRecord> out;
  if (!records_valid_) return out;
  const Particles& p = particles_;
  const auto& begin = neighbors_.pair_begin();
  const auto& second = neighbors_.second();
  const std::size_t nw = walls_.size();
  const int nm = materials_.size();
  const PeriodicImage minimum_image(params_.box);
  for (std::size_t i = 0; i + 1 < begin.size(); ++i) {
    for (std::int32_t q = begin[i]; q < begin[i + 1]; ++q) {
      if (!history_.pair_touches(static_cast<std::size_t>(q))) continue;
      const std::int32_t j = second[q];
      const ContactScalars& s = pair_scalars_[q];
      const HertzHistoryParams& params = pair_params_[p.material[i] * nm + p.material[j]];
      const double sqrt_rd = std::sqrt(equivalent_radius(p.radius[i], p.radius[j]) * s.overlap);
      ContactRecord r;
      r.i = static_cast<std::int32_t>(i);
      r.j = j;
      r.overlap = s.overlap;
      r.fn = s.fn;
      r.ft = std::sqrt(s.ft_squared);
      r.kn = (4.0 / 3.0) * params.youngs_modulus * sqrt_rd;
      r.kt = 8.0 * params.shear_modulus * sqrt_rd;
      r.normal = minimum_image(p.position[i] - p.position[j]).normalized();
      r.force = pair_force_[q];
      out.push_back(r);
    }
    for (std::size_t k = 0; k < nw; ++k) {
      const std::size_t slot = i * nw + k;
      if (!history_.wall_touches(slot)) continue;
      const ContactScalars& s = wall_scalars_[slot];
      const HertzHistoryParams& params = wall_params_[k * nm + p.material[i]];
      const double sqrt_rd = std::sqrt(p.radius[i] * s.overlap);
      ContactRecord r;
      r.i = static_cast<std::int32_t>(i);
      r.j = wall_partner(static_cast<int>(k));
      r.overlap = s.overlap;
      r.fn = s.fn;
      r.ft = std::sqrt(s.ft_squared);
      r.kn = (4.0 / 3.0) * params.youngs_modulus * sqrt_rd;
      r.kt = 8.0 * params.shear_modulus * sqrt_rd;
      r.normal = walls_[k].normal;
      r.force = wall_force_[slot];
      out.push_back(r);
    }
  }
  return out;
}

double World::kinetic_energy() const {
  const Particles& p = particles_;
  double e = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.body[i] >= 0) continue;
    e += 0.5 * p.mass[i] * p.velocity[i].squaredNorm() +
         0.5 * p.inertia[i] * p.angular_velocity[i].squaredNorm();
  }
  for (const RigidBody& b : bodies_) e += 0.5 * b.mass * b.velocity.squaredNorm();
  return e;
}

double World::elastic_energy() const {
  // contacts() and contact_history() enumerate the touching contacts in the same order.
  const std::vector<ContactRecord> records = contacts();
  const std::vector<ContactHistoryEntry> history = contact_history();
  double e = 0;
  for (std::size_t c = 0; c < records.size(); ++c) {
    const ContactRecord& r = records[c];
    e += 0.4 * r.kn * r.overlap * r.overlap;        // Hertz: 8/15 Y* sqrt(R*) delta^(5/2)
    e += 0.5 * r.kt * history[c].xi.squaredNorm();  // tangential spring
  }
  return e;
}

}  // namespace gsx::dem
