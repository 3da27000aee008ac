#pragma once
// What differs between executors: how stages are launched, watched and stopped. The orchestrator
// (exec/orchestrator.hpp) keeps the graph, the workdir and the store; an executor only moves the
// stages it launches from pending to running and reports how they ended, the way Taskflow keeps a
// task graph apart from the executors that run it.
//   local: each stage a child process (`gsx worker --stage DIR`) within a budget of cores;
//   slurm: each stage a batch job running the same command, with afterok dependencies.
#include <vector>

#include "exec/orchestrator.hpp"

namespace gsx::exec {

class Executor {
 public:
  virtual ~Executor() = default;
  // Starts (or submits) what it can of the launchable stages.
  virtual void launch(Orchestrator& run) = 0;
  // The launched stages that ended since the last call.
  virtual std::vector<StageEnd> collect(Orchestrator& run) = 0;
  // Asked once when the run is interrupted; `force` on a second interrupt or after the grace time.
  virtual void stop(bool force) = 0;
  // Stages launched and not yet collected, which the run has to wait for.
  virtual std::size_t active() const = 0;
  // Between two passes of launch and collect.
  virtual std::chrono::milliseconds poll_interval() const = 0;
};

}  // namespace gsx::exec
