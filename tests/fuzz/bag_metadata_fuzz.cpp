// A bag's metadata.yaml (engine/bag parse_metadata_yaml) and the QoS profiles YAML inside it
// (parse_qos_profiles_yaml, lenient by contract). Both return values; nothing may escape them.
#include <cstdio>
#include <exception>

#include "fuzz_support.h"
#include "superion/bag/metadata.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string yaml = superion::fuzz::text(data, size);
  try {
    (void)superion::bag::parse_metadata_yaml(yaml);
    (void)superion::bag::parse_qos_profiles_yaml(yaml);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: a bag metadata parser threw: %s\n", e.what());
    std::abort();
  }
  return 0;
}
