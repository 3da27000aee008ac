#pragma once
// How many of a World's threads each step uses. On a machine of its own the most threads are the
// fastest; beside other busy processes (a shared login node, a laptop, a second gsx on 2 cores)
// the kernel deschedules one of them now and then, and every other thread waits for it at the next
// barrier, several times a step: two threads beside one busy process on 2 cores took 4x their
// quiet time where one thread takes less than 2x. So, every kRunSeconds, the governor times a
// window of steps with the present team and one with a team one thread smaller or larger, and
// keeps whichever was faster. The bits of a run do not depend on its team (docs/design.md,
// Determinism), so neither do they on what the governor chooses.
namespace gsx::dem {

class TeamSizeGovernor {
 public:
  static constexpr double kRunSeconds = 2.0;      // between comparisons
  static constexpr double kWindowSeconds = 0.05;  // timed per team in a comparison
  static constexpr int kMinWindowSteps = 20;
  static constexpr int kSettleSteps = 5;   // untimed after a team change (re-split, cold caches)
  static constexpr double kMargin = 0.05;  // the other team must be this much faster to win

  // `most`: the threads the World was given (1: the governor never changes anything).
  explicit TeamSizeGovernor(int most);

  int team() const { return team_; }
  // The wall time of the step just run with team().
  void record(double seconds);

 private:
  enum class Phase { run, baseline, probe };
  int candidate() const;
  void start_window(Phase phase, int settle_steps);

  int most_;
  int team_;
  Phase phase_ = Phase::run;
  double run_seconds_ = 0;
  int settle_left_ = 0;
  double window_seconds_ = 0;
  int window_steps_ = 0;
  int baseline_team_ = 0;
  double baseline_per_step_ = 0;
  bool probe_up_ = false;  // which way the next comparison looks when both are possible
};

}  // namespace gsx::dem
