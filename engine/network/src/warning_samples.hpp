#pragma once
// What precursor_skill and logistic_gain share: the checks of their input, the samples that
// enter one horizon with their labels, the cycle bootstrap and the time-weighted AUC.
#include <cstddef>
#include <span>
#include <vector>

#include "gsx/network/precursor_skill.hpp"

namespace gsx::network::detail {

// Throws std::invalid_argument (naming `what`) unless every series has one value per stick
// sample, no stick sample lies inside an event's [t_start, t_end], and every target is an event.
// Returns the targets' onsets in time order.
std::vector<double> checked_onsets(const StickSamples& samples,
                                   std::span<const std::span<const double>> series,
                                   std::span<const SlipEvent> all_events,
                                   std::span<const std::size_t> target_events, const char* what);

// The stick samples whose series are all finite, labelled for one horizon.
struct Labelled {
  std::vector<std::size_t> sample;  // index into StickSamples
  std::vector<double> weight;       // StickSamples::weight
  std::vector<char> positive;       // a target onset in (t, t + horizon]
  std::vector<std::size_t> block;   // the sample's cycle, numbered 0..blocks-1
  std::size_t blocks = 0;
  std::size_t positives = 0;
};
Labelled labelled(const StickSamples& samples, std::span<const std::span<const double>> series,
                  std::span<const double> onsets, double horizon);

// Sample weights of one bootstrap replicate over whole cycles.
std::vector<double> resampled_weights(const Labelled& l, Resampler& rng);

// Samples in ascending order of score.
std::vector<std::size_t> ascending(std::span<const double> score);

// P(score of a positive > score of a negative) with the weights, ties counting half; NaN
// without weight in either class. `order`: ascending(score).
double weighted_auc(std::span<const double> score, std::span<const char> positive,
                    std::span<const double> weight, std::span<const std::size_t> order);

}  // namespace gsx::network::detail
