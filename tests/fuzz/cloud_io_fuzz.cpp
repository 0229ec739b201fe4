// Loading clouds and models from files (engine/recognition load_cloud, load_model): the input is
// written to a scratch file whose extension the last byte picks (.pcd, .ply; cloud or model).
#include "fuzz_support.h"
#include "superion/recognition/cloud_io.h"
#include "superion/recognition/model_library.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t choice = data[size - 1] & 3U;
  const auto path = superion::fuzz::scratch_dir() / ((choice & 1U) != 0 ? "input.ply" : "input.pcd");
  superion::fuzz::write_file(path, data, size - 1);
  if ((choice & 2U) == 0) {
    auto cloud = superion::recognition::load_cloud(path);
    if (cloud) superion::fuzz::require(cloud.value() != nullptr, "load_cloud gives a cloud");
  } else {
    (void)superion::recognition::load_model(path);
  }
  return 0;
}
