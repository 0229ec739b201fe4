// The recognition configuration YAML (engine/recognition parse_recognizer_config).
// Property: a parsed configuration written back (recognizer_config_yaml) parses again.
#include "config_fuzz.h"
#include "fuzz_support.h"
#include "superion/recognition/recognizer_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string yaml = superion::fuzz::text(data, size);
  superion::fuzz::expect_clean_errors([&] {
    const auto config = superion::recognition::parse_recognizer_config(yaml, "fuzz.yaml");
    const std::string back = superion::recognition::recognizer_config_yaml(config);
    try {
      (void)superion::recognition::parse_recognizer_config(back, "written");
    } catch (const std::exception& e) {
      std::fprintf(stderr, "fuzz: a written configuration does not parse: %s\n%s\n", e.what(), back.c_str());
      std::abort();
    }
  });
  return 0;
}
