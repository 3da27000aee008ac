#pragma once
// The sheared granular layer of the paper: a generated packing of gouge grains between two
// corrugated plates (rigid bodies made of grains), periodic in x, frictionless walls in z; the
// bottom plate fixed, the top plate moving in x (directly or through a drive spring) and free in
// y under the normal load. One object carries a layer through its stages:
//
//   ShearedLayer layer = ShearedLayer::pack(spec);             // pack
//   ConsolidationResult c = layer.consolidate(load, params);    // consolidate
//   layer.start_shear(shear);                                   // shear, in segments:
//   layer.advance(steps, callbacks);  layer.save(path);  ...
//   ShearedLayer again = ShearedLayer::load(path);              // resume, bit-identical
//
// Everything a continuation needs is in the checkpoint (particles, contact history, plates,
// load, drive spring, phase, output schedule), so `load(save(x))` then `advance(n)` gives the
// same bits as advancing x by n, for any thread count. Results are reported through callbacks;
// the engine writes no file but the checkpoint.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>

#include "gsx/dem/layer_params.hpp"
#include "gsx/dem/layer_sample.hpp"
#include "gsx/dem/quasi_static.hpp"

namespace gsx::dem {

class World;
namespace detail {
struct LayerState;
}

struct ConsolidationResult {
  bool reached = false;     // the equilibrium criterion held (else max_duration ran out)
  std::uint64_t steps = 0;  // steps consolidation took
  LayerSample final_state;  // porosity, z-bar, h, sigma_n, kinetic energy at the end
};

// Called at the sample and snapshot intervals, when the quasi-static regime is left or
// re-entered (I > 1e-3 is a warning, not an error), and every progress_interval steps.
struct LayerCallbacks {
  std::function<void(const LayerSample&)> on_sample;
  std::function<void(const LayerSnapshot&)> on_snapshot;
  std::function<void(const RegimeChange&)> on_regime_change;
  std::function<void(std::uint64_t step, double time)> on_progress;
  std::uint64_t progress_interval = 100000;
};

class ShearedLayer {
 public:
  // Generates the packing and plates. Throws std::invalid_argument naming the field.
  // threads = 0 takes OMP_NUM_THREADS; the thread count never changes results.
  static ShearedLayer pack(const LayerSpec& spec, int threads = 0);
  // Restores a checkpoint written by save(). Throws CheckpointError.
  static ShearedLayer load(const std::filesystem::path& checkpoint, int threads = 0);
  void save(const std::filesystem::path& checkpoint) const;

  ShearedLayer(ShearedLayer&&) noexcept;
  ShearedLayer& operator=(ShearedLayer&&) noexcept;
  ~ShearedLayer();

  // Runs consolidation to its criterion or max_duration. Only in phase kPacked.
  ConsolidationResult consolidate(const LayerLoad& load, const ConsolidationParams& params,
                                  const LayerCallbacks& callbacks = {});
  // Starts shearing (from kConsolidated), zeroing the shear displacement.
  void start_shear(const ShearParams& params);
  // A shearing layer goes on under other parameters from the next step: a velocity step, other
  // sample and snapshot intervals, a top plate of another mass (kg; 0: its grains' summed mass,
  // as LayerSpec::plate_mass). The shear displacement, the clock and the output schedule's
  // origin (the shear's start) go on. A drive spring cannot be added, removed or restiffened, nor
  // its driver's speed changed (the driver's position is the shear's velocity times its time);
  // throws std::invalid_argument naming the field. Changing nothing changes no bit.
  void change_shear(const ShearParams& params, std::optional<double> top_plate_mass = {});
  // Moves every gouge grain by a displacement uniform in [-amplitude, amplitude) on each axis
  // (PackingRandom(seed), grain by grain), between steps; velocities and contact histories stay.
  // Twin runs of one layer so perturbed (1e-12 m) measure how far a chaotic shear spreads from
  // itself. Throws std::invalid_argument unless 0 <= amplitude < 0.01 of the smallest radius.
  void perturb_gouge(double amplitude, std::uint64_t seed);
  // Advances the current phase by `steps` steps (shearing: the main loop of a shear stage).
  void advance(std::uint64_t steps, const LayerCallbacks& callbacks = {});
  // Steps needed for a duration at this timestep (rounded to nearest, at least 1 if > 0).
  std::uint64_t steps_for(double duration) const;

  LayerSample sample() const;
  LayerSnapshot snapshot() const;
  LayerPhase phase() const;
  const LayerSpec& spec() const;
  const LayerLoad& load() const;
  const ShearParams& shear_params() const;
  double load_force() const;  // N, the applied normal load
  // The step at which start_shear() was called (0 before); shear steps done = step - this.
  std::uint64_t shear_start_step() const;
  const World& world() const;
  // Counters of the quasi-static monitor (over the shear so far).
  double max_inertial_number() const;

 private:
  explicit ShearedLayer(std::unique_ptr<detail::LayerState> state);
  std::unique_ptr<detail::LayerState> state_;
};

}  // namespace gsx::dem
