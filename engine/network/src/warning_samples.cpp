#include "warning_samples.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace gsx::network::detail {

std::vector<double> checked_onsets(const StickSamples& samples,
                                   std::span<const std::span<const double>> series,
                                   std::span<const SlipEvent> all_events,
                                   std::span<const std::size_t> target_events, const char* what) {
  const std::string name(what);
  const std::size_t n = samples.t.size();
  if (samples.cycle.size() != n || samples.weight.size() != n)
    throw std::invalid_argument(name + ": StickSamples with fields of unequal lengths");
  for (std::span<const double> s : series) {
    if (s.size() != n) {
      throw std::invalid_argument(name + ": " + std::to_string(s.size()) + " values for " +
                                  std::to_string(n) + " stick samples");
    }
  }
  for (std::size_t j = 0; j < n; ++j) {
    const auto e = std::lower_bound(all_events.begin(), all_events.end(), samples.t[j],
                                    [](const SlipEvent& a, double v) { return a.t_end < v; });
    if (e != all_events.end() && e->t_start <= samples.t[j]) {
      throw std::invalid_argument(name + ": stick sample " + std::to_string(j) +
                                  " lies inside a slip (detection is not warning)");
    }
  }
  std::vector<double> onsets;
  for (std::size_t k : target_events) {
    if (k >= all_events.size())
      throw std::invalid_argument(name + ": target event " + std::to_string(k) + " out of range");
    onsets.push_back(all_events[k].t_start);
  }
  std::sort(onsets.begin(), onsets.end());
  return onsets;
}

Labelled labelled(const StickSamples& samples, std::span<const std::span<const double>> series,
                  std::span<const double> onsets, double horizon) {
  Labelled l;
  std::vector<std::size_t> block_of;  // cycle -> block, in order of first appearance
  for (std::size_t j = 0; j < samples.t.size(); ++j) {
    if (std::any_of(series.begin(), series.end(), [j](auto s) { return std::isnan(s[j]); }))
      continue;
    const double t = samples.t[j];
    const auto next = std::upper_bound(onsets.begin(), onsets.end(), t);
    const bool positive = next != onsets.end() && *next <= t + horizon;
    if (l.sample.empty() || samples.cycle[j] != samples.cycle[l.sample.back()]) ++l.blocks;
    l.sample.push_back(j);
    l.weight.push_back(samples.weight[j]);
    l.positive.push_back(positive ? 1 : 0);
    l.block.push_back(l.blocks - 1);
    l.positives += positive ? 1 : 0;
  }
  return l;
}

std::vector<double> resampled_weights(const Labelled& l, Resampler& rng) {
  const std::vector<double> m = rng.multiplicities(l.blocks);
  std::vector<double> w(l.weight);
  for (std::size_t i = 0; i < w.size(); ++i) w[i] *= m[l.block[i]];
  return w;
}

std::vector<std::size_t> ascending(std::span<const double> score) {
  std::vector<std::size_t> order(score.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return score[a] < score[b]; });
  return order;
}

double weighted_auc(std::span<const double> score, std::span<const char> positive,
                    std::span<const double> weight, std::span<const std::size_t> order) {
  double pairs = 0.0, below = 0.0, total_positive = 0.0;
  for (std::size_t g = 0; g < order.size();) {
    double wp = 0.0, wn = 0.0;  // the group of tied scores
    std::size_t e = g;
    for (; e < order.size() && score[order[e]] == score[order[g]]; ++e)
      (positive[order[e]] ? wp : wn) += weight[order[e]];
    pairs += wp * (below + 0.5 * wn);
    below += wn;
    total_positive += wp;
    g = e;
  }
  return total_positive > 0.0 && below > 0.0 ? pairs / (total_positive * below) : kUndefined;
}

}  // namespace gsx::network::detail
