#include "superion/transport/cdr.h"

#include <dds/dds.h>
#include <dds/ddsi/ddsi_cdrstream.h>

#include <bit>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "superion/transport/validation.h"
#include "wire.h"

namespace superion::transport {
namespace {

struct SampleDeleter {
  const dds_topic_descriptor_t* desc;
  void operator()(void* sample) const {
    dds_stream_free_sample(sample, desc->m_ops);
    std::free(sample);
  }
};

// Room for the normalizer's overrun (at most one 8-byte member) and a fill that shows it.
constexpr std::size_t kNormalizerGuard = 16;
constexpr std::uint8_t kGuardFill = 0xA5;

bool guard_intact(const std::vector<std::uint8_t>& payload, std::size_t size) {
  for (std::size_t i = size; i < payload.size(); ++i) {
    if (payload[i] != kGuardFill) return false;
  }
  return true;
}

}  // namespace

template <class T>
Result<T> from_cdr(std::span<const std::uint8_t> cdr) {
  using R = Result<T>;
  const dds_topic_descriptor_t* desc = wire::Traits<T>::descriptor();
  if (cdr.size() < 4) return R::error("CDR: " + std::to_string(cdr.size()) + " bytes, no encapsulation header");
  if (cdr.size() > std::uint64_t{kMaxCloudBytes} + 4096) return R::error("CDR: sample too large");
  const unsigned kind = (unsigned{cdr[0]} << 8) | cdr[1];
  std::uint32_t xcdr = 0;
  bool little = false;
  switch (kind) {
    case 0x0000: xcdr = 1; little = false; break;  // CDR_BE
    case 0x0001: xcdr = 1; little = true; break;   // CDR_LE
    case 0x0006: xcdr = 2; little = false; break;  // PLAIN_CDR2 BE
    case 0x0007: xcdr = 2; little = true; break;   // PLAIN_CDR2 LE
    default: return R::error("CDR: unsupported encapsulation 0x" + std::to_string(kind));
  }
  const std::size_t padding = cdr[3] & 0x3U;  // options: padding bytes at the end
  if (cdr.size() - 4 < padding) return R::error("CDR: padding longer than the payload");
  const auto size = static_cast<std::uint32_t>(cdr.size() - 4 - padding);
  // Every wire type starts with a header (8 bytes of stamp at least); an empty payload would also
  // hand the normalizer a null buffer.
  if (size == 0) return R::error(std::string{"CDR: empty payload, not a valid "} + desc->m_typename);
  // The normalizer works in place (byte swapping): on a copy, with a guard area after the payload.
  // Cyclone DDS 0.10.2 accepts an XCDR2 sample whose last 8-byte member (aligned to 4) runs past
  // the end and swaps it in place, up to 7 bytes beyond `size` (found by fuzzing, regression
  // tests/fuzz/regressions/cdr/xcdr2-double-past-end): the guard takes those writes instead of the
  // heap, and such a sample is refused.
  std::vector<std::uint8_t> payload(std::size_t{size} + kNormalizerGuard, kGuardFill);
  std::memcpy(payload.data(), cdr.data() + 4, size);
  const bool swap = little != (std::endian::native == std::endian::little);
  std::uint32_t off = 0;
  const bool normalized = dds_stream_normalize_data(reinterpret_cast<char*>(payload.data()), &off, size, swap,
                                                    xcdr, desc->m_ops) != nullptr;
  if (!normalized) {
    return R::error(std::string{"CDR: not a valid "} + desc->m_typename + " (truncated or malformed)");
  }
  if (off > size || !guard_intact(payload, size)) {
    return R::error(std::string{"CDR: "} + desc->m_typename + " runs past the end of its " + std::to_string(size) +
                    "-byte payload");
  }
  std::unique_ptr<void, SampleDeleter> sample{std::calloc(1, desc->m_size), SampleDeleter{desc}};
  if (!sample) return R::error("CDR: out of memory");
  dds_istream_t is;
  dds_istream_init(&is, size, payload.data(), xcdr);
  dds_stream_read(&is, static_cast<char*>(sample.get()), desc->m_ops);
  dds_istream_fini(&is);
  T message;
  wire::Traits<T>::from_wire(*static_cast<const typename wire::Traits<T>::C*>(sample.get()), message);
  if (Status s = validate(message); !s) return R::error(s.message());
  return message;
}

template <class T>
Result<std::vector<std::uint8_t>> to_cdr(const T& message) {
  using R = Result<std::vector<std::uint8_t>>;
  typename wire::Traits<T>::C sample{};
  wire::Scratch scratch;
  if (Status s = wire::Traits<T>::to_wire(message, sample, scratch); !s) return R::error(s.message());
  dds_ostreamLE_t os;
  dds_ostreamLE_init(&os, 0, 1);
  dds_stream_writeLE(&os, reinterpret_cast<const char*>(&sample), wire::Traits<T>::descriptor()->m_ops);
  const std::uint32_t n = os.x.m_index;
  const std::uint32_t padding = (4 - n % 4) % 4;
  std::vector<std::uint8_t> out(4 + n + padding, 0);
  out[1] = 0x01;  // CDR_LE
  out[3] = static_cast<std::uint8_t>(padding);
  std::memcpy(out.data() + 4, os.x.m_buffer, n);
  dds_ostreamLE_fini(&os);
  return out;
}

#define SUPERION_INSTANTIATE_CDR(T)                                          \
  template Result<T> from_cdr<T>(std::span<const std::uint8_t> cdr);         \
  template Result<std::vector<std::uint8_t>> to_cdr<T>(const T& message);
SUPERION_FOR_EACH_WIRE_TYPE(SUPERION_INSTANTIATE_CDR)
#undef SUPERION_INSTANTIATE_CDR

}  // namespace superion::transport
