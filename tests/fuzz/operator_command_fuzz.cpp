// Operator commands and their acks off the wire: CDR -> OperatorCommand / CommandAck
// (from_cdr, which runs validate()), the path of every command an engine takes. Input: the CDR;
// an odd last byte picks CommandAck. Properties: a decoded command passes validate() again, names
// a known kind and an issuer, a select_roi has a finite positive ROI; re-encoding is stable.
#include <cmath>

#include "fuzz_support.h"
#include "superion/transport/cdr.h"
#include "superion/transport/validation.h"

using namespace superion;

namespace {
template <class T>
const T* round_trip(std::span<const std::uint8_t> cdr, T& storage) {
  auto decoded = transport::from_cdr<T>(cdr);
  if (!decoded) return nullptr;
  storage = decoded.value();
  fuzz::require(transport::validate(storage).is_ok(), "from_cdr hands out only valid samples");
  auto encoded = transport::to_cdr(storage);
  fuzz::require(encoded.is_ok(), "to_cdr takes what from_cdr gave");
  auto again = transport::from_cdr<T>(encoded.value());
  fuzz::require(again.is_ok(), "from_cdr takes what to_cdr gave");
  auto encoded_again = transport::to_cdr(again.value());
  fuzz::require(encoded_again.is_ok() && encoded_again.value() == encoded.value(), "re-encoding is stable");
  return &storage;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const auto cdr = fuzz::bytes(data, size - 1);
  if ((data[size - 1] & 1U) != 0) {
    msg::CommandAck ack;
    round_trip(cdr, ack);
    return 0;
  }
  msg::OperatorCommand c;
  if (round_trip(cdr, c) == nullptr) return 0;
  fuzz::require(static_cast<int>(c.kind) <= static_cast<int>(msg::CommandKind::reject_grasp), "known kind");
  fuzz::require(!c.issuer.empty(), "an issuer");
  if (c.kind == msg::CommandKind::select_roi) {
    fuzz::require(std::isfinite(c.roi.width) && std::isfinite(c.roi.height) && c.roi.width > 0 && c.roi.height > 0,
                  "a finite ROI of positive size");
  }
  if (c.kind == msg::CommandKind::select_model) fuzz::require(!c.model_id.empty(), "a model id");
  return 0;
}
