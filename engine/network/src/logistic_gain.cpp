// logistic_gain (precursor_skill.hpp): the AUC a signal adds to a logistic model of a baseline.
#include <algorithm>
#include <array>
#include <cmath>

#include "gsx/network/precursor_skill.hpp"
#include "warning_samples.hpp"

namespace gsx::network {
namespace {

constexpr double kRidge = 1e-6;  // on weights summing to 1: standardised features have Hessian
                                 // entries of order 0.1, so the ridge only bounds a separation
constexpr int kMaxIterations = 100;

using Matrix = std::vector<std::vector<double>>;

// Solves a x = b for a small symmetric positive definite a (Gaussian elimination).
std::vector<double> solve(Matrix a, std::vector<double> b) {
  const std::size_t k = b.size();
  for (std::size_t c = 0; c < k; ++c) {
    for (std::size_t r = c + 1; r < k; ++r) {
      const double f = a[r][c] / a[c][c];
      for (std::size_t j = c; j < k; ++j) a[r][j] -= f * a[c][j];
      b[r] -= f * b[c];
    }
  }
  for (std::size_t c = k; c-- > 0;) {
    for (std::size_t j = c + 1; j < k; ++j) b[c] -= a[c][j] * b[j];
    b[c] /= a[c][c];
  }
  return b;
}

// log(1 + e^eta) without overflow.
double softplus(double eta) {
  return eta > 0.0 ? eta + std::log1p(std::exp(-eta)) : std::log1p(std::exp(eta));
}

// An intercept and the features standardised with the weights of the full sample; the
// bootstrap refits on the same design (the scaling only conditions the fit).
Matrix design(const Matrix& features, std::span<const double> w) {
  double total = 0.0;
  for (double v : w) total += v;
  Matrix z{std::vector<double>(w.size(), 1.0)};
  for (const std::vector<double>& f : features) {
    double mean = 0.0, var = 0.0;
    for (std::size_t i = 0; i < w.size(); ++i) mean += w[i] * f[i] / total;
    for (std::size_t i = 0; i < w.size(); ++i) var += w[i] * (f[i] - mean) * (f[i] - mean) / total;
    const double sd = std::sqrt(var);
    std::vector<double> column(w.size(), 0.0);  // a constant feature carries nothing
    for (std::size_t i = 0; sd > 0.0 && i < w.size(); ++i) column[i] = (f[i] - mean) / sd;
    z.push_back(std::move(column));
  }
  return z;
}

std::vector<double> predictor(const Matrix& z, std::span<const double> beta) {
  std::vector<double> eta(z[0].size(), 0.0);
  for (std::size_t a = 0; a < z.size(); ++a)
    for (std::size_t i = 0; i < eta.size(); ++i) eta[i] += beta[a] * z[a][i];
  return eta;
}

// The coefficients maximising the ridge-penalised log-likelihood with the weights w (taken to sum
// to 1), by Newton's method with step halving from `beta`.
std::vector<double> fit(const Matrix& z, std::span<const char> positive, std::vector<double> w,
                        std::vector<double> beta) {
  double total = 0.0;
  for (double v : w) total += v;
  for (double& v : w) v /= total;
  const std::size_t k = z.size();
  auto objective = [&](std::span<const double> b) {
    const std::vector<double> eta = predictor(z, b);
    double value = 0.0;
    for (std::size_t i = 0; i < w.size(); ++i)
      value += w[i] * ((positive[i] ? eta[i] : 0.0) - softplus(eta[i]));
    for (double c : b) value -= 0.5 * kRidge * c * c;
    return value;
  };
  double current = objective(beta);
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    const std::vector<double> eta = predictor(z, beta);
    std::vector<double> gradient(k, 0.0);
    Matrix hessian(k, std::vector<double>(k, 0.0));
    for (std::size_t i = 0; i < w.size(); ++i) {
      const double p = 1.0 / (1.0 + std::exp(-eta[i]));
      const double r = w[i] * ((positive[i] ? 1.0 : 0.0) - p), v = w[i] * p * (1.0 - p);
      for (std::size_t a = 0; a < k; ++a) {
        gradient[a] += r * z[a][i];
        for (std::size_t b = 0; b <= a; ++b) hessian[a][b] += v * z[a][i] * z[b][i];
      }
    }
    for (std::size_t a = 0; a < k; ++a) {
      gradient[a] -= kRidge * beta[a];
      hessian[a][a] += kRidge;
      for (std::size_t b = 0; b < a; ++b) hessian[b][a] = hessian[a][b];
    }
    const std::vector<double> step = solve(hessian, gradient);
    std::vector<double> trial(k);
    double next = current;
    for (double scale = 1.0; scale > 1e-9; scale *= 0.5) {
      for (std::size_t a = 0; a < k; ++a) trial[a] = beta[a] + scale * step[a];
      next = objective(trial);
      if (next >= current) break;
    }
    if (!(next >= current)) break;  // no step improves: at the optimum to rounding
    beta = trial;
    // The log-likelihood is a weighted mean of order 0.1-1: 1e-12 is converged for any AUC.
    if (next - current < 1e-12) break;
    current = next;
  }
  return beta;
}

// A model's design and its coefficients on the full sample, the warm start of its refits.
struct Model {
  Matrix z;
  std::vector<double> beta;

  Model(const Matrix& features, std::span<const char> positive, std::span<const double> w)
      : z(design(features, w)),
        beta(fit(z, positive, {w.begin(), w.end()}, std::vector<double>(z.size(), 0.0))) {}

  // The AUC of the linear predictor refitted with the weights w (in-sample).
  double auc(std::span<const char> positive, const std::vector<double>& w) const {
    const std::vector<double> eta = predictor(z, fit(z, positive, w, beta));
    return detail::weighted_auc(eta, positive, w, detail::ascending(eta));
  }
};

}  // namespace

std::vector<LogisticGain> logistic_gain(const StickSamples& samples, std::span<const double> base,
                                        std::span<const double> x,
                                        std::span<const SlipEvent> all_events,
                                        std::span<const std::size_t> target_events,
                                        const PrecursorOptions& options) {
  const std::array<std::span<const double>, 2> series{base, x};
  const std::vector<double> onsets =
      detail::checked_onsets(samples, series, all_events, target_events, "logistic_gain");
  std::vector<LogisticGain> gains;
  for (double horizon : options.horizons) {
    const detail::Labelled l = detail::labelled(samples, series, onsets, horizon);
    Matrix combined(2);
    for (std::size_t j : l.sample) {
      combined[0].push_back(base[j]);
      combined[1].push_back(x[j]);
    }
    LogisticGain g;
    g.horizon = horizon;
    if (l.positives > 0 && l.positives < l.sample.size()) {
      const Model base_model({combined[0]}, l.positive, l.weight);
      const Model combined_model(combined, l.positive, l.weight);
      g.auc_base = base_model.auc(l.positive, l.weight);
      g.auc_combined = combined_model.auc(l.positive, l.weight);
      g.delta = g.auc_combined - g.auc_base;
      Resampler rng(options.seed);
      std::vector<double> deltas;
      for (std::size_t r = 0; r < options.bootstrap; ++r) {
        const std::vector<double> w = detail::resampled_weights(l, rng);
        deltas.push_back(combined_model.auc(l.positive, w) - base_model.auc(l.positive, w));
      }
      g.delta_band = percentile_interval(std::move(deltas), options.confidence);
    }
    gains.push_back(g);
  }
  return gains;
}

}  // namespace gsx::network
