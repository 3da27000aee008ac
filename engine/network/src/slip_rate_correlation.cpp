#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "gsx/network/event_response.hpp"
#include "series_checks.hpp"

namespace gsx::network {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Linear interpolation of (t, y) at time s, clamped to the ends.
double interpolate(std::span<const double> t, std::span<const double> y, double s) {
  if (s <= t.front()) return y.front();
  if (s >= t.back()) return y.back();
  const auto hi = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), s) - t.begin());
  const double w = (s - t[hi - 1]) / (t[hi] - t[hi - 1]);
  return y[hi - 1] + w * (y[hi] - y[hi - 1]);
}

double pearson(const std::vector<double>& a, const std::vector<double>& b) {
  const auto n = static_cast<double>(a.size());
  double ma = 0.0;
  double mb = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ma += a[i];
    mb += b[i];
  }
  ma /= n;
  mb /= n;
  double sab = 0.0;
  double saa = 0.0;
  double sbb = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa > 0.0 && sbb > 0.0 ? sab / std::sqrt(saa * sbb) : kNaN;
}

}  // namespace

CrossCorrelation slip_rate_correlation(std::span<const double> tmu, std::span<const double> mu,
                                       std::span<const double> tx, std::span<const double> x,
                                       int max_lag) {
  detail::check_series(tmu, mu, "slip_rate_correlation (mu)");
  detail::check_series(tx, x, "slip_rate_correlation (x)");
  if (max_lag < 0) throw std::invalid_argument("slip_rate_correlation: max_lag < 0");
  CrossCorrelation result;
  result.max_lag = max_lag;
  result.r.assign(static_cast<std::size_t>(2 * max_lag + 1), kNaN);
  result.best_r = kNaN;
  const std::size_t n = tx.size();
  if (mu.empty() || n < 2) return result;
  // -dmu/dt on x's grid: central differences inside, one-sided at the ends.
  std::vector<double> mu_at(n);
  for (std::size_t i = 0; i < n; ++i) mu_at[i] = interpolate(tmu, mu, tx[i]);
  std::vector<double> rate(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t lo = i == 0 ? 0 : i - 1;
    const std::size_t hi = i + 1 == n ? i : i + 1;
    rate[i] = -(mu_at[hi] - mu_at[lo]) / (tx[hi] - tx[lo]);
  }
  for (int lag = -max_lag; lag <= max_lag; ++lag) {
    std::vector<double> a;
    std::vector<double> b;
    for (std::size_t i = 0; i < n; ++i) {
      const auto j = static_cast<std::ptrdiff_t>(i) + lag;
      if (j < 0 || j >= static_cast<std::ptrdiff_t>(n)) continue;
      a.push_back(rate[i]);
      b.push_back(x[static_cast<std::size_t>(j)]);
    }
    if (a.size() < 3) continue;
    const double r = pearson(a, b);
    result.r[static_cast<std::size_t>(lag + max_lag)] = r;
    if (!std::isnan(r) && (std::isnan(result.best_r) || r > result.best_r)) {
      result.best_r = r;
      result.best_lag = lag;
    }
  }
  return result;
}

}  // namespace gsx::network
