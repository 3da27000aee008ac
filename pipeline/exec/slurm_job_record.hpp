#pragma once
// The job that runs a stage on SLURM, recorded in the stage's directory (slurm_job.json) when it
// is submitted: the id, the jobs it waits for, when. What later gsx runs, gsx status and
// gsx cancel ask the scheduler about. The manifest, not this record, says whether the stage is
// done.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace gsx::exec {

inline constexpr const char* kSlurmJobFile = "slurm_job.json";

struct SlurmJobRecord {
  std::string job_id;
  std::vector<std::string> depends_on;
  std::string submitted_at;
};

// std::nullopt when the stage was never submitted, or when the record is unreadable (gsx run and
// gsx cancel first rebuild those from the scheduler: rebuild_unreadable_slurm_jobs).
std::optional<SlurmJobRecord> read_slurm_job(const std::filesystem::path& stage_dir);
void write_slurm_job(const std::filesystem::path& stage_dir, const SlurmJobRecord& record);

// Stages with no manifest whose job record exists but cannot be read (cut short, edited by hand),
// their jobs looked up by the stage directory among the scheduler's live jobs
// (SlurmScheduler::live_jobs_by_directory) and recorded again (the dependencies unknown: an
// adopting gsx run resubmits such a job when its inputs are not done). Returns the job ids
// rebuilt. A record whose stage has no live job is left: the stage is not queued.
class SlurmScheduler;
std::vector<std::string> rebuild_unreadable_slurm_jobs(const std::filesystem::path& stages_dir,
                                                       const SlurmScheduler& scheduler);

// Every recorded job of a workdir's stages that have no manifest yet, by stage key.
std::map<std::string, SlurmJobRecord> unfinished_slurm_jobs(
    const std::filesystem::path& stages_dir);

// The numeric part of a job id ("123" of "123_4"), for the stages table's pid column.
std::int64_t slurm_job_number(const std::string& job_id);

}  // namespace gsx::exec
