#pragma once
// The input layout of the image_msg fuzz target, shared with make_corpus: a small header that
// sets every field of a sensor_msgs/Image independently (so the fuzzer can make step, size and
// data disagree, as a hand-built or foreign message may), then the data bytes.
//   u8 encoding (index into kEncodings; the last index: a raw string of u8 length follows)
//   u8 is_bigendian, u16 height, u16 width, u32 step (little endian), data...
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "superion/transport/messages.h"

namespace superion::fuzz {

inline constexpr std::array<std::string_view, 14> kEncodings = {
    "mono8", "bgr8", "rgb8", "bgra8", "rgba8", "mono16", "16UC1", "32FC1", "8UC1", "8UC3", "8UC4",
    "yuv422", "bayer_rggb8", "16UC3"};

inline std::vector<std::uint8_t> image_input(const msg::Image& image) {
  std::vector<std::uint8_t> out;
  std::size_t index = kEncodings.size();
  for (std::size_t i = 0; i < kEncodings.size(); ++i) {
    if (kEncodings[i] == image.encoding) index = i;
  }
  out.push_back(static_cast<std::uint8_t>(index));
  if (index == kEncodings.size()) {
    out.push_back(static_cast<std::uint8_t>(image.encoding.size()));
    out.insert(out.end(), image.encoding.begin(), image.encoding.end());
  }
  out.push_back(image.is_bigendian);
  const auto put = [&](std::uint32_t v, int n) {
    for (int i = 0; i < n; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  };
  put(image.height, 2);
  put(image.width, 2);
  put(image.step, 4);
  out.insert(out.end(), image.data.begin(), image.data.end());
  return out;
}

}  // namespace superion::fuzz
