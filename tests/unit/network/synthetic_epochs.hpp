#pragma once
// Synthetic runs for the event statistics: slip events at irregular times, sampled as the slip
// recorder samples a run (densely within a margin of every slip, sparsely elsewhere), and
// Gaussian noise drawn with its own mapping from std::mt19937_64 (Box-Muller), so that every
// standard library gives the same numbers. All times are whole multiples of the dense step.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "gsx/network/slip_events.hpp"

namespace gsx::network::testing {

struct RunShape {
  std::size_t events = 300;
  double step = 4e-6;             // s, the dense sampling step
  std::size_t period_min = 70;    // steps between onsets: period_min + [0, period_span)
  std::size_t period_span = 11;   // (280-320 us)
  std::size_t duration_min = 20;  // steps of a slip: duration_min + [0, duration_span)
  std::size_t duration_span = 6;  // (80-100 us)
  std::size_t dense_margin = 25;  // steps on either side of a slip sampled at every step
  std::size_t sparse_every = 50;  // steps between samples elsewhere (200 us)
  std::size_t major_every = 3;    // every third event is a major slip
  std::uint64_t seed = 1;
};

struct SyntheticRun {
  std::vector<SlipEvent> events;   // all events, in time order
  std::vector<std::size_t> major;  // indices into events of the major slips
  std::vector<SlipEvent> majors, micros;
  std::vector<double> t;
};

class Gaussian {
 public:
  explicit Gaussian(std::uint64_t seed) : rng_(seed) {}
  double uniform() { return static_cast<double>(rng_() >> 11) * 0x1.0p-53; }
  double operator()() {
    const double u = 1.0 - uniform();  // (0, 1]
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * std::numbers::pi * uniform());
  }
  std::size_t index(std::size_t n) { return static_cast<std::size_t>(rng_() % n); }

 private:
  std::mt19937_64 rng_;
};

inline std::vector<double> noise(std::size_t n, std::uint64_t seed) {
  Gaussian g(seed);
  std::vector<double> x(n);
  for (double& v : x) v = g();
  return x;
}

inline SyntheticRun make_run(const RunShape& shape = {}) {
  Gaussian g(shape.seed);
  std::vector<std::size_t> onset, end;  // in steps
  std::size_t at = 2 * shape.sparse_every;
  for (std::size_t k = 0; k < shape.events; ++k) {
    onset.push_back(at);
    end.push_back(at + shape.duration_min + g.index(shape.duration_span));
    at += shape.period_min + g.index(shape.period_span);
  }
  SyntheticRun run;
  const std::size_t last = end.back() + 2 * shape.sparse_every;
  for (std::size_t s = 0, k = 0; s <= last;) {
    run.t.push_back(static_cast<double>(s) * shape.step);
    while (k < onset.size() && end[k] + shape.dense_margin < s) ++k;
    if (k < onset.size() && onset[k] <= s + shape.dense_margin) {
      ++s;  // in a dense zone
    } else {
      const std::size_t zone = k < onset.size() ? onset[k] - shape.dense_margin : last + 1;
      s = std::min(s + shape.sparse_every, std::max(zone, s + 1));
    }
  }
  for (std::size_t k = 0; k < onset.size(); ++k) {
    SlipEvent e;
    e.t_start = static_cast<double>(onset[k]) * shape.step;
    e.t_end = static_cast<double>(end[k]) * shape.step;
    const bool major = k % shape.major_every == 0;
    e.mu_before = 0.4;
    e.mu_after = major ? 0.35 : 0.395;
    e.start = static_cast<std::size_t>(std::lower_bound(run.t.begin(), run.t.end(), e.t_start) -
                                       run.t.begin());
    e.end = static_cast<std::size_t>(std::lower_bound(run.t.begin(), run.t.end(), e.t_end) -
                                     run.t.begin());
    run.events.push_back(e);
    if (major) run.major.push_back(k);
    (major ? run.majors : run.micros).push_back(e);
  }
  return run;
}

// Index of the first event with t_end >= time: the event whose slip, or the stick before it,
// holds `time` (events.size() after the last one).
inline std::size_t next_event(const SyntheticRun& run, double time) {
  return static_cast<std::size_t>(
      std::lower_bound(run.events.begin(), run.events.end(), time,
                       [](const SlipEvent& e, double v) { return e.t_end < v; }) -
      run.events.begin());
}

inline bool in_slip(const SyntheticRun& run, double time) {
  const std::size_t k = next_event(run, time);
  return k < run.events.size() && run.events[k].t_start <= time;
}

// At every sample: `height` * (1 - tau / length) over the last `length` s of the stick before
// each major onset (tau the time to the onset), 0 elsewhere.
inline std::vector<double> ramp_before_majors(const SyntheticRun& run, double length,
                                              double height) {
  std::vector<double> x(run.t.size(), 0.0);
  for (std::size_t i = 0; i < run.t.size(); ++i) {
    const std::size_t k = next_event(run, run.t[i]);
    if (!std::binary_search(run.major.begin(), run.major.end(), k) || in_slip(run, run.t[i]))
      continue;
    const double tau = run.events[k].t_start - run.t[i];
    if (tau <= length) x[i] = height * (1.0 - tau / length);
  }
  return x;
}

}  // namespace gsx::network::testing
