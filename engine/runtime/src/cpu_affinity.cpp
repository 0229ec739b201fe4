#include "superion/runtime/cpu_affinity.h"

#include <sched.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

namespace superion::runtime {

Status pin_calling_thread(const std::vector<int>& cpus) {
  if (cpus.empty()) return Status::ok();
  const long configured = sysconf(_SC_NPROCESSORS_CONF);
  cpu_set_t set;
  CPU_ZERO(&set);
  for (const int cpu : cpus) {
    if (cpu < 0 || cpu >= CPU_SETSIZE || (configured > 0 && cpu >= configured)) {
      return Status::error("engine.cpu_affinity: CPU " + std::to_string(cpu) + " is not on this machine (CPUs 0.." +
                           std::to_string(configured - 1) + ")");
    }
    CPU_SET(cpu, &set);
  }
  if (sched_setaffinity(0, sizeof set, &set) != 0) {  // 0: the calling thread
    return Status::error(std::string{"engine.cpu_affinity: the kernel refused it ("} + std::strerror(errno) + ")");
  }
  return Status::ok();
}

}  // namespace superion::runtime
