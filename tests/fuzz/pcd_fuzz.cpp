// PCD parsing (engine/recognition parse_pcd): ascii, binary and binary_compressed (LZF), organised
// or not. Property: a parsed cloud holds width x height points.
#include "fuzz_support.h"
#include "superion/recognition/pcd_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto cloud = superion::recognition::parse_pcd(superion::fuzz::text(data, size));
  if (cloud) {
    const auto& c = cloud.value();
    superion::fuzz::require(c.points.size() == c.width * c.height, "PCD: width x height points");
  }
  return 0;
}
