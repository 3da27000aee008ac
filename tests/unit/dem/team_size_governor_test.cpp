// TeamSizeGovernor: fed step times of a machine where one team is faster, it settles on that team,
// and follows when the machine changes (another process starts or stops).
#include "gsx/dem/team_size_governor.hpp"

#include <gtest/gtest.h>

#include <functional>

namespace gsx::dem {
namespace {

// Runs `seconds` of simulated steps, each taking `step_time(team)`; returns the fraction of the
// steps that used `team_of_interest`.
double share_of_team(TeamSizeGovernor& governor, double seconds,
                     const std::function<double(int)>& step_time, int team_of_interest) {
  double elapsed = 0;
  long steps = 0, with_team = 0;
  while (elapsed < seconds) {
    const double t = step_time(governor.team());
    with_team += governor.team() == team_of_interest ? 1 : 0;
    ++steps;
    governor.record(t);
    elapsed += t;
  }
  return static_cast<double>(with_team) / static_cast<double>(steps);
}

// Two threads 1.6x faster than one, as on a quiet machine with 2 cores.
double quiet(int team) {
  return team == 2 ? 60e-6 : 96e-6;
}
// One busy process beside them: two threads wait for each other at every barrier.
double beside_a_busy_process(int team) {
  return team == 2 ? 250e-6 : 100e-6;
}

TEST(TeamSizeGovernor, OnAQuietMachineKeepsEveryThreadButForItsShortComparisons) {
  TeamSizeGovernor governor(2);
  EXPECT_EQ(governor.team(), 2);
  EXPECT_GT(share_of_team(governor, 60.0, quiet, 2), 0.97);
  EXPECT_EQ(governor.team(), 2);
}

TEST(TeamSizeGovernor, BesideABusyProcessUsesFewerThreadsAndReturnsWhenItStops) {
  TeamSizeGovernor governor(2);
  EXPECT_GT(share_of_team(governor, 60.0, beside_a_busy_process, 1), 0.9);
  EXPECT_EQ(governor.team(), 1);
  share_of_team(governor, 2 * TeamSizeGovernor::kRunSeconds + 1.0, quiet, 2);
  EXPECT_EQ(governor.team(), 2);
}

TEST(TeamSizeGovernor, OneThreadIsNeverChanged) {
  TeamSizeGovernor governor(1);
  share_of_team(governor, 10.0, beside_a_busy_process, 1);
  EXPECT_EQ(governor.team(), 1);
}

TEST(TeamSizeGovernor, WithManyThreadsWalksToTheFastestTeam) {
  TeamSizeGovernor governor(8);
  // Fastest with 3 threads (5 cores taken by others): each thread fewer or more is slower.
  const auto three_free_cores = [](int team) { return team <= 3 ? 300e-6 / team : 100e-6 * team; };
  share_of_team(governor, 120.0, three_free_cores, 3);
  EXPECT_EQ(governor.team(), 3);
}

}  // namespace
}  // namespace gsx::dem
