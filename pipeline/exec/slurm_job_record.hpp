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

// std::nullopt when the stage was never submitted (or the record is unreadable: then the stage is
// treated as never submitted, which costs at most a second job that the stage's lock turns away).
std::optional<SlurmJobRecord> read_slurm_job(const std::filesystem::path& stage_dir);
void write_slurm_job(const std::filesystem::path& stage_dir, const SlurmJobRecord& record);

// Every recorded job of a workdir's stages that have no manifest yet, by stage key.
std::map<std::string, SlurmJobRecord> unfinished_slurm_jobs(
    const std::filesystem::path& stages_dir);

// The numeric part of a job id ("123" of "123_4"), for the stages table's pid column.
std::int64_t slurm_job_number(const std::string& job_id);

}  // namespace gsx::exec
