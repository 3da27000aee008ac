#include "stages/claims_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace gsx::stages {
namespace {

using network::kUndefined;

// One signal's finite samples, in time order.
struct Signal {
  std::string name;
  std::vector<double> t, x;
};

Signal finite_samples(std::string name, const std::vector<double>& t, const std::vector<double>& x,
                      const std::function<double(double)>& transform = {}) {
  Signal s{std::move(name), {}, {}};
  for (std::size_t i = 0; i < t.size() && i < x.size(); ++i) {
    const double value = transform ? transform(x[i]) : x[i];
    if (!std::isfinite(value)) continue;
    s.t.push_back(t[i]);
    s.x.push_back(value);
  }
  return s;
}

// b-bar's parts in logs: ln b = ln f_conn + ln(l - 1) - ln(N - 2) (claims_statistics.hpp).
double log_path(double mean_path_length) {
  return mean_path_length > 1 ? std::log(mean_path_length - 1) : kUndefined;
}
double log_positive(double value) {
  return value > 0 ? std::log(value) : kUndefined;
}

// The signals of the epoch statistics and the stick trends: the snapshots' and the time series'.
std::vector<Signal> run_signals(const RunSignals& s) {
  const auto& ts = s.snapshot_t;
  return {finite_samples("b_mean", ts, s.b_mean),
          finite_samples("ln_path", ts, s.mean_path_length, log_path),
          finite_samples("ln_connected", ts, s.connected_fraction, log_positive),
          finite_samples("z_mean", ts, s.snapshot_z_mean),
          finite_samples("z_bulk", ts, s.z_bulk),
          finite_samples("z_load_bearing", ts, s.z_load_bearing),
          finite_samples("z_non_rattler", ts, s.z_non_rattler),
          finite_samples("thickness", s.t, s.thickness),
          finite_samples("mu", s.t, s.mu)};
}

// The time series' value at each time: its last sample at or before it (a warning sees no
// later sample); NaN before the first.
std::vector<double> value_at(const std::vector<double>& series_t, const std::vector<double>& x,
                             std::span<const double> times) {
  std::vector<double> out;
  out.reserve(times.size());
  for (const double t : times) {
    const auto after = std::upper_bound(series_t.begin(), series_t.end(), t);
    out.push_back(after == series_t.begin()
                      ? kUndefined
                      : x[static_cast<std::size_t>(after - series_t.begin()) - 1]);
  }
  return out;
}

std::vector<PrecursorRow> precursors(const RunSignals& s,
                                     std::span<const network::SlipEvent> events,
                                     std::span<const std::size_t> majors,
                                     const ClaimsOptions& options) {
  // Every snapshot has a b-bar and a mean path (the analyze stage writes both); the features
  // take them on the snapshots and keep the stick samples' values.
  const network::StickSamples stick = network::stick_samples(events, s.snapshot_t);
  std::vector<double> path_stick;
  for (const std::size_t i : stick.index) path_stick.push_back(log_path(s.mean_path_length[i]));
  const std::vector<double> mu = value_at(s.t, s.mu, stick.t);
  std::vector<std::pair<std::string, std::vector<double>>> scores{
      {"b_detrended", network::running_median_detrended(stick, s.b_mean, options.detrend_window)},
      {"b_slope", network::causal_slope(stick, s.b_mean, options.slope_window)},
      {"ln_path", path_stick},
      {"mu", mu},
      {"thickness", value_at(s.t, s.thickness, stick.t)},
      {"time_since_slip", network::time_since_last_slip(stick, events)}};
  std::vector<PrecursorRow> rows;
  for (const auto& [name, score] : scores) {
    PrecursorRow row{
        name, network::precursor_skill(stick, score, events, majors, options.precursor), {}};
    if (name != "mu") {
      row.gain = network::logistic_gain(stick, mu, score, events, majors, options.precursor);
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

// The steady part of a run: the signals from the first time-series sample at steady_strain on,
// and the events that start there; `first_event` is the index of the first of them in the run.
struct SteadyPart {
  RunSignals signals;
  std::vector<network::SlipEvent> events;
  std::size_t first_event = 0;
};

SteadyPart steady_part(const RunSignals& s, std::span<const network::SlipEvent> events,
                       double steady_strain) {
  double from = steady_strain > 0 ? std::numeric_limits<double>::infinity()
                                  : -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; steady_strain > 0 && i < s.t.size(); ++i) {
    if (s.thickness[i] > 0 && s.shear_displacement[i] >= steady_strain * s.thickness[i]) {
      from = s.t[i];
      break;
    }
  }
  SteadyPart part;
  const auto keep = [&](const std::vector<double>& t, const std::vector<double>& x,
                        std::vector<double>& out) {
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t[i] >= from) out.push_back(x[i]);
    }
  };
  RunSignals& p = part.signals;
  for (auto [in, out] : {std::pair{&s.t, &p.t},
                         {&s.mu, &p.mu},
                         {&s.thickness, &p.thickness},
                         {&s.z_mean, &p.z_mean},
                         {&s.normal_stress, &p.normal_stress},
                         {&s.shear_displacement, &p.shear_displacement}}) {
    keep(s.t, *in, *out);
  }
  for (auto [in, out] : {std::pair{&s.snapshot_t, &p.snapshot_t},
                         {&s.b_mean, &p.b_mean},
                         {&s.mean_path_length, &p.mean_path_length},
                         {&s.connected_fraction, &p.connected_fraction},
                         {&s.snapshot_z_mean, &p.snapshot_z_mean},
                         {&s.z_bulk, &p.z_bulk},
                         {&s.z_load_bearing, &p.z_load_bearing},
                         {&s.z_non_rattler, &p.z_non_rattler}}) {
    keep(s.snapshot_t, *in, *out);
  }
  part.first_event = static_cast<std::size_t>(
      std::find_if(events.begin(), events.end(),
                   [&](const network::SlipEvent& e) { return e.t_start >= from; }) -
      events.begin());
  part.events.assign(events.begin() + static_cast<std::ptrdiff_t>(part.first_event), events.end());
  return part;
}

}  // namespace

std::string event_class(double mu_drop, const ClaimsOptions& options) {
  if (mu_drop >= options.major_mu_drop) return "major";
  if (mu_drop < options.micro_mu_drop) return "micro";
  return "intermediate";
}

ClaimsStatistics claims_statistics(const RunSignals& run,
                                   std::span<const network::SlipEvent> run_events,
                                   const ClaimsOptions& options) {
  ClaimsStatistics out;
  for (const auto& e : run_events) out.event_classes.push_back(event_class(e.drop(), options));
  const SteadyPart steady = steady_part(run, run_events, options.steady_strain);
  const RunSignals& s = steady.signals;
  const std::vector<network::SlipEvent>& events = steady.events;
  const std::vector<Signal> signals = run_signals(s);
  std::vector<std::size_t> majors;  // among the steady events
  for (const std::string cls : {"major", "intermediate", "micro", "all"}) {
    std::vector<std::size_t> members;
    std::vector<network::SlipEvent> chosen;
    for (std::size_t k = 0; k < events.size(); ++k) {
      if (cls != "all" && out.event_classes[steady.first_event + k] != cls) continue;
      if (cls == "major") majors.push_back(k);
      members.push_back(steady.first_event + k);
      chosen.push_back(events[k]);
    }
    if (chosen.empty()) continue;
    for (const Signal& signal : signals) {
      if (signal.t.size() < 2) continue;
      out.epochs.push_back(
          {cls, signal.name, members,
           network::epoch_statistics(chosen, events, signal.t, signal.x, options.epoch)});
    }
  }
  for (const Signal& signal : signals) {
    if (signal.name == "mu" || signal.t.size() < 2) continue;
    out.trends.push_back(
        {signal.name, network::stick_trend(events, signal.t, signal.x, options.trend)});
  }
  if (!majors.empty() && s.snapshot_t.size() >= 2) {
    out.precursors = precursors(s, events, majors, options);
  }
  return out;
}

}  // namespace gsx::stages
