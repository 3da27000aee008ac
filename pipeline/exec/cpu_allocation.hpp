#pragma once
// How many cores this process may use: the CPUs of its affinity mask (taskset, cgroups, a batch
// system's binding), and within a SLURM allocation no more than SLURM_CPUS_PER_TASK. Not the
// machine's core count (std::thread::hardware_concurrency), which ignores both.
namespace gsx::exec {

int available_cpus();

}  // namespace gsx::exec
