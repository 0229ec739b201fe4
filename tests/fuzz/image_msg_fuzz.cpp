// sensor_msgs/Image -> cv::Mat (from_image_msg): every encoding, any step, either byte order.
// Properties: a success has the message's size and type; a little-endian image of tight rows
// converts back (to_image_msg) to the very same bytes.
#include <opencv2/core.hpp>

#include "fuzz_support.h"
#include "image_input.h"
#include "superion/transport/image_conversions.h"
#include "superion/transport/validation.h"

using namespace superion;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::Cursor in{data, size};
  msg::Image image;
  const std::size_t index = in.u8();
  if (index < fuzz::kEncodings.size()) {
    image.encoding = fuzz::kEncodings[index];
  } else {
    const std::size_t n = std::min<std::size_t>(in.u8(), in.left());
    image.encoding.assign(reinterpret_cast<const char*>(in.here()), n);
    in.pos += n;
  }
  image.is_bigendian = in.u8();
  image.height = in.u16();
  image.width = in.u16();
  image.step = in.u32();
  image.data.assign(in.here(), in.here() + in.left());

  auto mat = transport::from_image_msg(image);
  if (!mat) return 0;
  const cv::Mat& m = mat.value();
  fuzz::require(m.rows == static_cast<int>(image.height) && m.cols == static_cast<int>(image.width),
                "from_image_msg keeps height and width");
  fuzz::require(static_cast<int>(m.elemSize()) == transport::bytes_per_pixel(image.encoding),
                "from_image_msg: element size is the encoding's bytes per pixel");
  if (image.is_bigendian == 0 && image.step == image.width * m.elemSize() && !m.empty()) {
    auto back = transport::to_image_msg(m, image.header, image.encoding);
    fuzz::require(back.is_ok(), "to_image_msg takes what from_image_msg gave");
    fuzz::require(back.value().data == image.data, "Image -> cv::Mat -> Image keeps the bytes");
  }
  return 0;
}
