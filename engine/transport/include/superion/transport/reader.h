#pragma once
#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "superion/transport/messages.h"
#include "superion/transport/qos.h"

namespace superion::transport {

class Participant;

struct SampleInfo {
  std::int64_t source_timestamp_ns = 0;   // writer's clock, ns since the epoch
  std::int64_t receive_timestamp_ns = 0;  // this process's system clock when taken
  std::uint64_t publication_handle = 0;   // which writer sent it
};

template <class T>
struct Sample {
  T data;
  SampleInfo info;
};

// A sample as it crossed the wire: its serialized CDR (with the 4-byte encapsulation header),
// exactly as received, not deserialized.
struct RawSample {
  std::vector<std::uint8_t> cdr;
  SampleInfo info;
};

// Untyped part of a reader: its DDS entities, waiting, match status and rejection count.
class ReaderBase {
 public:
  ReaderBase(const ReaderBase&) = delete;
  ReaderBase& operator=(const ReaderBase&) = delete;
  virtual ~ReaderBase();

  // Blocks on a waitset until a sample is available or the timeout passes; no polling.
  bool wait(std::chrono::nanoseconds timeout) const;
  [[nodiscard]] std::size_t matched_writers() const;
  bool wait_for_writers(std::size_t n, std::chrono::milliseconds timeout) const;

  // Samples that arrived but failed validation (wrong sizes, unknown encoding, bad enum, ...).
  // Each is logged (rate-limited) and dropped; the reader goes on.
  [[nodiscard]] std::uint64_t rejected_count() const { return rejected_.load(); }
  [[nodiscard]] std::string last_rejection() const;
  // Samples DDS reported lost before they reached this reader (best-effort gaps, etc.).
  [[nodiscard]] std::uint64_t lost_count() const;

  // Appends up to max samples in serialized form (no validation: nothing is decoded).
  std::size_t take_raw(std::vector<RawSample>& out, std::size_t max = 32);

  [[nodiscard]] const std::string& topic_name() const { return topic_name_; }
  [[nodiscard]] std::int32_t native_handle() const { return reader_; }

 protected:
  // Takes ownership of topic (a topic entity created for topic_name).
  ReaderBase(Participant& participant, const std::string& topic_name, std::int32_t topic, const Qos& qos);
  void reject(const std::string& why);
  std::int32_t reader_ = 0;

 private:
  std::string topic_name_;
  std::int32_t topic_ = 0;
  std::int32_t waitset_ = 0;
  std::atomic<std::uint64_t> rejected_{0};
  mutable std::mutex mutex_;
  std::string last_rejection_;
};

// A reader of message type T. Samples are taken on loan from Cyclone, converted, validated
// (validate(const T&) in validation.h) and returned to the loan at once.
template <class T>
class Reader : public ReaderBase {
 public:
  Reader(Participant& participant, const std::string& topic_name, const Qos& qos);
  ~Reader() override;
  // Appends up to max valid samples to out and returns how many it appended. Invalid samples
  // are counted in rejected_count() and skipped.
  std::size_t take(std::vector<Sample<T>>& out, std::size_t max = 32);
  // For a stream of which only the newest sample matters (a camera): takes every sample available
  // and converts only the newest into `into`. Nothing is allocated in the steady state: Cyclone
  // deserializes into a buffer this reader keeps, and `into` keeps its storage (the same `into`
  // each call). False when nothing came, or the newest failed validation (counted in
  // rejected_count()). `dropped` (optional) gets how many older samples were taken unconverted.
  bool take_newest(Sample<T>& into, std::size_t* dropped = nullptr);

 private:
  void* newest_buffer_ = nullptr;  // the wire type's C sample, kept for take_newest
};

// Waits on several readers at once, and can be woken from another thread (shutdown).
class WaitSet {
 public:
  explicit WaitSet(Participant& participant);
  ~WaitSet();
  WaitSet(const WaitSet&) = delete;
  WaitSet& operator=(const WaitSet&) = delete;

  void attach(const ReaderBase& reader);
  void wake();
  // true when a reader has data or wake() was called since the last wait; false on timeout.
  bool wait(std::chrono::nanoseconds timeout);

 private:
  std::int32_t waitset_ = 0;
  std::int32_t guard_ = 0;
  std::vector<std::int32_t> conditions_;
};

}  // namespace superion::transport
