#pragma once
// Slip events on the friction signal mu(t).
//
// The detector follows the signal's alternating peaks and troughs with hysteresis: a peak is
// confirmed once mu has fallen min_drop below it, a trough once mu has risen min_drop above it
// (so noise smaller than min_drop never splits or creates an event). Each peak-to-trough fall of
// at least min_drop is a slip event, from the peak sample to the trough sample.
#include <cstddef>
#include <span>
#include <vector>

namespace gsx::network {

struct SlipDetectorOptions {
  // Smallest friction drop that counts as a slip (absolute, in units of mu). The default suits
  // the paper's low-confinement runs (drops of 0.02-0.1 on mu ~ 0.4); lower it for high
  // confinement, keeping it several times above the noise of mu.
  double min_drop = 0.01;
};

struct SlipEvent {
  std::size_t start = 0;  // sample index of the peak before the slip
  std::size_t end = 0;    // sample index of the trough after it
  double t_start = 0.0;
  double t_end = 0.0;
  double mu_before = 0.0;
  double mu_after = 0.0;
  double drop() const { return mu_before - mu_after; }
  double duration() const { return t_end - t_start; }
};

// t strictly increasing, same length as mu; throws std::invalid_argument otherwise.
std::vector<SlipEvent> detect_slip_events(std::span<const double> t, std::span<const double> mu,
                                          const SlipDetectorOptions& options = {});

}  // namespace gsx::network
