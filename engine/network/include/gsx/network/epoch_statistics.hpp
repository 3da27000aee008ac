#pragma once
// Superposed-epoch statistics of an irregularly sampled signal x(t) (b_mean, z_mean, h, ...)
// around slip events: a score per event that compares the slip with stick windows on both sides,
// a null from pseudo-events at random stick times scored by the same code, and the profile of x
// stacked over events against the time since onset and against the time normalised by duration.
//
// For noise alone P(s > 0) is not 1/2 but about 1/3: s > 0 asks the slip's mean to exceed both
// window means, and the largest of three exchangeable means is the slip's one time in three (a
// little more when the slip holds fewer samples than the windows, its mean then scattering
// more). That is why the fraction of events with s > 0 is compared with the null's fraction, not
// with 1/2.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "gsx/network/resampling.hpp"
#include "gsx/network/slip_events.hpp"

namespace gsx::network {

struct EpochOptions {
  // s: W- = [t_start - margin, t_start), W+ = (t_end, t_end + margin], each clipped to the stick
  // so that no window reaches into another event's [t_start, t_end]. The score's means take of
  // each window the samples nearest the slip, as many as the slip's second half holds (three
  // means of equally many samples: P(s > 0) = 1/3 for noise at any cadence); the pooled noise
  // takes every sample of W-.
  double margin = 100e-6;
  double bin_width = 8e-6;      // s, of the profile against t - t_start
  double normalised_bin = 0.1;  // of the profile against (t - t_start)/duration, over [-1, 2]
  std::size_t min_window_samples = 2;  // fewer in W-, W+ or the slip's second half: not scored
  std::size_t bootstrap = 1000;        // replicates of the bootstraps over events
  std::uint64_t seed = 1;              // of the null's pseudo-events and of the bootstraps
  double confidence = 0.95;            // of every interval
  std::size_t null_per_stick = 1;      // pseudo-events drawn per stick phase for the null
};

struct EventScore {  // one event; NaN where not defined (all NaN unless scored)
  bool scored = false;
  double s = kUndefined;         // mean of x over [t_start + d/2, t_end] - max(before, after)
  double s_scaled = kUndefined;  // s / EpochResult::noise
  double step = kUndefined;      // after - before: the change across the slip
  // The paper's z-bar "drop and then recovery at slip": dip = mean of x over the slip's first
  // half [t_start, t_start + d/2) - mean of as many W- samples nearest the slip; recovery = mean
  // over the second half - mean over the first. Means of matched counts, so that the null's
  // pseudo-slips, which hold fewer samples, score alike for noise (a minimum would not).
  double dip = kUndefined;
  double recovery = kUndefined;
  double before = kUndefined;  // mean of x over W- (its samples nearest the slip)
  double after = kUndefined;   // mean of x over W+ (likewise)
};

struct ProfilePoint {
  double center = kUndefined;  // bin centre: s since onset, or fraction of the duration
  double mean = kUndefined;    // mean over events of each event's bin mean of x - before
  double lo = kUndefined;      // bootstrap band (resampling events) of `mean`
  double hi = kUndefined;
  std::size_t events = 0;  // events with samples in the bin
};

struct EpochResult {
  std::vector<EventScore> scores{};  // one per event passed in `events`, same order
  // Pooled within-window standard deviation of x over the W- windows of every event of
  // all_events: sqrt(sum (x - mean_w)^2 / sum (n_w - 1)). A noise pooled over the run, not a
  // per-event spread of a handful of samples.
  double noise = kUndefined;
  Proportion positive{};       // scored events with s > 0 (Wilson interval)
  Proportion null_positive{};  // the same at the pseudo-events
  // Means over the scored events of s_scaled, step, dip and recovery.
  double mean_s_scaled = kUndefined;
  double mean_step = kUndefined;
  double mean_dip = kUndefined;
  double mean_recovery = kUndefined;
  // Bootstrap bands (resampling scored events) of the first three.
  Interval mean_s_scaled_band{}, mean_step_band{}, mean_dip_band{};
  // Mean dip at the pseudo-events: the dip's null.
  double null_mean_dip = kUndefined;
  // x - before of each scored event, binned by t - t_start over [-margin, p90 of the durations
  // + margin] (samples up to the neighbouring slips only).
  std::vector<ProfilePoint> by_time{};
  std::vector<ProfilePoint> by_normalised{};  // the same against (t - t_start)/duration, [-1, 2]
};

// `events`: the class tested (e.g. the major slips). `all_events`: every detected event, in time
// order; it defines slips and sticks and the pooled noise. t strictly increasing, same length as
// x (std::invalid_argument otherwise); x finite. s, step, dip, recovery and noise are in units
// of x.
//
// The null: in each stick phase between consecutive events of all_events (from one event's t_end
// to the next's t_start), null_per_stick pseudo-events: a duration d drawn from the durations of
// `events`, shrunk to at most a third of the stick; a margin min(options.margin, (stick - d)/3),
// so that at least a third of the free stick is left to place it in; a start uniform among the
// positions where [t0 - margin, t0 + d + margin] fits in the stick; scored like a real event (the
// same min_window_samples rule, the same equal counts). One pseudo-event per stick by default,
// so that the Wilson interval counts independent sticks.
EpochResult epoch_statistics(std::span<const SlipEvent> events,
                             std::span<const SlipEvent> all_events, std::span<const double> t,
                             std::span<const double> x, const EpochOptions& options);

}  // namespace gsx::network
