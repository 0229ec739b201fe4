// Model metadata YAML (engine/recognition parse_model_metadata) and the synthetic scene info YAML
// beside a scene's PCD (parse_scene_info). Both return errors as values; an exception escaping
// them is a bug.
#include <cstdio>
#include <exception>

#include "fuzz_support.h"
#include "superion/recognition/model_library.h"
#include "superion/recognition/scene_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string yaml = superion::fuzz::text(data, size);
  try {
    (void)superion::recognition::parse_model_metadata(yaml, "fuzz.yaml");
    (void)superion::recognition::parse_scene_info(yaml, "fuzz.yaml");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: a Result-returning parser threw: %s\n", e.what());
    std::abort();
  }
  return 0;
}
