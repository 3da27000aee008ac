#pragma once
// World: particles, walls, rigid bodies and the time loop.
//
// One step, in this fixed order (velocity Verlet):
//   1. half-kick   free grains: v += dt/2 F/m, w += dt/2 T/I; free body axes:
//                  V += dt/2 (contact_force + external_force + M g) / M
//   2. drift       free grains: x += dt v; bodies on non-fixed axes: X += dt V
//   3. wrap        free grains into [lo, hi) on periodic axes (image counters follow)
//   4. bodies      members: x = wrap(X + offset), v = V, w = 0
//   5. neighbours  rebuilt if some particle moved more than skin/2 since the last build
//   6. forces      contact forces and torques (eqs. 3-8, damping from the half-step velocities),
//                  gravity on free grains, body sums
//   7. controllers each body's controller, in body order (may set external_force, velocity)
//   8. half-kick   as 1, with the new forces (members take their body's new velocity)
//   9. clock       step += 1, time += dt
//  10. observers   in the order they were added
//
// Determinism: pair forces go to per-pair slots; each particle then sums its contacts in
// ascending partner id (walls last, in wall order) and body sums run over members in ascending
// id. Results are bit-identical for any thread count and whatever the neighbour-list history.
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "gsx/dem/box.hpp"
#include "gsx/dem/contact_history.hpp"
#include "gsx/dem/contact_history_store.hpp"
#include "gsx/dem/equivalent_properties.hpp"
#include "gsx/dem/force_split.hpp"
#include "gsx/dem/material.hpp"
#include "gsx/dem/neighbor_list.hpp"
#include "gsx/dem/particles.hpp"
#include "gsx/dem/rigid_body.hpp"
#include "gsx/dem/team_size_governor.hpp"
#include "gsx/dem/timestep.hpp"
#include "gsx/dem/wall.hpp"

namespace gsx::dem {

struct WorldParams {
  Box box;
  Vec3 gravity = Vec3::Zero();
  double timestep = 0;
  double skin = 0;  // Verlet skin [m]; 0 picks 0.1 * the largest diameter
  int threads = 0;  // 0: OpenMP's default (OMP_NUM_THREADS)
  double max_rayleigh_fraction = kDefaultRayleighFraction;
};

using StepObserver = std::function<void(const class World& world)>;

class World {
 public:
  World(MaterialTable materials, WorldParams params);

  // --- Building (before initialize()) ---------------------------------------------------------
  int add_particle(const ParticleSpec& spec);
  int add_wall(const Wall& wall);
  int add_body(const RigidBodySpec& spec);
  void set_body_controller(int body, BodyController controller);
  void add_observer(StepObserver observer);

  // Validates (pair entries for every material pair in use, timestep guardrail, box large enough
  // for the periodic axes, bodies), builds the neighbour list and computes the forces of the
  // initial state without advancing the tangential history (as LIGGGHTS' setup). Throws
  // ConfigError.
  void initialize();
  // For a restored checkpoint: validates as initialize() and builds the neighbour list, but keeps
  // the forces, torques and body sums as restored, so the next step is bit-identical to the step
  // the original run would have taken. Call restore_contact_history() and set_clock() first.
  void resume();

  // --- Running ---------------------------------------------------------------------------------
  void step();
  void run(std::uint64_t steps);
  // Between steps: replaces the friction coefficient of the material pair a-b (which must have an
  // entry) from the next force evaluation on. A sticking spring above the new cap mu |F_n| is
  // truncated there, as any sliding contact. Throws ConfigError.
  void set_pair_friction(int a, int b, double friction);

  // --- State (all of it: what a checkpoint writes) ---------------------------------------------
  const Particles& particles() const { return particles_; }
  Particles& mutable_particles() { return particles_; }  // for restoring; not during a run
  const std::vector<RigidBody>& bodies() const { return bodies_; }
  std::vector<RigidBody>& mutable_bodies() { return bodies_; }
  const std::vector<Wall>& walls() const { return walls_; }
  const MaterialTable& materials() const { return materials_; }
  const WorldParams& params() const { return params_; }
  const Box& box() const { return params_.box; }
  std::uint64_t step_count() const { return step_; }
  double time() const { return time_; }
  void set_clock(std::uint64_t step, double time);
  // The tangential history of every contact touching at the latest evaluation, sorted by (i, j)
  // with walls (j < 0) after the particle partners of i in wall order.
  std::vector<ContactHistoryEntry> contact_history() const;
  // Replaces the tangential history (before resume()).
  void restore_contact_history(std::span<const ContactHistoryEntry> entries);

  // --- Results of the latest force evaluation ---------------------------------------------------
  // Every contact with positive overlap, sorted like contact_history().
  std::vector<ContactRecord> contacts() const;
  // Translational + rotational kinetic energy of the free grains, and of the moving bodies.
  double kinetic_energy() const;
  // Elastic energy stored in the contacts: 2/5 k_n delta^2 (Hertz) + |F_t spring|^2 / (2 k_t).
  double elastic_energy() const;
  const HertzHistoryParams& pair_params(int material_a, int material_b) const;
  int threads() const { return threads_; }
  std::uint64_t neighbor_builds() const { return neighbors_.builds(); }
  const NeighborList& neighbor_list() const { return neighbors_; }

 private:
  struct ContactScalars {  // for records
    double overlap, fn, ft_squared;
  };

  void prepare();
  void validate() const;
  void build_pair_params();
  void rebuild_neighbors();  // a new list; the history is handed over by (i, j)
  void compute_forces(bool update_history);
  // Steps 1-4; returns the largest squared move since the list build (0 if none).
  double kick_drift_place();
  void half_kick();
  void kick_bodies();
  void wrap_free_particles();
  void place_member(const RigidBody& b, std::size_t k);
  void place_members();
  void sum_body_forces();

  MaterialTable materials_;
  WorldParams params_;
  Particles particles_;
  std::vector<Wall> walls_;
  std::vector<RigidBody> bodies_;
  std::vector<BodyController> controllers_;
  std::vector<StepObserver> observers_;
  std::vector<HertzHistoryParams> pair_params_;  // materials x materials
  std::vector<HertzHistoryParams> wall_params_;  // walls x materials (friction 0 if frictionless)
  NeighborList neighbors_;
  ContactHistoryStore history_;  // per pair of neighbors_ and per particle x wall
  // Per pair of the neighbour list: the force on i and the torques on i and j of each touching pair
  // (i, j); set only while it touches.
  std::vector<Vec3> pair_force_;
  std::vector<Vec3> pair_torque_i_;
  std::vector<Vec3> pair_torque_j_;
  std::vector<ContactScalars> pair_scalars_;
  // Scratch of compute_forces: the pairs in contact, listed by each evaluation block from its
  // first pair on.
  std::vector<std::int32_t> touching_pairs_;
  ForceSplit force_split_;              // compute_forces' blocks of particles per thread
  std::vector<long long> eval_listed_;  // per evaluation block: end of its touching pairs
  // Per particle x wall:
  std::vector<ContactScalars> wall_scalars_;
  std::vector<Vec3> wall_force_;   // on the particle
  std::vector<Vec3> wall_torque_;  // on the particle
  // Per particle: contact force from free grains (members only).
  std::vector<Vec3> force_from_free_;
  std::uint64_t step_ = 0;
  double time_ = 0;
  int threads_ = 1;
  TeamSizeGovernor team_size_{1};  // how many of threads_ each step uses
  bool initialized_ = false;
  bool records_valid_ = false;  // false after resume() until the next force evaluation
};

}  // namespace gsx::dem
