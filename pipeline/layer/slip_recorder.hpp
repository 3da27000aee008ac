#pragma once
// Snapshots through every slip, chosen online as the events stage will find the slips afterwards.
//
// The recorder follows mu sample by sample with the events stage's detector
// (network::detect_slip_events: peaks and troughs with hysteresis `drop`). Between the regular
// snapshots the shear run hands it a layer state every `state_every` steps; it keeps those from
// one margin before the current candidate peak on, and when a trough is confirmed (the slip is an
// event) it writes the states of [peak - margin, trough + margin) and drops the rest. So every
// event the events stage finds with min_mu_drop = drop has its states written, however short the
// event or late its detection. The states of the slip so far (from the peak, and while mu falls up
// to its lowest yet) are thinned by halves (every second one on a grid of state indices) whenever
// more than 2 x per_slip wait, so a long slip gets between per_slip and 2 x per_slip of them; the
// states after the lowest yet, which join the slip only if mu falls lower still, are thinned so on
// their own, so that a slow recovery never thins a short slip. Memory stays bounded. Regular
// snapshots pass through the same queue, so everything is written in time order.
//
// A pure function of the samples and states it is fed: its state (detector, queue) is saved with
// every resume point and handed from one shear segment to the next, so a resumed, re-threaded or
// segmented run writes the same snapshots.
#include <cstdint>
#include <deque>
#include <functional>
#include <gsx/dem/layer_sample.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <variant>

namespace gsx::layer {

struct SlipRecorderParams {
  std::uint64_t state_every = 0;  // steps between the states offered; 0: no slip snapshots
  std::uint64_t margin = 0;       // steps kept before a slip's peak and after its trough
  double drop = 0.01;             // hysteresis of the detector, in units of mu
  std::size_t per_slip = 16;      // states written per slip: between this and twice this
};

// The detector's state: the alternating search for a peak (rising) and a trough (falling).
struct SlipDetectorState {
  bool started = false;
  bool rising = true;
  double peak_mu = 0;
  std::uint64_t peak_step = 0;
  double trough_mu = 0;
  std::uint64_t trough_step = 0;
};
nlohmann::json to_json(const SlipDetectorState& state);
SlipDetectorState slip_detector_from_json(const nlohmann::json& j);

// One snapshot waiting in the queue: a layer state, or its text when restored from a resume point.
struct QueuedSnapshot {
  std::uint64_t step = 0;
  bool regular = false;  // a regular snapshot: always written
  std::variant<dem::LayerSnapshot, std::string> content;
  std::string text() const;  // the snapshot file's text (layer/snapshot_file.hpp)
};

class SlipRecorder {
 public:
  using Sink = std::function<void(std::uint64_t step, const std::string& text)>;
  SlipRecorder(const SlipRecorderParams& params, std::uint64_t origin_step, Sink sink);

  // Feed in the order of the steps; at one step: the sample, then the regular snapshot, then the
  // state.
  void on_sample(std::uint64_t step, double mu);
  void on_regular_snapshot(dem::LayerSnapshot snapshot);
  void on_state(dem::LayerSnapshot state);  // steps that are multiples of state_every from origin
  // Writes everything queued (the end of a segment or a run).
  void flush();

  // The thinning: states whose index is a multiple of the stride are kept, in the slip so far and
  // after its lowest point.
  struct Strides {
    std::uint64_t slip = 1;
    std::uint64_t tail = 1;
  };
  const SlipDetectorState& detector() const { return detector_; }
  const Strides& strides() const { return strides_; }
  const std::deque<QueuedSnapshot>& queue() const { return queue_; }
  // Restores a saved state: the detector, the thinning and the queue.
  void restore(const SlipDetectorState& detector, const Strides& strides,
               std::deque<QueuedSnapshot> queue);

 private:
  // Takes queued snapshots before `step` off the front: the regular ones are written, the states
  // too when keep_states, the others dropped.
  void release_before(std::uint64_t step, bool keep_states);
  // Thins the states of [from, to) by halves until at most 2 x per_slip are left.
  void thin(std::uint64_t from, std::uint64_t to, std::uint64_t& stride);
  void thin_if_full();
  // Where the slip so far ends: after the lowest point while mu falls, else nowhere.
  std::uint64_t slip_end() const;
  std::uint64_t state_index(std::uint64_t step) const;

  SlipRecorderParams params_;
  std::uint64_t origin_;
  Sink sink_;
  SlipDetectorState detector_;
  Strides strides_;
  std::deque<QueuedSnapshot> queue_;
  std::optional<std::uint64_t> last_regular_step_;  // a state at its step is the same snapshot
};

}  // namespace gsx::layer
