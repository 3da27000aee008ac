#include "gsx/network/slip_events.hpp"

#include <stdexcept>

#include "series_checks.hpp"

namespace gsx::network {

std::vector<SlipEvent> detect_slip_events(std::span<const double> t, std::span<const double> mu,
                                          const SlipDetectorOptions& options) {
  detail::check_series(t, mu, "detect_slip_events");
  if (!(options.min_drop > 0.0)) throw std::invalid_argument("detect_slip_events: min_drop <= 0");
  std::vector<SlipEvent> events;
  if (mu.empty()) return events;
  // Zig-zag with hysteresis: rising, the running maximum is the candidate peak until mu falls
  // min_drop below it; falling, the running minimum is the candidate trough until mu rises
  // min_drop above it, which confirms the event.
  bool rising = true;
  std::size_t peak = 0;
  std::size_t trough = 0;
  for (std::size_t i = 1; i < mu.size(); ++i) {
    if (rising) {
      if (mu[i] > mu[peak]) {
        peak = i;
      } else if (mu[peak] - mu[i] >= options.min_drop) {
        rising = false;
        trough = i;
      }
    } else if (mu[i] < mu[trough]) {
      trough = i;
    } else if (mu[i] - mu[trough] >= options.min_drop) {
      events.push_back({peak, trough, t[peak], t[trough], mu[peak], mu[trough]});
      rising = true;
      peak = i;
    }
  }
  return events;
}

}  // namespace gsx::network
