// Stick samples and the causal features computed on them (precursor_skill.hpp).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "gsx/network/precursor_skill.hpp"

namespace gsx::network {
namespace {

// x on the stick samples, whichever of the two accepted grids it comes on.
std::vector<double> on_stick_samples(const StickSamples& samples, std::span<const double> x,
                                     const char* what) {
  if (x.size() == samples.t.size()) return {x.begin(), x.end()};
  if (x.size() != samples.series_size) {
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(x.size()) +
                                " values for " + std::to_string(samples.series_size) +
                                " samples (" + std::to_string(samples.t.size()) + " in stick)");
  }
  std::vector<double> out;
  for (std::size_t i : samples.index) out.push_back(x[i]);
  return out;
}

}  // namespace

StickSamples stick_samples(std::span<const SlipEvent> all_events, std::span<const double> t) {
  StickSamples s;
  s.series_size = t.size();
  std::size_t e = 0;  // first event with t_end >= t[i]
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (i > 0 && !(t[i] > t[i - 1])) {
      throw std::invalid_argument("stick_samples: times not strictly increasing at sample " +
                                  std::to_string(i));
    }
    while (e < all_events.size() && all_events[e].t_end < t[i]) ++e;
    if (e < all_events.size() && all_events[e].t_start <= t[i]) continue;  // inside a slip
    s.t.push_back(t[i]);
    s.cycle.push_back(e);
    s.index.push_back(i);
  }
  for (std::size_t j = 0; j < s.t.size(); ++j) {
    const std::size_t c = s.cycle[j];
    const bool first = j == 0 || s.cycle[j - 1] != c;
    const bool last = j + 1 == s.t.size() || s.cycle[j + 1] != c;
    const double lower = !first ? s.t[j - 1] : c > 0 ? all_events[c - 1].t_end : s.t[j];
    const double upper = !last                   ? s.t[j + 1]
                         : c < all_events.size() ? all_events[c].t_start
                                                 : s.t[j];
    s.weight.push_back(0.5 * (upper - lower));
  }
  return s;
}

std::vector<double> running_median_detrended(const StickSamples& samples, std::span<const double> x,
                                             double window) {
  const std::vector<double> v = on_stick_samples(samples, x, "running_median_detrended");
  std::vector<double> out(v.size(), kUndefined);
  std::size_t from = 0;  // first sample with t >= t_j - window
  std::vector<double> past;
  for (std::size_t j = 0; j < v.size(); ++j) {
    while (from < j && samples.t[from] < samples.t[j] - window) ++from;
    past.clear();
    for (std::size_t i = from; i < j; ++i)
      if (!std::isnan(v[i])) past.push_back(v[i]);
    if (past.empty()) continue;
    out[j] = v[j] - quantile(past, 0.5);
  }
  return out;
}

std::vector<double> causal_slope(const StickSamples& samples, std::span<const double> x,
                                 double window) {
  const std::vector<double> v = on_stick_samples(samples, x, "causal_slope");
  std::vector<double> out(v.size(), kUndefined);
  std::size_t from = 0;  // first sample of the same stick with t >= t_j - window
  for (std::size_t j = 0; j < v.size(); ++j) {
    while (from < j &&
           (samples.cycle[from] != samples.cycle[j] || samples.t[from] < samples.t[j] - window))
      ++from;
    // Times relative to t_j keep the sums well conditioned.
    double n = 0.0, st = 0.0, sx = 0.0, stt = 0.0, stx = 0.0;
    for (std::size_t i = from; i <= j; ++i) {
      if (std::isnan(v[i])) continue;
      const double dt = samples.t[i] - samples.t[j];
      n += 1.0;
      st += dt;
      sx += v[i];
      stt += dt * dt;
      stx += dt * v[i];
    }
    const double det = n * stt - st * st;
    if (n >= 3.0 && det > 0.0) out[j] = (n * stx - st * sx) / det;
  }
  return out;
}

std::vector<double> time_since_last_slip(const StickSamples& samples,
                                         std::span<const SlipEvent> all_events) {
  std::vector<double> out;
  for (std::size_t j = 0; j < samples.t.size(); ++j) {
    const std::size_t c = samples.cycle[j];
    out.push_back(c == 0 || c > all_events.size() ? kUndefined
                                                  : samples.t[j] - all_events[c - 1].t_end);
  }
  return out;
}

}  // namespace gsx::network
