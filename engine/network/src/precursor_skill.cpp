#include "gsx/network/precursor_skill.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "warning_samples.hpp"

namespace gsx::network {
namespace {

// Weighted ROC, flagging score >= each distinct score in turn from the highest down; thinned to
// at most max_points evenly spaced points, keeping both ends.
std::vector<RocPoint> roc_curve(std::span<const double> s, const detail::Labelled& l,
                                std::span<const std::size_t> order, std::size_t max_points) {
  std::vector<RocPoint> all{{0.0, 0.0, std::numeric_limits<double>::infinity()}};
  double tp = 0.0, fp = 0.0;  // weights flagged so far
  for (std::size_t g = order.size(); g > 0;) {
    const double value = s[order[g - 1]];
    for (; g > 0 && s[order[g - 1]] == value; --g)
      (l.positive[order[g - 1]] ? tp : fp) += l.weight[order[g - 1]];
    all.push_back({fp, tp, value});
  }
  if (!(tp > 0.0 && fp > 0.0)) return {};
  // Normalised by the final sums, so that the curve ends at (1, 1) exactly.
  for (RocPoint& p : all) {
    p.false_positive_rate /= fp;
    p.true_positive_rate /= tp;
  }
  const std::size_t keep = std::max<std::size_t>(max_points, 2);  // both ends at least
  if (all.size() <= keep) return all;
  std::vector<RocPoint> thinned;
  for (std::size_t k = 0; k < keep; ++k) {
    const double at = static_cast<double>(k) * static_cast<double>(all.size() - 1) /
                      static_cast<double>(keep - 1);
    thinned.push_back(all[static_cast<std::size_t>(std::llround(at))]);
  }
  return thinned;
}

// The smallest negative score with at most `rate` of the negatives' weight above it.
double alarm_threshold(std::span<const double> s, const detail::Labelled& l,
                       std::span<const std::size_t> order, double rate) {
  double total_n = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) total_n += l.positive[i] ? 0.0 : l.weight[i];
  double above = 0.0, threshold = kUndefined;
  for (std::size_t g = order.size(); g > 0 && above <= rate * total_n;) {
    const double value = s[order[g - 1]];
    double wn = 0.0;
    bool negative = false;
    for (; g > 0 && s[order[g - 1]] == value; --g) {
      if (l.positive[order[g - 1]]) continue;
      negative = true;
      wn += l.weight[order[g - 1]];
    }
    if (negative) threshold = value;
    above += wn;
  }
  return threshold;
}

// warned, median_lead and lead_quartiles of h, at h.threshold.
void score_warnings(HorizonSkill& h, const StickSamples& samples, std::span<const double> score,
                    std::span<const SlipEvent> all_events, std::span<const std::size_t> targets,
                    double confidence) {
  std::size_t warned = 0;
  std::vector<double> leads;
  for (std::size_t k : targets) {
    const auto [b, e] = std::equal_range(samples.cycle.begin(), samples.cycle.end(), k);
    std::size_t last = static_cast<std::size_t>(e - samples.cycle.begin());
    const auto begin = static_cast<std::size_t>(b - samples.cycle.begin());
    while (last > begin && std::isnan(score[last - 1])) --last;
    if (last == begin) continue;  // no stick sample before this onset
    std::size_t earliest = last;  // one past the last sample when not warned
    for (std::size_t j = last; j > begin; --j) {
      if (std::isnan(score[j - 1])) continue;
      if (!(score[j - 1] > h.threshold)) break;
      earliest = j - 1;
    }
    const bool warn = earliest < last;
    warned += warn ? 1 : 0;
    leads.push_back(warn ? all_events[k].t_start - samples.t[earliest] : 0.0);
  }
  h.warned = wilson_interval(warned, leads.size(), confidence);
  h.median_lead = quantile(leads, 0.5);
  h.lead_quartiles = {quantile(leads, 0.25), quantile(leads, 0.75)};
}

}  // namespace

std::vector<HorizonSkill> precursor_skill(const StickSamples& samples,
                                          std::span<const double> score,
                                          std::span<const SlipEvent> all_events,
                                          std::span<const std::size_t> target_events,
                                          const PrecursorOptions& options) {
  const std::array<std::span<const double>, 1> series{score};
  const std::vector<double> onsets =
      detail::checked_onsets(samples, series, all_events, target_events, "precursor_skill");
  std::vector<HorizonSkill> skills;
  for (double horizon : options.horizons) {
    const detail::Labelled l = detail::labelled(samples, series, onsets, horizon);
    std::vector<double> s;
    for (std::size_t j : l.sample) s.push_back(score[j]);
    const std::vector<std::size_t> order = detail::ascending(s);
    HorizonSkill h;
    h.horizon = horizon;
    h.positives = l.positives;
    h.negatives = l.sample.size() - l.positives;
    h.auc = detail::weighted_auc(s, l.positive, l.weight, order);
    h.roc = roc_curve(s, l, order, options.roc_points);
    h.threshold = alarm_threshold(s, l, order, options.false_alarm_rate);
    score_warnings(h, samples, score, all_events, target_events, options.confidence);
    Resampler rng(options.seed);
    std::vector<double> replicates;
    for (std::size_t r = 0; r < options.bootstrap; ++r) {
      replicates.push_back(
          detail::weighted_auc(s, l.positive, detail::resampled_weights(l, rng), order));
    }
    h.auc_band = percentile_interval(std::move(replicates), options.confidence);
    skills.push_back(std::move(h));
  }
  return skills;
}

}  // namespace gsx::network
