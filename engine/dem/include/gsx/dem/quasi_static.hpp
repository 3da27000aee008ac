#pragma once
// The quasi-static regime, I <= 1e-3 (the paper's criterion; GDR MiDi 2004): the inertial number
// and the change of regime a sheared layer reports (LayerCallbacks::on_regime_change).
#include <cmath>
#include <cstdint>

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

}  // namespace gsx::dem
