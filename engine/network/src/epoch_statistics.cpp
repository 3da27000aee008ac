#include "gsx/network/epoch_statistics.hpp"

#include <algorithm>
#include <cmath>

#include "epoch_profile.hpp"
#include "sample_ranges.hpp"
#include "series_checks.hpp"

namespace gsx::network {
namespace {

using detail::after;
using detail::at_or_after;
using detail::sample_range;
using detail::SampleRange;

// An event, real or pseudo, with the samples it may use: those strictly between the end of the
// slip before it and the start of the slip after it.
struct Placement {
  double t_start, t_end, margin;
  SampleRange room;
};

SampleRange room_of(std::span<const SlipEvent> all, std::span<const double> t, double t_start,
                    double t_end) {
  const auto prev = std::lower_bound(all.begin(), all.end(), t_start,
                                     [](const SlipEvent& e, double v) { return e.t_end < v; });
  const auto next = std::upper_bound(all.begin(), all.end(), t_end,
                                     [](double v, const SlipEvent& e) { return v < e.t_start; });
  return sample_range(prev == all.begin() ? 0 : after(t, std::prev(prev)->t_end),
                      next == all.end() ? t.size() : at_or_after(t, next->t_start));
}

SampleRange window_before(const Placement& p, std::span<const double> t) {
  return sample_range(std::max(at_or_after(t, p.t_start - p.margin), p.room.begin),
                      at_or_after(t, p.t_start));
}
SampleRange window_after(const Placement& p, std::span<const double> t) {
  return sample_range(after(t, p.t_end), std::min(after(t, p.t_end + p.margin), p.room.end));
}

double mean(std::span<const double> x, SampleRange r) {
  double sum = 0.0;
  for (std::size_t i = r.begin; i < r.end; ++i) sum += x[i];
  return sum / static_cast<double>(r.size());
}

EventScore score(const Placement& p, std::span<const double> t, std::span<const double> x,
                 std::size_t min_samples, double noise) {
  const SampleRange half =
      sample_range(at_or_after(t, 0.5 * (p.t_start + p.t_end)), after(t, p.t_end));
  // Of each window, the samples nearest the slip, as many as the slip's second half holds: three
  // means of equally many samples, so that for noise P(s > 0) is 1/3 whatever the cadence.
  const SampleRange before_all = window_before(p, t);
  const SampleRange after_all = window_after(p, t);
  const SampleRange before =
      sample_range(before_all.end - std::min(before_all.size(), half.size()), before_all.end);
  const SampleRange after_w =
      sample_range(after_all.begin, after_all.begin + std::min(after_all.size(), half.size()));
  EventScore e;
  const std::size_t need = std::max<std::size_t>(min_samples, 1);  // a mean needs a sample
  if (before.size() < need || after_w.size() < need || half.size() < need) return e;
  // The dip: the slip's first half against as many samples of W- nearest it (a mean, not a
  // minimum, whose depth would grow with the samples a slip or a pseudo-slip happens to hold).
  const SampleRange first = sample_range(at_or_after(t, p.t_start), half.begin);
  if (first.size() < need) return e;
  const SampleRange before_first =
      sample_range(before_all.end - std::min(before_all.size(), first.size()), before_all.end);
  e.scored = true;
  e.before = mean(x, before);
  e.after = mean(x, after_w);
  const double slip_half = mean(x, half);
  e.s = slip_half - std::max(e.before, e.after);
  e.s_scaled = e.s / noise;
  e.step = e.after - e.before;
  e.dip = mean(x, first) - mean(x, before_first);
  e.recovery = slip_half - mean(x, first);
  return e;
}

// Pooled within-window standard deviation over the W- windows of every event.
double pooled_noise(std::span<const SlipEvent> all, std::span<const double> t,
                    std::span<const double> x, double margin) {
  double squares = 0.0, dof = 0.0;
  for (const SlipEvent& a : all) {
    const Placement p{a.t_start, a.t_end, margin, room_of(all, t, a.t_start, a.t_end)};
    const SampleRange w = window_before(p, t);
    if (w.size() < 2) continue;
    const double m = mean(x, w);
    for (std::size_t i = w.begin; i < w.end; ++i) squares += (x[i] - m) * (x[i] - m);
    dof += static_cast<double>(w.size() - 1);
  }
  return dof > 0.0 ? std::sqrt(squares / dof) : kUndefined;
}

}  // namespace

EpochResult epoch_statistics(std::span<const SlipEvent> events,
                             std::span<const SlipEvent> all_events, std::span<const double> t,
                             std::span<const double> x, const EpochOptions& options) {
  detail::check_series(t, x, "epoch_statistics");
  const std::size_t min_samples = options.min_window_samples;
  EpochResult result;
  result.noise = pooled_noise(all_events, t, x, options.margin);
  std::vector<double> durations;
  for (const SlipEvent& e : events) durations.push_back(e.duration());

  const double p90 = durations.empty() ? 0.0 : quantile(durations, 0.9);
  detail::ProfileStack by_time(-options.margin, p90 + options.margin, options.bin_width);
  detail::ProfileStack by_normalised(-1.0, 2.0, options.normalised_bin);
  std::vector<double> s_scaled, step, dip, recovery;
  std::size_t positive = 0;
  for (const SlipEvent& e : events) {
    const Placement p{e.t_start, e.t_end, options.margin,
                      room_of(all_events, t, e.t_start, e.t_end)};
    const EventScore score_e = score(p, t, x, min_samples, result.noise);
    result.scores.push_back(score_e);
    if (!score_e.scored) continue;
    positive += score_e.s > 0.0 ? 1 : 0;
    s_scaled.push_back(score_e.s_scaled);
    step.push_back(score_e.step);
    dip.push_back(score_e.dip);
    recovery.push_back(score_e.recovery);
    by_time.add(e.t_start, 1.0, p.room, score_e.before, t, x);
    by_normalised.add(e.t_start, e.duration(), p.room, score_e.before, t, x);
  }
  result.positive = wilson_interval(positive, s_scaled.size(), options.confidence);

  Resampler rng(options.seed);
  std::size_t null_positive = 0, null_scored = 0;
  double null_dip = 0.0;
  for (std::size_t k = 0; !durations.empty() && k + 1 < all_events.size(); ++k) {
    const double lo = all_events[k].t_end, hi = all_events[k + 1].t_start, stick = hi - lo;
    if (!(stick > 0.0)) continue;
    const SampleRange room = sample_range(after(t, lo), at_or_after(t, hi));
    for (std::size_t j = 0; j < options.null_per_stick; ++j) {
      const double d = std::min(durations[rng.index(durations.size())], stick / 3.0);
      // A third of the free stick at most, so that the pseudo-event can sit anywhere in the
      // stick's middle third at least, not always where it just fits.
      const double m = std::min(options.margin, (stick - d) / 3.0);
      const double t0 = lo + m + rng.uniform() * (stick - d - 2.0 * m);
      const EventScore pseudo = score({t0, t0 + d, m, room}, t, x, min_samples, result.noise);
      if (!pseudo.scored) continue;
      ++null_scored;
      null_positive += pseudo.s > 0.0 ? 1 : 0;
      null_dip += pseudo.dip;
    }
  }
  result.null_positive = wilson_interval(null_positive, null_scored, options.confidence);
  if (null_scored > 0) result.null_mean_dip = null_dip / static_cast<double>(null_scored);

  const std::vector<double> ones(s_scaled.size(), 1.0);
  result.mean_s_scaled = detail::weighted_mean(s_scaled, ones);
  result.mean_step = detail::weighted_mean(step, ones);
  result.mean_dip = detail::weighted_mean(dip, ones);
  result.mean_recovery = detail::weighted_mean(recovery, ones);
  std::vector<double> s_reps, step_reps, dip_reps;
  for (std::size_t r = 0; r < options.bootstrap && !s_scaled.empty(); ++r) {
    const std::vector<double> m = rng.multiplicities(s_scaled.size());
    s_reps.push_back(detail::weighted_mean(s_scaled, m));
    step_reps.push_back(detail::weighted_mean(step, m));
    dip_reps.push_back(detail::weighted_mean(dip, m));
    by_time.resample(m);
    by_normalised.resample(m);
  }
  result.mean_s_scaled_band = percentile_interval(s_reps, options.confidence);
  result.mean_step_band = percentile_interval(step_reps, options.confidence);
  result.mean_dip_band = percentile_interval(dip_reps, options.confidence);
  result.by_time = by_time.points(options.confidence);
  result.by_normalised = by_normalised.points(options.confidence);
  return result;
}

}  // namespace gsx::network
