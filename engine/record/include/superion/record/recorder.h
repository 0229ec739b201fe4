#pragma once
// Records what crosses the bus into a bag: discovers the topics on the domain, subscribes to each
// with QoS matching its writers, and stores every sample's serialized CDR as received.
//
// Two threads: the one that calls run() waits on the readers and takes samples (moving each
// sample's buffer, never copying it) into a bounded queue; a writer thread of its own empties the
// queue into the bag (SQLite inserts in transactions of at most max_transaction_age). So a slow
// disk, a WAL checkpoint or zstd never stall the DDS side; a full queue drops the sample and
// counts it (TopicStats::dropped), it never blocks and never loses silently.
#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "superion/bag/bag_writer.h"
#include "superion/common/result.h"

namespace superion::transport {
class Participant;
}

namespace superion::record {

struct RecorderOptions {
  std::vector<std::string> topics;          // DDS topic names to record; empty: all that match pattern
  std::string pattern = "^rt/superion/";    // ECMAScript regex on DDS topic names
  bag::BagWriterOptions bag;
  // Readers of reliable topics keep all samples (KEEP_ALL: none is overwritten before it is
  // taken); best-effort readers keep the last max(reader_depth, writer's depth).
  std::int32_t reader_depth = 512;
  std::size_t queue_max_bytes = std::size_t{1} << 30;  // between taking and writing (1 GiB: ~8 s of the benchmark load)
  std::size_t queue_max_messages = 200000;
  std::chrono::milliseconds discovery_period{250};
  double duration_s = 0;                    // stop after this long (0: until stopped)
};

struct TopicStats {
  std::string dds_topic;
  std::string dds_type;
  std::uint64_t messages = 0;
  std::uint64_t bytes = 0;
  std::uint64_t lost = 0;     // samples DDS reported lost before they reached the recorder
  std::uint64_t dropped = 0;  // taken but refused by the full queue (never stored)
};

struct RecorderStats {
  double elapsed_s = 0;
  std::uint64_t messages = 0;
  std::uint64_t bytes = 0;
  std::uint64_t lost = 0;
  std::uint64_t dropped = 0;
  std::uint64_t bag_bytes = 0;  // as stored (after compression)
  std::uint64_t queue_bytes = 0;       // waiting for the writer thread now
  std::uint64_t queue_peak_bytes = 0;  // the most that ever waited
  std::vector<TopicStats> topics;
  std::vector<std::string> skipped;  // topics seen but not recorded, with the reason
};

class Recorder {
 public:
  static Result<std::unique_ptr<Recorder>> create(transport::Participant& participant,
                                                  const std::filesystem::path& bag_folder,
                                                  const RecorderOptions& options);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Records until stop becomes true or the duration passes; progress is called about once a
  // second. Closes the bag before it returns.
  Status run(const std::atomic<bool>& stop, const std::function<void(const RecorderStats&)>& progress = {});
  [[nodiscard]] RecorderStats stats() const;

 private:
  struct Impl;
  explicit Recorder(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace superion::record
