// superion-record: record the superion topics of a domain into a rosbag2-compatible bag.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <iostream>

#include "superion/record/recorder.h"
#include "superion/transport/dds_config.h"
#include "superion/transport/participant.h"

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"superion-record: record DDS topics into a bag (rosbag2 sqlite3 layout)"};
  std::string output;
  int domain = -1;
  double max_file_mb = 0, max_file_s = 0;
  superion::record::RecorderOptions options;
  app.add_option("-o,--output", output, "bag folder to create")->required();
  app.add_option("-d,--domain", domain, "DDS domain id (default: SUPERION_DOMAIN_ID, else 0)")->check(CLI::Range(0, 232));
  app.add_option("-t,--topics", options.topics, "DDS topic names to record (default: every topic matching --pattern)");
  app.add_option("-e,--pattern", options.pattern, "regex on DDS topic names")->capture_default_str();
  app.add_option("--duration", options.duration_s, "stop after this many seconds (0: until Ctrl-C)");
  app.add_option("--max-file-size", max_file_mb, "split into a new .db3 file past this many MB (0: never)");
  app.add_option("--max-file-duration", max_file_s, "split past this many seconds (0: never)");
  app.add_flag("--compress", options.bag.compress, "compress each message with zstd");
  double queue_mb = static_cast<double>(options.queue_max_bytes) / 1e6;
  app.add_option("--queue-size", queue_mb, "MB of samples that may wait for the disk; past it samples are dropped (and counted)")
      ->check(CLI::Range(1.0, 1e6))
      ->capture_default_str();
  int niceness = 0;
  app.add_option("--nice", niceness,
                 "scheduling niceness of the recorder's threads, DDS ones included (negative: ahead of other work; "
                 "needs CAP_SYS_NICE)")
      ->check(CLI::Range(-20, 19));
  bool quiet = false;
  app.add_flag("-q,--quiet", quiet, "no progress line");
  CLI11_PARSE(app, argc, argv);
  options.bag.max_file_bytes = static_cast<std::uint64_t>(max_file_mb * 1e6);
  options.queue_max_bytes = static_cast<std::size_t>(queue_mb * 1e6);
  options.bag.max_file_duration_ns = static_cast<std::int64_t>(max_file_s * 1e9);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  // Before the participant: Cyclone's receive threads, created with it, inherit the niceness.
  if (niceness != 0 && setpriority(PRIO_PROCESS, 0, niceness) != 0) {
    std::cerr << "superion-record: cannot set niceness " << niceness << ": " << std::strerror(errno) << " (going on)\n";
  }
  try {
    if (domain < 0) domain = superion::transport::default_domain_id();
    superion::transport::Participant participant(domain, "superion-record");
    auto recorder = superion::record::Recorder::create(participant, output, options);
    if (!recorder) {
      std::cerr << "superion-record: " << recorder.error() << "\n";
      return 1;
    }
    const bool tty = isatty(STDERR_FILENO) != 0 && !quiet;
    std::cout << "recording domain " << domain << " into " << output << " ("
              << superion::transport::effective_dds_config().describe() << ")" << std::endl;
    double last_bytes = 0, last_t = 0;
    const superion::Status s = recorder.value()->run(g_stop, [&](const superion::record::RecorderStats& st) {
      if (!tty) return;
      const double rate = (static_cast<double>(st.bytes) - last_bytes) / 1e6 / std::max(1e-3, st.elapsed_s - last_t);
      last_bytes = static_cast<double>(st.bytes);
      last_t = st.elapsed_s;
      std::cerr << fmt::format("\r{:7.1f} s  {} topics  {} msgs  {:.1f} MB  {:.1f} MB/s  queue {:.0f} MB  lost {}  dropped {}   ",
                               st.elapsed_s, st.topics.size(), st.messages, static_cast<double>(st.bytes) / 1e6, rate,
                               static_cast<double>(st.queue_bytes) / 1e6, st.lost, st.dropped)
                << std::flush;
    });
    if (tty) std::cerr << "\n";
    const auto st = recorder.value()->stats();
    std::cout << fmt::format("recorded {} messages, {:.1f} MB in {:.1f} s, lost {}, dropped {}, queue peak {:.1f} MB\n",
                             st.messages, static_cast<double>(st.bytes) / 1e6, st.elapsed_s, st.lost, st.dropped,
                             static_cast<double>(st.queue_peak_bytes) / 1e6);
    for (const auto& t : st.topics) {
      std::cout << fmt::format("  {:<44} {:>7} msgs {:>10.1f} MB  lost {}  dropped {}\n", t.dds_topic, t.messages,
                               static_cast<double>(t.bytes) / 1e6, t.lost, t.dropped);
    }
    for (const auto& k : st.skipped) std::cout << "  skipped " << k << "\n";
    if (!s) {
      std::cerr << "superion-record: " << s.message() << "\n";
      return 1;
    }
  } catch (const std::exception& e) {
    std::cerr << "superion-record: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
