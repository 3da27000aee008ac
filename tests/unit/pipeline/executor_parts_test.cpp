// The parts of the executors that need no scheduler: sbatch's argument list, SLURM's time format
// and job states, the CPU allocation, the floating-point fingerprint, a command's output.
#include <gtest/gtest.h>
#include <sched.h>
#include <stdlib.h>

#include <algorithm>
#include <cmath>

#include "exec/command_output.hpp"
#include "exec/cpu_allocation.hpp"
#include "exec/progress_display.hpp"
#include "exec/slurm_scheduler.hpp"
#include "stages/physics_version.hpp"

namespace gsx::exec {
namespace {

bool has(const std::vector<std::string>& args, const std::string& arg) {
  return std::find(args.begin(), args.end(), arg) != args.end();
}

SlurmSubmission submission() {
  SlurmSubmission s;
  s.job_name = "gsx:fig3:shear/2 of base";
  s.directory = "/scratch/my runs/100% \"dense\"/stages/abc";
  s.cpus = 4;
  s.after_ok = {"17", "18_3"};
  s.time_limit_seconds = 5400.0;
  s.signal_before_limit_seconds = 300.0;
  s.partition = "short";
  s.extra_args = {"--constraint=skylake", "--mem=4G"};
  s.batch_script = "/scratch/my runs/slurm/stage_job.sh";
  s.command = {"/opt/gsx bin/gsx", "worker", "--stage", s.directory.string()};
  return s;
}

TEST(SlurmSubmission, IsOneArgvWithTheDependenciesLimitsAndTheWorkerCommandLast) {
  const auto args = sbatch_arguments(submission());
  EXPECT_EQ(args.front(), "sbatch");
  EXPECT_TRUE(has(args, "--parsable"));
  EXPECT_TRUE(has(args, "--job-name=gsx:fig3:shear/2 of base"));
  EXPECT_TRUE(has(args, "--cpus-per-task=4"));
  EXPECT_TRUE(has(args, "--export=ALL,OMP_NUM_THREADS=4"));
  EXPECT_TRUE(has(args, "--dependency=afterok:17:18_3"));
  EXPECT_TRUE(has(args, "--kill-on-invalid-dep=yes"));
  EXPECT_TRUE(has(args, "--signal=B:TERM@300"));
  EXPECT_TRUE(has(args, "--time=0-01:30:00"));
  EXPECT_TRUE(has(args, "--partition=short"));
  EXPECT_FALSE(std::any_of(args.begin(), args.end(),
                           [](const std::string& a) { return a.rfind("--account", 0) == 0; }));
  EXPECT_TRUE(has(args, "--constraint=skylake"));
  // sbatch would expand "%" in --output; the directory's own is doubled.
  EXPECT_TRUE(has(args, "--output=/scratch/my runs/100%% \"dense\"/stages/abc/stage.log"));
  EXPECT_TRUE(has(args, "--chdir=/scratch/my runs/100% \"dense\"/stages/abc"));
  // The batch script, then the worker's argv as separate arguments, untouched.
  const auto script = std::find(args.begin(), args.end(), "/scratch/my runs/slurm/stage_job.sh");
  ASSERT_NE(script, args.end());
  EXPECT_EQ(std::vector<std::string>(script + 1, args.end()), submission().command);
}

TEST(SlurmSubmission, WithoutInputsOrLimitsItAsksForNeither) {
  SlurmSubmission s = submission();
  s.after_ok.clear();
  s.time_limit_seconds.reset();
  const auto args = sbatch_arguments(s);
  EXPECT_FALSE(std::any_of(args.begin(), args.end(), [](const std::string& a) {
    return a.rfind("--dependency", 0) == 0 || a.rfind("--time", 0) == 0;
  }));
}

TEST(SlurmSubmission, BatchScriptOnlyExecutesItsArguments) {
  const std::string script = slurm_batch_script_text();
  EXPECT_EQ(script.rfind("#!/bin/sh\n", 0), 0u);
  EXPECT_NE(script.find("\nexec \"$@\"\n"), std::string::npos);
}

TEST(SlurmTime, IsWholeMinutesRoundedUpInDaysHoursMinutes) {
  EXPECT_EQ(slurm_time(1.0), "0-00:01:00");
  EXPECT_EQ(slurm_time(60.0), "0-00:01:00");
  EXPECT_EQ(slurm_time(61.0), "0-00:02:00");
  EXPECT_EQ(slurm_time(36.0 * 3600.0 + 30.0), "1-12:01:00");
}

TEST(SlurmState, PendingAndRunningAreLiveEndedStatesAreNot) {
  for (const char* state : {"PENDING", "RUNNING", "COMPLETING", "CONFIGURING", "SUSPENDED"}) {
    EXPECT_TRUE(slurm_state_is_live(state)) << state;
  }
  for (const char* state :
       {"COMPLETED", "FAILED", "CANCELLED", "TIMEOUT", "NODE_FAIL", "OUT_OF_MEMORY", ""}) {
    EXPECT_FALSE(slurm_state_is_live(state)) << state;
  }
}

TEST(CpuAllocation, IsTheAffinityMaskWithinSlurmsAllocation) {
  cpu_set_t mask;
  CPU_ZERO(&mask);
  ASSERT_EQ(::sched_getaffinity(0, sizeof mask, &mask), 0);
  const int affinity = CPU_COUNT(&mask);
  ::unsetenv("SLURM_CPUS_PER_TASK");
  EXPECT_EQ(available_cpus(), affinity);
  ::setenv("SLURM_CPUS_PER_TASK", "1", 1);
  EXPECT_EQ(available_cpus(), 1);
  ::setenv("SLURM_CPUS_PER_TASK", "not a number", 1);
  EXPECT_EQ(available_cpus(), affinity);
  ::unsetenv("SLURM_CPUS_PER_TASK");
  // Narrowed to one CPU (as `taskset -c 0` would), one core is what it says.
  cpu_set_t one;
  CPU_ZERO(&one);
  for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
    if (CPU_ISSET(cpu, &mask)) {
      CPU_SET(cpu, &one);
      break;
    }
  }
  ASSERT_EQ(::sched_setaffinity(0, sizeof one, &one), 0);
  EXPECT_EQ(available_cpus(), 1);
  ASSERT_EQ(::sched_setaffinity(0, sizeof mask, &mask), 0);
}

TEST(FloatingPointFingerprint, NamesTheCompiledInstructionSetAndTheLibmVariant) {
  const std::string fingerprint = stages::floating_point_fingerprint();
  const auto slash = fingerprint.find('/');
  ASSERT_NE(slash, std::string::npos) << fingerprint;
  EXPECT_EQ(fingerprint.substr(slash + 1, 4), "libm") << fingerprint;
#if defined(__FMA__)
  EXPECT_NE(fingerprint.substr(0, slash).find("fma"), std::string::npos) << fingerprint;
#else
  EXPECT_EQ(fingerprint.substr(0, slash).find("fma"), std::string::npos) << fingerprint;
#endif
  // Part of every stage key through the physics version.
  EXPECT_NE(stages::physics_version().find("+fp-" + fingerprint), std::string::npos);
}

TEST(CommandOutput, KeepsStdoutAndStderrApartAndTheExitCode) {
  const auto result = run_command({"sh", "-c", "echo out; echo err >&2; exit 3"});
  EXPECT_EQ(result.exit_code, 3);
  EXPECT_EQ(result.out, "out\n");
  EXPECT_EQ(result.err, "err\n");
  EXPECT_EQ(run_command({"/no/such/program"}).exit_code, 127);
}

TEST(ProgressLine, IsCutToTheTerminalWidthWithoutSplittingACharacter) {
  EXPECT_EQ(exec::fit_to_width("12345", 5), "12345");
  EXPECT_EQ(exec::fit_to_width("123456", 5), "12...");
  // "μ" is two bytes and one column: cut by characters, never inside one
  EXPECT_EQ(exec::fit_to_width("\u03bc\u03bc\u03bc\u03bc\u03bc\u03bc", 5), "\u03bc\u03bc...");
  EXPECT_EQ(exec::fit_to_width("123456", 2), "..");
  EXPECT_EQ(exec::fit_to_width("123456", 0), "");
}

TEST(ProgressLine, DurationsStayReadableAtAnyRate) {
  EXPECT_EQ(exec::format_duration(65.0), "1:05");
  EXPECT_EQ(exec::format_duration(3725.0), "1:02:05");
  EXPECT_EQ(exec::format_duration(-1.0), "?");
  EXPECT_EQ(exec::format_duration(std::nan("")), "?");
  // a timestep of 1e-300 s gives a rate near zero: no wrapped integer
  EXPECT_EQ(exec::format_duration(exec::eta_seconds(1e-300, 10.0)), ">999 h");
}

}  // namespace
}  // namespace gsx::exec
