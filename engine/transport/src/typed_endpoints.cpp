// Reader<T> and Writer<T>, instantiated here for every wire type so that no other translation
// unit needs a generated type or dds/dds.h.
#include <dds/dds.h>

#include <chrono>
#include <cstring>

#include "superion/transport/errors.h"
#include "superion/transport/reader.h"
#include "superion/transport/stamps.h"
#include "superion/transport/type_names.h"
#include "superion/transport/validation.h"
#include "superion/transport/writer.h"
#include "topic.h"
#include "wire.h"

namespace superion::transport {
namespace {

constexpr std::size_t kMaxLoan = 64;

}  // namespace

template <class T>
Writer<T>::Writer(Participant& participant, const std::string& topic_name, const Qos& qos)
    : WriterBase(participant, topic_name, create_typed_topic(participant, topic_name, wire::Traits<T>::descriptor()),
                 qos) {}

template <class T>
Status Writer<T>::write(const T& message) {
  return write(message, now_ns());
}

template <class T>
Status Writer<T>::write(const T& message, std::int64_t source_timestamp_ns) {
  typename wire::Traits<T>::C sample{};
  wire::Scratch scratch;
  if (Status s = wire::Traits<T>::to_wire(message, sample, scratch); !s) {
    return Status::error(topic_name() + ": not written: " + s.message());
  }
  const dds_return_t rc = dds_write_ts(writer_, &sample, source_timestamp_ns);
  if (rc < 0) return Status::error(topic_name() + ": write failed: " + retcode_text(rc));
  return Status::ok();
}

template <class T>
Reader<T>::Reader(Participant& participant, const std::string& topic_name, const Qos& qos)
    : ReaderBase(participant, topic_name, create_typed_topic(participant, topic_name, wire::Traits<T>::descriptor()),
                 qos) {}

template <class T>
Reader<T>::~Reader() {
  if (newest_buffer_ != nullptr) {
    dds_sample_free(newest_buffer_, wire::Traits<T>::descriptor(), DDS_FREE_ALL);
  }
}

template <class T>
bool Reader<T>::take_newest(Sample<T>& into, std::size_t* dropped) {
  using C = typename wire::Traits<T>::C;
  if (newest_buffer_ == nullptr) {
    newest_buffer_ = dds_alloc(sizeof(C));
    if (newest_buffer_ == nullptr) return false;
    std::memset(newest_buffer_, 0, sizeof(C));  // empty sequences and strings
  }
  void* buffers[1] = {newest_buffer_};
  dds_sample_info_t info{};
  bool have = false;
  std::size_t taken = 0;
  SampleInfo newest{};
  // One at a time into the same buffer: Cyclone reuses a sequence's buffer when it is large
  // enough, so a steady stream allocates nothing; each take overwrites the older one.
  for (std::size_t i = 0; i < 1024; ++i) {  // bounded: the reader's history is a few samples
    const dds_return_t n = dds_take(reader_, buffers, &info, 1, 1);
    if (n <= 0) break;
    if (!info.valid_data) continue;
    ++taken;
    have = true;
    newest = {info.source_timestamp, now_ns(), info.publication_handle};
  }
  if (dropped != nullptr) *dropped = taken > 0 ? taken - 1 : 0;
  if (!have) return false;
  wire::Traits<T>::from_wire(*static_cast<const C*>(newest_buffer_), into.data);
  if (Status s = validate(into.data); !s) {
    reject(s.message());
    return false;
  }
  into.info = newest;
  return true;
}

template <class T>
std::size_t Reader<T>::take(std::vector<Sample<T>>& out, std::size_t max) {
  std::size_t appended = 0;
  void* samples[kMaxLoan];
  dds_sample_info_t infos[kMaxLoan];
  while (appended < max) {
    const std::size_t want = std::min(kMaxLoan, max - appended);
    samples[0] = nullptr;  // ask Cyclone for a loan
    const dds_return_t n = dds_take(reader_, samples, infos, want, static_cast<uint32_t>(want));
    if (n <= 0) break;
    const std::int64_t received = now_ns();
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;  // a dispose/unregister notification, no payload
      Sample<T> sample;
      wire::Traits<T>::from_wire(*static_cast<const typename wire::Traits<T>::C*>(samples[i]),
                                 sample.data);
      if (Status s = validate(sample.data); !s) {
        reject(s.message());
        continue;
      }
      sample.info = {infos[i].source_timestamp, received, infos[i].publication_handle};
      out.push_back(std::move(sample));
      ++appended;
    }
    dds_return_loan(reader_, samples, n);
    if (static_cast<std::size_t>(n) < want) break;
  }
  return appended;
}

template <class T>
std::string_view type_name() {
  return wire::Traits<T>::descriptor()->m_typename;
}

#define SUPERION_INSTANTIATE(T) \
  template class Writer<T>;     \
  template class Reader<T>;     \
  template std::string_view type_name<T>();
SUPERION_FOR_EACH_WIRE_TYPE(SUPERION_INSTANTIATE)
#undef SUPERION_INSTANTIATE

}  // namespace superion::transport
