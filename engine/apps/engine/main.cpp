// superion-engine: the headless engine of a vehicle. One binary for both roles; a role is which
// pipelines the configuration enables (or --role).
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <pthread.h>
#include <malloc.h>
#include <sched.h>
#include <sys/mman.h>

#include <atomic>
#include <csignal>
#include <cerrno>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <string>

#include "superion/runtime/cpu_affinity.h"
#include "superion/runtime/engine.h"
#include "superion/transport/dds_config.h"
#include "superion/transport/participant.h"

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"superion-engine: perception and control of the AUV and/or the H-ROV over DDS"};
  std::string config_file, role;
  int domain = -1;
  bool verbose = false;
  app.add_option("-c,--config", config_file, "engine configuration (YAML)")->required()->check(CLI::ExistingFile);
  app.add_option("--role", role, "override the roles of the configuration")->check(CLI::IsMember({"auv", "hrov", "both"}));
  app.add_option("-d,--domain", domain, "DDS domain id (default: SUPERION_DOMAIN_ID, else 0)")->check(CLI::Range(0, 232));
  app.add_flag("-v,--verbose", verbose, "debug logging");
  CLI11_PARSE(app, argc, argv);
  if (verbose) spdlog::set_level(spdlog::level::debug);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    auto config = superion::runtime::load_engine_config(config_file);
    if (!role.empty()) {
      config.auv = role == "auv" || role == "both";
      config.hrov = role == "hrov" || role == "both";
    }
    if (domain < 0) domain = superion::transport::default_domain_id();
    if (!config.cpu_affinity.empty()) {
      // Before any thread exists: every thread (DDS's, the pipelines') inherits the set.
      if (const superion::Status s = superion::runtime::pin_calling_thread(config.cpu_affinity); !s) {
        throw std::runtime_error(s.message());
      }
      std::string list;
      for (const int cpu : config.cpu_affinity) list += (list.empty() ? "" : ",") + std::to_string(cpu);
      spdlog::info("pinned to CPU(s) {}", list);
    }
    if (config.lock_memory) {
      // Before any thread and any large allocation: malloc keeps what is freed (no trimming, no
      // blocks mapped and unmapped on their own), and every page stays resident.
      mallopt(M_TRIM_THRESHOLD, 1 << 30);
      mallopt(M_MMAP_MAX, 0);
      if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
        spdlog::warn("engine.lock_memory: mlockall refused ({}); memory is not locked", std::strerror(errno));
      } else {
        spdlog::info("memory locked (mlockall), malloc without trimming");
      }
    }
    if (config.realtime_priority > 0) {
      // Before any thread exists: every thread (DDS's, the pipelines') inherits the policy.
      sched_param sp{};
      sp.sched_priority = config.realtime_priority;
      if (const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp); rc != 0) {
        spdlog::warn("engine.realtime_priority {}: not applied ({}); running at normal priority", config.realtime_priority,
                     std::strerror(rc));
      } else {
        spdlog::info("SCHED_FIFO priority {}", config.realtime_priority);
      }
    }
    spdlog::info("DDS domain {}: {}", domain, superion::transport::effective_dds_config().describe());
    superion::transport::Participant participant(domain, config.name);
    superion::runtime::Engine engine(config, participant);
    engine.run(g_stop);
  } catch (const std::exception& e) {
    std::cerr << "superion-engine: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
