#include "gsx/network/event_response.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "series_checks.hpp"

namespace gsx::network {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double median(std::vector<double> values) {
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid), values.end());
  const double upper = values[mid];
  if (values.size() % 2 == 1) return upper;
  const double lower =
      *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid));
  return 0.5 * (lower + upper);
}

// Indices of samples with lo <= t <= hi.
std::pair<std::size_t, std::size_t> samples_within(std::span<const double> t, double lo,
                                                   double hi) {
  const auto first = std::lower_bound(t.begin(), t.end(), lo);
  const auto last = std::upper_bound(t.begin(), t.end(), hi);
  const auto b = static_cast<std::size_t>(first - t.begin());
  const auto e = static_cast<std::size_t>(last - t.begin());
  return {b, std::max(b, e)};
}

}  // namespace

RunResponse event_response(std::span<const SlipEvent> events, std::span<const double> tx,
                           std::span<const double> x, const ResponseOptions& options) {
  detail::check_series(tx, x, "event_response");
  const double sign = options.direction == Direction::kUp ? 1.0 : -1.0;
  RunResponse run;
  std::size_t spikes = 0;
  for (std::size_t k = 0; k < events.size(); ++k) {
    const SlipEvent& event = events[k];
    EventResponse response{kNaN, kNaN, kNaN, kNaN, kNaN, false, kNaN};
    const auto [wb, we] =
        samples_within(tx, event.t_start - options.window, event.t_end + options.window);
    const double stick_to = event.t_start - options.window;
    const auto [sb, se] = samples_within(tx, stick_to - options.baseline, stick_to);
    std::vector<double> stick;
    for (std::size_t i = sb, e = 0; i < se; ++i) {
      // Leave out the samples in a slip's window (events are in time order): those beside a
      // slip were taken for it (layer/slip_recorder.hpp) and would crowd the stick phase.
      while (e < events.size() && events[e].t_end + options.window < tx[i]) ++e;
      if (e < events.size() && events[e].t_start - options.window <= tx[i]) continue;
      stick.push_back(x[i]);
    }
    if (wb < we && stick.size() >= kMinStickSamples) {
      std::size_t best = wb;
      for (std::size_t i = wb; i < we; ++i)
        if (sign * x[i] > sign * x[best]) best = i;
      response.peak = x[best];
      response.t_peak = tx[best];
      response.background = median(stick);
      for (double& value : stick) value = std::abs(value - response.background);
      response.noise = 1.4826 * median(stick);
      response.ratio = response.peak / response.background;
      const double departure = sign * (response.peak - response.background);
      response.spike = departure > options.spike_sigmas * response.noise && departure > 0.0 &&
                       departure > options.min_relative_change * std::abs(response.background);
      response.recovery = x[we - 1] - response.peak;
      ++run.tested;
    }
    spikes += response.spike ? 1 : 0;
    run.events.push_back(response);
  }
  run.spike_fraction =
      run.tested == 0 ? 0.0 : static_cast<double>(spikes) / static_cast<double>(run.tested);
  return run;
}

}  // namespace gsx::network
