// CDR -> message (engine/transport cdr.h from_cdr) for every wire type. Input: the serialized
// sample (encapsulation header included) then one byte choosing the type (last, so the CDR starts
// at the buffer's aligned start, as a received or stored payload does).
// Property: what decodes re-encodes (to_cdr), and that decodes to the same bytes again.
#include "fuzz_support.h"
#include "superion/transport/cdr.h"
#include "wire_types.h"

using namespace superion;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t type = data[size - 1] % fuzz::kWireTypeCount;
  const auto cdr = fuzz::bytes(data, size - 1);
  fuzz::with_wire_type(type, [&]<class T>() {
    auto decoded = transport::from_cdr<T>(cdr);
    if (!decoded) return;
    auto encoded = transport::to_cdr(decoded.value());
    fuzz::require(encoded.is_ok(), "to_cdr takes what from_cdr gave");
    auto again = transport::from_cdr<T>(encoded.value());
    fuzz::require(again.is_ok(), "from_cdr takes what to_cdr gave");
    auto encoded_again = transport::to_cdr(again.value());
    fuzz::require(encoded_again.is_ok() && encoded_again.value() == encoded.value(),
                  "CDR -> message -> CDR is stable");
  });
  return 0;
}
