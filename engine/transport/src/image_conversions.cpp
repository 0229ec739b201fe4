#include "superion/transport/image_conversions.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <bit>
#include <cstring>
#include <optional>

#include "superion/transport/validation.h"

namespace superion::transport {
namespace {

// The OpenCV type an encoding is stored in; -1 for none.
int cv_type_of(const std::string& encoding) {
  if (encoding == "mono8" || encoding == "8UC1") return CV_8UC1;
  if (encoding == "bgr8" || encoding == "rgb8" || encoding == "8UC3") return CV_8UC3;
  if (encoding == "bgra8" || encoding == "rgba8" || encoding == "8UC4") return CV_8UC4;
  if (encoding == "mono16" || encoding == "16UC1") return CV_16UC1;
  if (encoding == "32FC1") return CV_32FC1;
  return -1;
}

constexpr bool kHostBigEndian = std::endian::native == std::endian::big;

void swap_bytes_in_place(cv::Mat& mat) {
  const std::size_t elem = mat.elemSize1();
  if (elem < 2) return;
  for (int r = 0; r < mat.rows; ++r) {
    auto* p = mat.ptr<std::uint8_t>(r);
    const std::size_t n = mat.cols * mat.channels();
    for (std::size_t i = 0; i < n; ++i) std::reverse(p + i * elem, p + (i + 1) * elem);
  }
}

// Width and height from a PNG IHDR or a JPEG start-of-frame segment, read before decoding so an
// image that claims a huge size (a decompression bomb) is refused without allocating it.
// Nothing when the header cannot be found.
std::optional<cv::Size> declared_size(const std::vector<std::uint8_t>& d, bool png) {
  const auto be16 = [&](std::size_t i) { return (d[i] << 8) | d[i + 1]; };
  const auto be32 = [&](std::size_t i) {
    return (std::uint32_t{d[i]} << 24) | (std::uint32_t{d[i + 1]} << 16) | (std::uint32_t{d[i + 2]} << 8) | d[i + 3];
  };
  if (png) {
    // Signature (8), chunk length (4), "IHDR" (4), width (4), height (4).
    if (d.size() < 24 || std::memcmp(&d[12], "IHDR", 4) != 0) return std::nullopt;
    const std::uint32_t w = be32(16), h = be32(20);
    if (w > 1U << 30 || h > 1U << 30) return cv::Size{1 << 30, 1 << 30};
    return cv::Size{static_cast<int>(w), static_cast<int>(h)};
  }
  // JPEG: walk the marker segments after SOI until a SOFn (C0..CF except C4, C8, CC).
  std::size_t i = 2;
  while (i + 4 <= d.size()) {
    if (d[i] != 0xFF) return std::nullopt;
    const std::uint8_t marker = d[i + 1];
    if (marker == 0xFF) {  // fill byte
      ++i;
      continue;
    }
    // RSTn and TEM stand alone (no length), as libjpeg reads them: taking the next two bytes for a
    // length would skip what the decoder reads, e.g. a huge SOF hidden behind a small one.
    if ((marker >= 0xD0 && marker <= 0xD7) || marker == 0x01) {
      i += 2;
      continue;
    }
    if (marker == 0xD8 || marker == 0xD9) return std::nullopt;  // SOI again or EOI: no frame
    const std::size_t length = static_cast<std::size_t>(be16(i + 2));
    const bool sof = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (sof) {
      if (i + 9 > d.size()) return std::nullopt;
      return cv::Size{be16(i + 7), be16(i + 5)};
    }
    if (length < 2) return std::nullopt;
    i += 2 + length;
  }
  return std::nullopt;
}

}  // namespace

std::string default_encoding(int cv_type) {
  switch (cv_type) {
    case CV_8UC1: return "mono8";
    case CV_8UC3: return "bgr8";
    case CV_8UC4: return "bgra8";
    case CV_16UC1: return "mono16";
    case CV_32FC1: return "32FC1";
    default: return {};
  }
}

Result<msg::Image> to_image_msg(const cv::Mat& mat, const msg::Header& header,
                                const std::string& encoding) {
  if (mat.empty()) return Result<msg::Image>::error("to_image_msg: empty cv::Mat");
  if (mat.dims != 2) return Result<msg::Image>::error("to_image_msg: cv::Mat is not 2-D");
  const std::string enc = encoding.empty() ? default_encoding(mat.type()) : encoding;
  if (enc.empty()) {
    return Result<msg::Image>::error("to_image_msg: no encoding for cv::Mat type " +
                                     cv::typeToString(mat.type()));
  }
  const int expected_type = cv_type_of(enc);
  if (expected_type < 0) return Result<msg::Image>::error("to_image_msg: unknown encoding '" + enc + "'");
  if (expected_type != mat.type()) {
    return Result<msg::Image>::error("to_image_msg: encoding " + enc + " needs " +
                                     cv::typeToString(expected_type) + ", cv::Mat is " +
                                     cv::typeToString(mat.type()));
  }
  msg::Image image;
  image.header = header;
  image.height = static_cast<std::uint32_t>(mat.rows);
  image.width = static_cast<std::uint32_t>(mat.cols);
  image.encoding = enc;
  image.is_bigendian = kHostBigEndian ? 1 : 0;
  const std::size_t row_bytes = mat.cols * mat.elemSize();
  image.step = static_cast<std::uint32_t>(row_bytes);
  image.data.resize(row_bytes * mat.rows);
  if (mat.isContinuous()) {
    std::memcpy(image.data.data(), mat.data, image.data.size());
  } else {
    for (int r = 0; r < mat.rows; ++r) {
      std::memcpy(image.data.data() + r * row_bytes, mat.ptr(r), row_bytes);
    }
  }
  // Never produce what every reader would reject (a bad header stamp, an oversize image).
  if (Status s = validate(image); !s) return Result<msg::Image>::error("to_image_msg: " + s.message());
  return image;
}

Status from_image_msg(const msg::Image& image, cv::Mat& out) {
  if (Status s = validate(image); !s) return Status::error("from_image_msg: " + s.message());
  const int type = cv_type_of(image.encoding);
  // An owning continuous copy, row by row: step may be any value >= a row (even one that is
  // not a multiple of the element size, which a cv::Mat header over the data would refuse).
  out.create(static_cast<int>(image.height), static_cast<int>(image.width), type);
  const std::size_t row_bytes = std::size_t{image.width} * out.elemSize();
  for (int r = 0; r < out.rows && row_bytes != 0; ++r) {
    const std::size_t offset = std::size_t{image.step} * static_cast<std::size_t>(r);
    std::memcpy(out.ptr(r), image.data.data() + offset, row_bytes);
  }
  if ((image.is_bigendian != 0) != kHostBigEndian) swap_bytes_in_place(out);
  return Status::ok();
}

Result<cv::Mat> from_image_msg(const msg::Image& image) {
  cv::Mat out;
  if (Status s = from_image_msg(image, out); !s) return Result<cv::Mat>::error(s.message());
  return out;
}

Result<msg::CompressedImage> to_compressed_msg(const cv::Mat& mat, const msg::Header& header,
                                               int jpeg_quality) {
  if (mat.empty()) return Result<msg::CompressedImage>::error("to_compressed_msg: empty cv::Mat");
  if (mat.depth() != CV_8U || (mat.channels() != 1 && mat.channels() != 3)) {
    return Result<msg::CompressedImage>::error(
        "to_compressed_msg: JPEG takes 8-bit mono or BGR, cv::Mat is " +
        cv::typeToString(mat.type()));
  }
  if (jpeg_quality < 1 || jpeg_quality > 100) {
    return Result<msg::CompressedImage>::error("to_compressed_msg: jpeg_quality " +
                                               std::to_string(jpeg_quality) + " not in 1..100");
  }
  msg::CompressedImage out;
  out.header = header;
  out.format = "jpeg";
  if (!cv::imencode(".jpg", mat, out.data, {cv::IMWRITE_JPEG_QUALITY, jpeg_quality})) {
    return Result<msg::CompressedImage>::error("to_compressed_msg: JPEG encoding failed");
  }
  if (Status s = validate(out); !s) {
    return Result<msg::CompressedImage>::error("to_compressed_msg: " + s.message());
  }
  return out;
}

Result<cv::Mat> from_compressed_msg(const msg::CompressedImage& image) {
  if (Status s = validate(image); !s) {
    return Result<cv::Mat>::error("from_compressed_msg: " + s.message());
  }
  const auto& d = image.data;
  const bool jpeg_magic = d.size() >= 3 && d[0] == 0xFF && d[1] == 0xD8 && d[2] == 0xFF;
  const bool png_magic = d.size() >= 8 && d[0] == 0x89 && d[1] == 'P' && d[2] == 'N' && d[3] == 'G';
  if (!jpeg_magic && !png_magic) {
    return Result<cv::Mat>::error("from_compressed_msg: data is neither JPEG nor PNG (format '" +
                                  image.format + "')");
  }
  // cv::imdecode takes the first decoder whose signature matches, and the DICOM one (GDCM, which
  // aborts the process on a malformed file) comes before JPEG and PNG and looks only at bytes
  // 128..131: a JPEG or PNG magic with "DICM" there would go to it (found by fuzzing).
  if (d.size() >= 132 && d[128] == 'D' && d[129] == 'I' && d[130] == 'C' && d[131] == 'M') {
    return Result<cv::Mat>::error("from_compressed_msg: data carries a DICOM signature, not a camera image");
  }
  const auto size = declared_size(d, png_magic);
  if (!size) return Result<cv::Mat>::error("from_compressed_msg: no image header found (corrupt data)");
  if (size->width <= 0 || size->height <= 0 || size->width > static_cast<int>(kMaxImageSide) ||
      size->height > static_cast<int>(kMaxImageSide)) {
    return Result<cv::Mat>::error("from_compressed_msg: declared size " + std::to_string(size->width) + "x" +
                                  std::to_string(size->height) + " is outside 1.." +
                                  std::to_string(kMaxImageSide) + " per side");
  }
  cv::Mat decoded;
  try {
    // 8-bit BGR or mono whatever the file holds (16-bit or alpha PNGs are converted), pixels
    // as sent (EXIF orientation not applied).
    decoded = cv::imdecode(d, cv::IMREAD_ANYCOLOR | cv::IMREAD_IGNORE_ORIENTATION);
  } catch (const cv::Exception& e) {
    return Result<cv::Mat>::error(std::string{"from_compressed_msg: decoder failed: "} + e.what());
  }
  if (decoded.empty()) return Result<cv::Mat>::error("from_compressed_msg: corrupt or truncated data");
  return decoded;
}

}  // namespace superion::transport
