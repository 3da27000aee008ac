#include "layer/slip_recorder.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <utility>

#include "layer/snapshot_file.hpp"

namespace gsx::layer {

using nlohmann::json;

json to_json(const SlipDetectorState& s) {
  return {{"started", s.started},     {"rising", s.rising},       {"peak_mu", s.peak_mu},
          {"peak_step", s.peak_step}, {"trough_mu", s.trough_mu}, {"trough_step", s.trough_step}};
}

SlipDetectorState slip_detector_from_json(const json& j) {
  return {j.at("started").get<bool>(),     j.at("rising").get<bool>(),
          j.at("peak_mu").get<double>(),   j.at("peak_step").get<std::uint64_t>(),
          j.at("trough_mu").get<double>(), j.at("trough_step").get<std::uint64_t>()};
}

std::string QueuedSnapshot::text() const {
  if (const auto* state = std::get_if<dem::LayerSnapshot>(&content)) {
    return format_snapshot(*state);
  }
  return std::get<std::string>(content);
}

SlipRecorder::SlipRecorder(const SlipRecorderParams& params, std::uint64_t origin_step, Sink sink)
    : params_(params), origin_(origin_step), sink_(std::move(sink)) {
  if (params_.per_slip < 1) throw std::invalid_argument("SlipRecorder: per_slip < 1");
}

void SlipRecorder::on_sample(std::uint64_t step, double mu) {
  SlipDetectorState& d = detector_;
  const auto before_margin = [&](std::uint64_t s) {
    return s > params_.margin ? s - params_.margin : 0;
  };
  // The zig-zag of network::detect_slip_events, one sample at a time and with the same
  // comparisons, so that its events are exactly the ones recorded here.
  if (!d.started) {
    d = {true, true, mu, step, 0, 0};
    release_before(before_margin(step), false);
    return;
  }
  if (d.rising) {
    if (mu > d.peak_mu) {
      d.peak_mu = mu;
      d.peak_step = step;
      release_before(before_margin(step), false);
      strides_ = {};
    } else if (d.peak_mu - mu >= params_.drop) {
      d.rising = false;
      d.trough_mu = mu;
      d.trough_step = step;
    }
  } else if (mu < d.trough_mu) {
    d.trough_mu = mu;
    d.trough_step = step;
    strides_.tail = 1;  // the tail so far is part of the slip now
    thin_if_full();
  } else if (mu - d.trough_mu >= params_.drop) {
    // An event from peak_step to trough_step: its states are written, and this sample is the
    // next candidate peak.
    release_before(d.trough_step + params_.margin, true);
    d.rising = true;
    d.peak_mu = mu;
    d.peak_step = step;
    release_before(before_margin(step), false);
    strides_ = {};
  }
}

void SlipRecorder::on_regular_snapshot(dem::LayerSnapshot snapshot) {
  last_regular_step_ = snapshot.step;
  if (queue_.empty()) {
    sink_(snapshot.step, format_snapshot(snapshot));
    return;
  }
  const std::uint64_t step = snapshot.step;
  queue_.push_back({step, true, std::move(snapshot)});
}

void SlipRecorder::on_state(dem::LayerSnapshot state) {
  if (params_.state_every == 0) return;
  const std::uint64_t step = state.step;
  if (last_regular_step_ == step) return;
  const std::uint64_t stride = step < slip_end() ? strides_.slip : strides_.tail;
  if (state_index(step) % stride != 0) return;
  queue_.push_back({step, false, std::move(state)});
  thin_if_full();
}

void SlipRecorder::flush() {
  for (const QueuedSnapshot& q : queue_) sink_(q.step, q.text());
  queue_.clear();
}

void SlipRecorder::restore(const SlipDetectorState& detector, const Strides& strides,
                           std::deque<QueuedSnapshot> queue) {
  if (strides.slip < 1 || strides.tail < 1) throw std::invalid_argument("SlipRecorder: stride < 1");
  detector_ = detector;
  strides_ = strides;
  queue_ = std::move(queue);
}

void SlipRecorder::release_before(std::uint64_t step, bool keep_states) {
  while (!queue_.empty() && queue_.front().step < step) {
    const QueuedSnapshot& q = queue_.front();
    if (q.regular || keep_states) sink_(q.step, q.text());
    queue_.pop_front();
  }
}

void SlipRecorder::thin(std::uint64_t from, std::uint64_t to, std::uint64_t& stride) {
  const auto in_range = [&](const QueuedSnapshot& q) {
    return !q.regular && q.step >= from && q.step < to;
  };
  while (static_cast<std::size_t>(std::count_if(queue_.begin(), queue_.end(), in_range)) >
         2 * params_.per_slip) {
    stride *= 2;
    std::erase_if(queue_, [&](const QueuedSnapshot& q) {
      return in_range(q) && state_index(q.step) % stride != 0;
    });
  }
}

void SlipRecorder::thin_if_full() {
  const std::uint64_t end = slip_end();
  thin(0, end, strides_.slip);
  thin(end, std::numeric_limits<std::uint64_t>::max(), strides_.tail);
}

std::uint64_t SlipRecorder::slip_end() const {
  if (detector_.rising) return std::numeric_limits<std::uint64_t>::max();
  return detector_.trough_step + params_.margin;
}

std::uint64_t SlipRecorder::state_index(std::uint64_t step) const {
  return (step - origin_) / params_.state_every;
}

}  // namespace gsx::layer
