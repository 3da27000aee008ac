#pragma once
// The slurm executor: each stage that is not done becomes one batch job running
// `gsx worker --stage DIR`, submitted with --dependency=afterok on the jobs of the stages it
// reads, so the whole DAG is queued at once and no head process is needed (docs/cluster.md). Job
// ids are recorded in the stage directories (exec/slurm_job_record.hpp). A later gsx run adopts
// the jobs still pending or running, never submitting a stage twice, and resubmits what ended
// without a manifest (failed, cancelled, timed out, forgotten by the scheduler): the manifests,
// not the scheduler's memory, say what is done.
#include <map>
#include <string>
#include <vector>

#include "exec/executor.hpp"
#include "exec/slurm_job_record.hpp"
#include "exec/slurm_scheduler.hpp"

namespace gsx::exec {

class SlurmExecutor final : public Executor {
 public:
  // `worker_command` gets "--stage <dir>" appended for each stage.
  SlurmExecutor(experiment::SlurmSettings settings, std::vector<std::string> worker_command);
  void launch(Orchestrator& run) override;
  std::vector<StageEnd> collect(Orchestrator& run) override;
  // Stops following; the jobs go on (gsx cancel stops them).
  void stop(bool force) override;
  std::size_t active() const override { return jobs_.size() + deferred_.size(); }
  std::chrono::milliseconds poll_interval() const override { return std::chrono::seconds(2); }

 private:
  void adopt(Orchestrator& run);
  void submit(Orchestrator& run, std::size_t index);
  void cancel_queued_dependants(Orchestrator& run, std::size_t index);
  StageEnd ended(Orchestrator& run, std::size_t index, const std::string& job_id,
                 const std::string& listed_state) const;

  experiment::SlurmSettings settings_;
  std::vector<std::string> worker_command_;
  SlurmScheduler scheduler_;
  std::map<std::size_t, SlurmJobRecord> jobs_;  // by stage index: its job, pending or running
  std::vector<StageEnd> deferred_;              // reported by the next collect
  bool adopted_ = false;
  bool detached_ = false;
};

}  // namespace gsx::exec
