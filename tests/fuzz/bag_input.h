#pragma once
// The input layout of the bag_reader fuzz target, shared with make_corpus:
//   u32 n (little endian), n bytes of metadata.yaml (none when n is 0), the rest: bag_0.db3.
#include <cstdint>
#include <string>
#include <vector>

namespace superion::fuzz {

inline std::vector<std::uint8_t> bag_input(const std::string& metadata, const std::vector<std::uint8_t>& db3) {
  std::vector<std::uint8_t> out;
  const auto n = static_cast<std::uint32_t>(metadata.size());
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(n >> (8 * i)));
  out.insert(out.end(), metadata.begin(), metadata.end());
  out.insert(out.end(), db3.begin(), db3.end());
  return out;
}

}  // namespace superion::fuzz
