#pragma once
// The stacked profile of epoch_statistics: each event's bin means of x minus its reference level,
// against (t - t_start) / scale, averaged over events with a bootstrap band over events.
#include <cstddef>
#include <span>
#include <vector>

#include "gsx/network/epoch_statistics.hpp"
#include "sample_ranges.hpp"

namespace gsx::network::detail {

class ProfileStack {
 public:
  // Bins of `width` from lo, covering [lo, hi].
  ProfileStack(double lo, double hi, double width);

  // One event: its samples within `room` (those between its neighbouring slips).
  void add(double t_start, double scale, SampleRange room, double reference,
           std::span<const double> t, std::span<const double> x);
  // One bootstrap replicate, m[k] the multiplicity of the k-th event added.
  void resample(std::span<const double> m);
  std::vector<ProfilePoint> points(double confidence) const;

 private:
  double lo_, width_;
  std::size_t bins_;
  std::vector<std::vector<double>> columns_;     // per bin, each event's mean (NaN: no sample)
  std::vector<std::vector<double>> replicates_;  // per bin, the bootstrap means
};

}  // namespace gsx::network::detail
