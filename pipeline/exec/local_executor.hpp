#pragma once
// The local executor: every ready stage as a worker child process, as many at once as fit in
// `jobs` cores (a stage takes the threads it declares, at most `jobs`). Stopping sends SIGTERM
// (the worker checkpoints and exits), forcing sends SIGKILL.
#include <string>
#include <vector>

#include "exec/executor.hpp"

namespace gsx::exec {

class LocalExecutor final : public Executor {
 public:
  // `worker_command` gets "--stage <dir>" appended for each stage.
  LocalExecutor(int jobs, std::vector<std::string> worker_command);
  void launch(Orchestrator& run) override;
  std::vector<StageEnd> collect(Orchestrator& run) override;
  void stop(bool force) override;
  std::size_t active() const override { return running_.size(); }
  std::chrono::milliseconds poll_interval() const override { return std::chrono::milliseconds(20); }

 private:
  struct Child {
    std::size_t index;
    pid_t pid;
    int threads;
  };
  int jobs_;
  int free_threads_;
  std::vector<std::string> worker_command_;
  std::vector<Child> running_;
};

}  // namespace gsx::exec
