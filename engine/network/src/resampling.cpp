#include "gsx/network/resampling.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sorted_quantile.hpp"

namespace gsx::network {
namespace {

// Acklam's rational approximation of the normal quantile (relative error < 1.2e-9).
double acklam(double p) {
  constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                          1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                          6.680131188771972e+01, -1.328068155288572e+01};
  constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                          -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                          3.754408661907416e+00};
  constexpr double kLow = 0.02425;
  auto tail = [&](double q) {
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  };
  if (p < kLow) return tail(std::sqrt(-2.0 * std::log(p)));
  if (p > 1.0 - kLow) return -tail(std::sqrt(-2.0 * std::log(1.0 - p)));
  const double q = p - 0.5;
  const double r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
}

}  // namespace

double normal_quantile(double p) {
  if (!(p > 0.0 && p < 1.0)) return kUndefined;
  // One Halley step on Phi(x) = p brings Acklam's approximation to full double precision.
  const double x = acklam(p);
  const double e = 0.5 * std::erfc(-x / std::numbers::sqrt2) - p;
  const double u = e * std::sqrt(2.0 * std::numbers::pi) * std::exp(0.5 * x * x);
  return x - u / (1.0 + 0.5 * x * u);
}

double two_sided_z(double confidence) {
  return normal_quantile(0.5 + 0.5 * confidence);
}

Proportion wilson_interval(std::size_t successes, std::size_t trials, double confidence) {
  Proportion p{successes, trials};
  if (trials == 0) return p;
  const double n = static_cast<double>(trials);
  const double f = static_cast<double>(successes) / n;
  const double z = two_sided_z(confidence);
  const double z2 = z * z;
  const double centre = (f + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z * std::sqrt(f * (1.0 - f) / n + z2 / (4.0 * n * n)) / (1.0 + z2 / n);
  p.fraction = f;
  // At 0 and at n successes the bound is 0 (or 1) exactly; the formula leaves a rounding error.
  p.lo = successes == 0 ? 0.0 : std::max(0.0, centre - half);
  p.hi = successes == trials ? 1.0 : std::min(1.0, centre + half);
  return p;
}

double quantile(std::vector<double> values, double p) {
  std::erase_if(values, [](double v) { return std::isnan(v); });
  if (values.empty()) return kUndefined;
  std::sort(values.begin(), values.end());
  return detail::sorted_quantile(values, std::clamp(p, 0.0, 1.0));
}

Interval percentile_interval(std::vector<double> values, double confidence) {
  return {quantile(values, 0.5 - 0.5 * confidence), quantile(values, 0.5 + 0.5 * confidence)};
}

std::vector<double> Resampler::multiplicities(std::size_t n) {
  std::vector<double> counts(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) counts[index(n)] += 1.0;
  return counts;
}

}  // namespace gsx::network
