// JPEG / PNG CompressedImage -> cv::Mat (from_compressed_msg), including the size check on the
// PNG IHDR / JPEG SOF header before OpenCV decodes. Input: u8 format selector, then the bytes.
// Property: a decoded image never exceeds the side limit the pre-decode check enforces.
#include <array>
#include <opencv2/core.hpp>

#include "fuzz_support.h"
#include "superion/transport/image_conversions.h"
#include "superion/transport/validation.h"

using namespace superion;

namespace {
constexpr std::array<const char*, 7> kFormats = {"jpeg", "png", "bgr8; jpeg compressed bgr8",
                                                 "rgb8; png compressed", "jpg", "tiff", ""};
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  msg::CompressedImage image;
  image.format = kFormats[data[0] % kFormats.size()];
  image.data.assign(data + 1, data + size);
  auto mat = transport::from_compressed_msg(image);
  if (!mat) return 0;
  const cv::Mat& m = mat.value();
  fuzz::require(!m.empty(), "a decoded image is not empty");
  fuzz::require(m.cols <= static_cast<int>(transport::kMaxImageSide) &&
                    m.rows <= static_cast<int>(transport::kMaxImageSide),
                "a decoded image is within the side limit");
  fuzz::require(m.depth() == CV_8U && (m.channels() == 1 || m.channels() == 3), "8-bit mono or BGR");
  return 0;
}
