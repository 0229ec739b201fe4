#include "superion/record/recorder.h"

#include <pthread.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <deque>
#include <mutex>
#include <optional>
#include <regex>
#include <set>
#include <thread>

#include "superion/bag/names.h"
#include "superion/record/bounded_queue.h"
#include "superion/transport/discovery.h"
#include "superion/transport/participant.h"
#include "superion/transport/raw.h"

namespace superion::record {
namespace {

using Clock = std::chrono::steady_clock;

bag::TopicQos bag_qos(const transport::Qos& q) {
  return {q.reliability == transport::Qos::Reliability::reliable,
          q.durability == transport::Qos::Durability::transient_local,
          q.history == transport::Qos::History::keep_all, q.depth};
}

// The reader's QoS for a writer's offer: the same reliability and durability; a reliable reader
// keeps every sample until it is taken (a keep-last cache would overwrite silently when the
// recorder falls behind); a best-effort one keeps the last max(depth, writer's depth).
transport::Qos reader_qos(const transport::Qos& offered, std::int32_t depth) {
  transport::Qos qos = offered;
  if (offered.reliability == transport::Qos::Reliability::reliable) {
    qos.history = transport::Qos::History::keep_all;
  } else {
    qos.history = transport::Qos::History::keep_last;
    qos.depth = std::max(depth, offered.depth);
  }
  return qos;
}

}  // namespace

struct Recorder::Impl {
  // One per recorded topic. Counters are written by one thread and read by the other.
  struct Subscription {
    std::unique_ptr<transport::RawReader> reader;
    std::string ros_topic;
    std::string dds_topic;
    std::string dds_type;
    std::atomic<std::uint64_t> stored{0};        // writer thread
    std::atomic<std::uint64_t> stored_bytes{0};  // writer thread
    std::atomic<std::uint64_t> dropped{0};       // taking thread
    std::atomic<std::uint64_t> lost{0};          // taking thread
  };
  // What goes through the queue: a topic to add to the bag (before its first message), or a
  // sample of a subscription.
  struct Item {
    Subscription* subscription = nullptr;
    std::optional<bag::TopicInfo> new_topic;
    transport::RawSample sample;
  };

  transport::Participant& participant;
  RecorderOptions options;
  std::unique_ptr<bag::BagWriter> writer;  // used by the writer thread only while run() runs
  transport::Discovery discovery;
  transport::WaitSet waitset;
  std::regex pattern;
  std::vector<std::unique_ptr<Subscription>> subscriptions;
  std::map<std::string, std::string> skipped;  // DDS topic -> reason
  BoundedQueue<Item> queue;
  std::atomic<std::uint64_t> bag_bytes{0};
  std::atomic<bool> writer_failed{false};
  std::mutex writer_error_mutex;
  Status writer_error = Status::ok();
  Clock::time_point start = Clock::now();
  RecorderStats totals;

  Impl(transport::Participant& p, const RecorderOptions& o, std::unique_ptr<bag::BagWriter> w)
      : participant(p), options(o), writer(std::move(w)), discovery(p), waitset(p), pattern(o.pattern),
        queue(o.queue_max_messages, o.queue_max_bytes) {}

  bool wanted(const std::string& topic) const {
    if (!options.topics.empty()) {
      return std::find(options.topics.begin(), options.topics.end(), topic) != options.topics.end();
    }
    return std::regex_search(topic, pattern);
  }

  // Subscribes to every wanted topic that a writer offers and that is not subscribed yet; the
  // topic reaches the bag through the queue, ahead of its samples.
  Status discover() {
    std::set<std::string> have;
    for (const auto& s : subscriptions) have.insert(s->dds_topic);
    for (const auto& e : discovery.snapshot().endpoints) {
      if (e.kind != transport::EndpointInfo::Kind::writer || have.count(e.topic_name) != 0 ||
          skipped.count(e.topic_name) != 0 || !wanted(e.topic_name)) {
        continue;
      }
      const auto ros_topic = bag::ros_topic_from_dds(e.topic_name);
      const auto ros_type = bag::ros_type_from_dds(e.type_name);
      if (!ros_topic || !ros_type) {
        skipped[e.topic_name] = "type '" + e.type_name + "' or topic name is not in ROS 2 form";
        spdlog::warn("record: skipping {}: {}", e.topic_name, skipped[e.topic_name]);
        continue;
      }
      const transport::Qos qos = reader_qos(e.qos, options.reader_depth);
      auto sub = std::make_unique<Subscription>();
      sub->reader = std::make_unique<transport::RawReader>(participant, e.topic_name, e.type_name, qos);
      sub->ros_topic = *ros_topic;
      sub->dds_topic = e.topic_name;
      sub->dds_type = e.type_name;
      Item add;
      add.new_topic = bag::TopicInfo{*ros_topic, *ros_type, "cdr", bag_qos(e.qos)};
      if (!queue.push(add, 0)) return Status::error("record: the queue refused topic " + *ros_topic);
      waitset.attach(*sub->reader);
      spdlog::info("record: {} ({}), {}", e.topic_name, e.type_name,
                   qos.reliability == transport::Qos::Reliability::reliable ? "reliable, keep all" : "best effort");
      have.insert(e.topic_name);
      subscriptions.push_back(std::move(sub));
    }
    return Status::ok();
  }

  // Moves every available sample into the queue; returns how many it took.
  std::size_t take_all() {
    std::size_t taken = 0;
    std::vector<transport::RawSample> batch;
    for (auto& sub : subscriptions) {
      batch.clear();
      taken += sub->reader->take_raw(batch, 1024);
      for (auto& raw : batch) {
        Item item;
        item.subscription = sub.get();
        const std::size_t size = raw.cdr.size();
        item.sample = std::move(raw);
        if (!queue.push(item, size)) {
          const std::uint64_t n = ++sub->dropped;
          // The first ten, then one in a thousand: a long overload must not flood the log.
          if (n <= 10 || n % 1000 == 0) {
            spdlog::warn("record: queue full ({} MB waiting): dropped sample #{} of {}", queue.bytes() >> 20, n,
                         sub->dds_topic);
          }
        }
      }
      sub->lost = sub->reader->lost_count();
    }
    return taken;
  }

  // The writer thread: empties the queue into the bag until the queue is closed and empty.
  void write_loop() {
    pthread_setname_np(pthread_self(), "rec-writer");
    std::vector<Item> batch;
    bag::BagMessage m;
    auto fail = [&](Status s) {
      {
        const std::lock_guard lock(writer_error_mutex);
        writer_error = std::move(s);
      }
      writer_failed = true;
      queue.close();  // the taking thread sees writer_failed and stops
    };
    for (;;) {
      batch.clear();
      const bool more = queue.pop_all(batch, std::chrono::milliseconds(100));
      for (auto& item : batch) {
        if (item.new_topic) {
          if (Status s = writer->add_topic(*item.new_topic); !s) return fail(s);
          continue;
        }
        m.topic = item.subscription->ros_topic;
        m.receive_timestamp_ns = item.sample.info.receive_timestamp_ns;
        m.source_timestamp_ns = item.sample.info.source_timestamp_ns;
        m.data = std::move(item.sample.cdr);  // the buffer taken from DDS, not a copy
        if (Status s = writer->write(m); !s) return fail(s);
        ++item.subscription->stored;
        item.subscription->stored_bytes += m.data.size();
      }
      if (Status s = writer->commit_if_due(); !s) return fail(s);
      bag_bytes = writer->bytes_written();
      if (!more) return;
    }
  }

  void update_totals() {
    totals.elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
    totals.messages = totals.bytes = totals.lost = totals.dropped = 0;
    totals.topics.clear();
    for (const auto& s : subscriptions) {
      TopicStats t{s->dds_topic, s->dds_type, s->stored.load(), s->stored_bytes.load(), s->lost.load(),
                   s->dropped.load()};
      totals.messages += t.messages;
      totals.bytes += t.bytes;
      totals.lost += t.lost;
      totals.dropped += t.dropped;
      totals.topics.push_back(std::move(t));
    }
    totals.bag_bytes = bag_bytes.load();
    totals.queue_bytes = queue.bytes();
    totals.queue_peak_bytes = queue.peak_bytes();
    totals.skipped.clear();
    for (const auto& [t, why] : skipped) totals.skipped.push_back(t + ": " + why);
  }
};

Recorder::Recorder(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Recorder::~Recorder() = default;

Result<std::unique_ptr<Recorder>> Recorder::create(transport::Participant& participant,
                                                   const std::filesystem::path& bag_folder,
                                                   const RecorderOptions& options) {
  using R = Result<std::unique_ptr<Recorder>>;
  try {
    std::regex check(options.pattern);
  } catch (const std::regex_error& e) {
    return R::error("pattern '" + options.pattern + "': " + e.what());
  }
  if (options.queue_max_bytes == 0 || options.queue_max_messages == 0) {
    return R::error("queue_max_bytes and queue_max_messages must be positive");
  }
  auto writer = bag::BagWriter::create(bag_folder, options.bag);
  if (!writer) return writer.status();
  return std::unique_ptr<Recorder>{new Recorder(std::make_unique<Impl>(participant, options, std::move(writer).value()))};
}

Status Recorder::run(const std::atomic<bool>& stop, const std::function<void(const RecorderStats&)>& progress) {
  auto& im = *impl_;
  im.start = Clock::now();
  std::thread writer_thread([&im] { im.write_loop(); });
  auto next_discovery = im.start;
  auto next_progress = im.start + std::chrono::seconds(1);
  const auto end = im.options.duration_s > 0
                       ? im.start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(im.options.duration_s))
                       : Clock::time_point::max();
  Status result = Status::ok();
  while (!stop.load() && Clock::now() < end && !im.writer_failed.load()) {
    if (Clock::now() >= next_discovery) {
      if (result = im.discover(); !result) break;
      next_discovery = Clock::now() + im.options.discovery_period;
    }
    im.waitset.wait(std::chrono::milliseconds(100));
    im.take_all();
    if (progress && Clock::now() >= next_progress) {
      next_progress += std::chrono::seconds(1);
      im.update_totals();
      progress(im.totals);
    }
  }
  // What arrived while stopping, then let the writer thread store everything queued.
  while (!im.writer_failed.load() && im.take_all() > 0) {
  }
  im.queue.close();
  writer_thread.join();
  im.update_totals();
  if (im.writer_failed.load()) {
    const std::lock_guard lock(im.writer_error_mutex);
    result = im.writer_error;
  }
  Status closed = im.writer->close();
  im.bag_bytes = im.writer->bytes_written();
  im.totals.bag_bytes = im.bag_bytes.load();
  return result ? closed : result;
}

RecorderStats Recorder::stats() const {
  impl_->update_totals();
  return impl_->totals;
}

}  // namespace superion::record
