// The engine configuration YAML (engine/runtime parse_engine_config), with its auv (vision: DAT
// detector/tracker, servo) and hrov (recognition) sections. Relative paths resolve into an empty
// scratch folder, so a file a config names is simply missing.
#include "config_fuzz.h"
#include "fuzz_support.h"
#include "superion/runtime/engine_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string yaml = superion::fuzz::text(data, size);
  superion::fuzz::expect_clean_errors([&] {
    const auto config = superion::runtime::parse_engine_config(yaml, "fuzz.yaml", superion::fuzz::scratch_dir());
    config.validate();
  });
  return 0;
}
