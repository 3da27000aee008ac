#pragma once
// Synthetic stick-slip signals with known events: mu rises linearly during each stick phase and
// drops over a few samples at each slip; b_mean spikes and z_mean dips at each slip.
#include <cstddef>
#include <random>
#include <vector>

namespace gsx::network::testing {

struct StickSlip {
  std::vector<double> t, mu, b_mean, z_mean;
  std::vector<std::size_t> slip_start, slip_end;  // sample indices of each true event
  std::vector<double> drop;
};

// `cycles` stick phases of `stick` samples (mu rising by `rise`), each followed by a slip of
// `slip` samples dropping by `drops[k % drops.size()]` from the last stick sample; Gaussian
// noise of std `noise` on mu.
inline StickSlip stick_slip(int cycles, int stick, int slip, double rise,
                            const std::vector<double>& drops, double noise, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  StickSlip s;
  double mu = 0.4;
  double time = 0.0;
  auto sample = [&](double b, double z) {
    s.t.push_back(time);
    s.mu.push_back(mu + noise * gauss(rng));
    s.b_mean.push_back(b * (1.0 + 0.01 * gauss(rng)));
    s.z_mean.push_back(z * (1.0 + 0.001 * gauss(rng)));
    time += 1e-3;
  };
  for (int c = 0; c < cycles; ++c) {
    for (int i = 0; i < stick; ++i) {
      sample(3e-3, 5.0);
      mu += rise / stick;
    }
    const double drop = drops[static_cast<std::size_t>(c) % drops.size()];
    // The peak is the last stick sample (index before the slip samples).
    s.slip_start.push_back(s.t.size() - 1);
    for (int i = 0; i < slip; ++i) {
      mu -= (drop + rise / stick) / slip;
      sample(6e-3, 4.5);
    }
    s.slip_end.push_back(s.t.size() - 1);
    s.drop.push_back(drop);
    mu += rise / stick;
  }
  for (int i = 0; i < stick; ++i) {
    sample(3e-3, 5.0);
    mu += rise / stick;
  }
  return s;
}

}  // namespace gsx::network::testing
