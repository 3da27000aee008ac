#pragma once
// A signal as a warning of slip: is a score s(t) (b_mean, a feature of it) higher in the stick
// samples from which a target slip (e.g. a major one) starts within a horizon H than in the
// others? ROC and AUC weighted by time, the threshold at a chosen false-alarm rate with the
// events it warns of and the lead it gives, and the gain of adding the signal to a logistic
// model of a baseline (mu, the time since the last slip).
//
// Only stick samples ever enter: a sample inside a slip tells that the slip is under way, which
// is detection, not warning. Samples of one stick-slip cycle are correlated, so every band
// comes from a bootstrap over whole cycles.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "gsx/network/resampling.hpp"
#include "gsx/network/slip_events.hpp"

namespace gsx::network {

// The stick samples of one run, in time order.
struct StickSamples {
  std::vector<double> t{};
  // Index into all_events of the next event (the slip that ends this sample's stick);
  // all_events.size() after the last event.
  std::vector<std::size_t> cycle{};
  // s: the time the sample stands for, half the gaps to its neighbours within the same stick,
  // the stick's ends (the neighbouring events' t_end and t_start) counting as neighbours; the
  // open ends of the run (before the first event, after the last) are the end samples themselves.
  // The ROC is then one of time, not of sample count (the margins of slips are sampled far more
  // densely than the middle of a stick).
  std::vector<double> weight{};
  std::vector<std::size_t> index{};  // of each stick sample in the series given to stick_samples
  std::size_t series_size = 0;       // the length of that series
};

// The samples of t (strictly increasing, else std::invalid_argument) outside every event's
// [t_start, t_end] of all_events (time order).
StickSamples stick_samples(std::span<const SlipEvent> all_events, std::span<const double> t);

// Causal features, one per stick sample, from past stick samples only (never a sample inside a
// slip). x is given either on the series passed to stick_samples or on the stick samples
// (std::invalid_argument for any other length); NaN values of x are skipped.
//
// x - the median of x over the stick samples in [t - window, t), across sticks; NaN where none.
std::vector<double> running_median_detrended(const StickSamples& samples, std::span<const double> x,
                                             double window);
// Least-squares slope of x against t (x per second) over the samples of the same stick in
// [t - window, t]; NaN with fewer than 3 (two points give a slope with no check on the noise).
std::vector<double> causal_slope(const StickSamples& samples, std::span<const double> x,
                                 double window);
// t - t_end of the previous event; NaN before the first event.
std::vector<double> time_since_last_slip(const StickSamples& samples,
                                         std::span<const SlipEvent> all_events);

struct RocPoint {
  double false_positive_rate, true_positive_rate;  // weighted by time
  double threshold;  // samples with score >= threshold are flagged (+inf at (0, 0))
};

struct PrecursorOptions {
  std::vector<double> horizons{50e-6, 100e-6, 200e-6, 500e-6};  // s
  double false_alarm_rate = 0.1;  // of the warning threshold, a fraction of the negatives' time
  std::size_t bootstrap = 500;    // replicates of the bootstrap over cycles
  std::uint64_t seed = 1;         // each horizon's bootstrap starts from it (the same cycles)
  double confidence = 0.95;
  std::size_t roc_points = 101;  // at most this many points of each ROC
};

struct HorizonSkill {
  double horizon = 0.0;  // s
  // Stick samples with a target event starting in (t, t + H] / the others (NaN scores left out).
  std::size_t positives = 0, negatives = 0;
  double auc = kUndefined;      // weighted by time; ties count half
  Interval auc_band{};          // bootstrap over whole cycles
  std::vector<RocPoint> roc{};  // weighted, (0, 0) to (1, 1); empty without both classes
  // Flagged when score > threshold: the smallest negative score above which lies at most
  // false_alarm_rate of the negatives' time.
  double threshold = kUndefined;
  // Target events whose last stick sample before onset (in the stick that the event ends) is
  // flagged, among target events with such a sample.
  Proportion warned{};
  // Lead of a target event: t_start - the earliest sample from which the score stays above the
  // threshold up to the onset (0 when not warned); over the same events as `warned`. s.
  double median_lead = kUndefined;
  Interval lead_quartiles{};
};

// score: one per stick sample (std::invalid_argument otherwise, or for a StickSamples with a
// sample inside an event's [t_start, t_end], or a target index out of range). target_events:
// indices into all_events (e.g. the major slips).
std::vector<HorizonSkill> precursor_skill(const StickSamples& samples,
                                          std::span<const double> score,
                                          std::span<const SlipEvent> all_events,
                                          std::span<const std::size_t> target_events,
                                          const PrecursorOptions& options);

// Gain of a logistic model base + x over base alone (e.g. base = mu): each fitted by Newton's
// method (IRLS) on standardised features with the time weights and a ridge of 1e-6 (on weights
// summing to 1) for stability when the classes separate; the AUC of each model's linear predictor
// in-sample. The band refits both models on each bootstrap replicate of whole cycles. The
// options' false_alarm_rate and roc_points are not used.
struct LogisticGain {
  double horizon = 0.0;  // s
  double auc_base = kUndefined, auc_combined = kUndefined;
  double delta = kUndefined;  // auc_combined - auc_base
  Interval delta_band{};
};

// base and x: one per stick sample, NaN left out (with the same checks as precursor_skill).
std::vector<LogisticGain> logistic_gain(const StickSamples& samples, std::span<const double> base,
                                        std::span<const double> x,
                                        std::span<const SlipEvent> all_events,
                                        std::span<const std::size_t> target_events,
                                        const PrecursorOptions& options);

}  // namespace gsx::network
