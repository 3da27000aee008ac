#include "exec/slurm_job_record.hpp"

#include <spdlog/spdlog.h>

#include <nlohmann/json.hpp>

#include "exec/slurm_scheduler.hpp"
#include "stages/manifest.hpp"
#include "util/atomic_file.hpp"

namespace gsx::exec {

std::optional<SlurmJobRecord> read_slurm_job(const std::filesystem::path& stage_dir) {
  const auto path = stage_dir / kSlurmJobFile;
  if (!std::filesystem::exists(path)) return std::nullopt;
  try {
    const auto document = nlohmann::json::parse(util::read_text_file(path));
    return SlurmJobRecord{document.at("job_id").get<std::string>(),
                          document.at("depends_on").get<std::vector<std::string>>(),
                          document.at("submitted_at").get<std::string>()};
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

void write_slurm_job(const std::filesystem::path& stage_dir, const SlurmJobRecord& record) {
  const nlohmann::json document{{"job_id", record.job_id},
                                {"depends_on", record.depends_on},
                                {"submitted_at", record.submitted_at}};
  util::write_file_atomically(stage_dir / kSlurmJobFile, document.dump(2) + "\n");
}

std::vector<std::string> rebuild_unreadable_slurm_jobs(const std::filesystem::path& stages_dir,
                                                       const SlurmScheduler& scheduler) {
  std::vector<std::filesystem::path> unreadable;
  if (!std::filesystem::is_directory(stages_dir)) return {};
  for (const auto& entry : std::filesystem::directory_iterator(stages_dir)) {
    if (std::filesystem::exists(entry.path() / stages::kManifestFile)) continue;
    if (std::filesystem::exists(entry.path() / kSlurmJobFile) && !read_slurm_job(entry.path())) {
      unreadable.push_back(entry.path());
    }
  }
  if (unreadable.empty()) return {};
  const auto live = scheduler.live_jobs_by_directory();
  std::vector<std::string> rebuilt;
  for (const auto& dir : unreadable) {
    const auto job = live.find(dir.lexically_normal());
    if (job == live.end()) continue;
    write_slurm_job(dir, {job->second, {}, "unknown (record rebuilt from the scheduler)"});
    spdlog::warn("{}: its job record was unreadable; rebuilt from the scheduler (job {})",
                 dir.string(), job->second);
    rebuilt.push_back(job->second);
  }
  return rebuilt;
}

std::map<std::string, SlurmJobRecord> unfinished_slurm_jobs(
    const std::filesystem::path& stages_dir) {
  std::map<std::string, SlurmJobRecord> jobs;
  if (!std::filesystem::is_directory(stages_dir)) return jobs;
  for (const auto& entry : std::filesystem::directory_iterator(stages_dir)) {
    if (std::filesystem::exists(entry.path() / stages::kManifestFile)) continue;
    if (auto record = read_slurm_job(entry.path())) {
      jobs.emplace(entry.path().filename().string(), std::move(*record));
    }
  }
  return jobs;
}

std::int64_t slurm_job_number(const std::string& job_id) {
  try {
    return std::stoll(job_id.substr(0, job_id.find('_')));
  } catch (const std::exception&) {
    return 0;
  }
}

}  // namespace gsx::exec
