#pragma once
// Reports when a run leaves (and re-enters) the quasi-static regime, I <= 1e-3 (the paper's
// criterion). The caller computes I for its geometry (for a sheared layer, I = gamma_dot d /
// sqrt(P / rho)) and feeds it here, typically from a World observer.
#include <cmath>
#include <cstdint>
#include <functional>
#include <utility>

namespace gsx::dem {

inline constexpr double kQuasiStaticLimit = 1e-3;

// I = shear_rate * diameter / sqrt(pressure / density).
inline double inertial_number(double shear_rate, double diameter, double pressure, double density) {
  return shear_rate * diameter / std::sqrt(pressure / density);
}

struct RegimeChange {
  std::uint64_t step = 0;
  double time = 0;
  double inertial_number = 0;
  bool quasi_static = true;  // the regime entered
};

class QuasiStaticMonitor {
 public:
  using Reporter = std::function<void(const RegimeChange&)>;
  explicit QuasiStaticMonitor(Reporter report, double limit = kQuasiStaticLimit)
      : report_(std::move(report)), limit_(limit) {}

  // Records I at a step; calls the reporter when the regime changes.
  void update(std::uint64_t step, double time, double inertial_number) {
    if (inertial_number > max_) max_ = inertial_number;
    const bool quasi_static = !(inertial_number > limit_);
    if (!quasi_static) ++samples_above_;
    if (quasi_static != quasi_static_) {
      quasi_static_ = quasi_static;
      if (report_) report_({step, time, inertial_number, quasi_static});
    }
  }
  bool quasi_static() const { return quasi_static_; }
  double max_inertial_number() const { return max_; }
  std::uint64_t samples_above() const { return samples_above_; }
  double limit() const { return limit_; }

 private:
  Reporter report_;
  double limit_;
  bool quasi_static_ = true;
  double max_ = 0;
  std::uint64_t samples_above_ = 0;
};

}  // namespace gsx::dem
