#pragma once
// Pinning the engine to CPUs (engine.cpu_affinity).
#include <vector>

#include "superion/common/result.h"

namespace superion::runtime {

// Restricts the calling thread to `cpus` (ids as the kernel numbers them); threads it creates
// afterwards inherit the set, so superion-engine calls it before it starts any. An empty list
// changes nothing. An error names the first id this machine does not have, or the kernel's
// refusal.
Status pin_calling_thread(const std::vector<int>& cpus);

}  // namespace superion::runtime
