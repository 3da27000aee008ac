#include "gsx/dem/team_size_governor.hpp"

#include <algorithm>

namespace gsx::dem {

TeamSizeGovernor::TeamSizeGovernor(int most) : most_(std::max(most, 1)), team_(most_) {}

int TeamSizeGovernor::candidate() const {
  if (probe_up_ && team_ < most_) return team_ + 1;
  return team_ > 1 ? team_ - 1 : team_ + 1;
}

void TeamSizeGovernor::start_window(Phase phase, int settle_steps) {
  phase_ = phase;
  settle_left_ = settle_steps;
  window_seconds_ = 0;
  window_steps_ = 0;
}

void TeamSizeGovernor::record(double seconds) {
  if (most_ == 1) return;
  if (phase_ == Phase::run) {
    run_seconds_ += seconds;
    if (run_seconds_ >= kRunSeconds) start_window(Phase::baseline, 0);
    return;
  }
  if (settle_left_ > 0) {
    --settle_left_;
    return;
  }
  window_seconds_ += seconds;
  ++window_steps_;
  if (window_seconds_ < kWindowSeconds || window_steps_ < kMinWindowSteps) return;
  const double per_step = window_seconds_ / window_steps_;
  if (phase_ == Phase::baseline) {
    baseline_team_ = team_;
    baseline_per_step_ = per_step;
    team_ = candidate();
    start_window(Phase::probe, kSettleSteps);
    return;
  }
  if (per_step > (1.0 - kMargin) * baseline_per_step_) team_ = baseline_team_;
  probe_up_ = !probe_up_;
  run_seconds_ = 0;
  phase_ = Phase::run;
}

}  // namespace gsx::dem
