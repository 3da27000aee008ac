#pragma once
// Running a gsx binary from a test: to completion with its output, or in the background to be
// signalled; and the contents of a results database as text, for comparing runs.
#include <sys/types.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace gsx::testing {

struct ProcessResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

ProcessResult run_process(const std::vector<std::string>& argv,
                          const std::map<std::string, std::string>& env = {});
pid_t start_process(const std::vector<std::string>& argv, const std::filesystem::path& output,
                    const std::map<std::string, std::string>& env = {});
int wait_process(pid_t pid);

// Every row of the result tables (time_series, network_measures, particle_snapshots,
// slip_events, artifacts) in key order, one line each, numbers in full precision.
std::string dump_results(const std::filesystem::path& database);
std::int64_t count_rows(const std::filesystem::path& database, const std::string& sql);

}  // namespace gsx::testing
