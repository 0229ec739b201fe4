// PLY parsing (engine/recognition parse_ply): ascii and binary_little_endian, vertices and faces.
// Property: every triangle indexes an existing vertex.
#include "fuzz_support.h"
#include "superion/recognition/ply_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto mesh = superion::recognition::parse_ply(superion::fuzz::text(data, size));
  if (mesh) {
    const auto& m = mesh.value();
    const auto n = static_cast<long long>(m.vertices.size());
    for (const auto& t : m.triangles) {
      for (int k = 0; k < 3; ++k) superion::fuzz::require(t[k] >= 0 && t[k] < n, "PLY: face indexes a vertex");
    }
  }
  return 0;
}
