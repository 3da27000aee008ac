#include "exec/cpu_allocation.hpp"

#include <sched.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <thread>

namespace gsx::exec {

int available_cpus() {
  int cpus = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  cpu_set_t mask;
  CPU_ZERO(&mask);
  if (::sched_getaffinity(0, sizeof mask, &mask) == 0) cpus = std::max(1, CPU_COUNT(&mask));
  if (const char* slurm = std::getenv("SLURM_CPUS_PER_TASK")) {
    try {
      const int allocated = std::stoi(slurm);
      if (allocated > 0) cpus = std::min(cpus, allocated);
    } catch (const std::exception&) {
      // Not a number: the affinity mask stands.
    }
  }
  return cpus;
}

}  // namespace gsx::exec
