// The servo YAML parsers (engine/servo scenario_yaml.h): a whole scenario, and the ibvs section
// on its own, as an engine configuration holds it.
#include "config_fuzz.h"
#include "fuzz_support.h"
#include "superion/servo/scenario_yaml.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string yaml = superion::fuzz::text(data, size);
  superion::fuzz::expect_clean_errors([&] { (void)superion::servo::parse_scenario(yaml); });
  superion::fuzz::expect_clean_errors([&] { (void)superion::servo::parse_ibvs_config(yaml); });
  return 0;
}
