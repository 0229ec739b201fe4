#pragma once
// cv::Mat <-> sensor_msgs Image / CompressedImage. Every conversion from the wire validates first
// and returns a clear error instead of crashing or reading out of bounds.

#include <opencv2/core/mat.hpp>
#include <string>

#include "superion/common/result.h"
#include "superion/transport/messages.h"

namespace superion::transport {

// The ROS encoding a cv::Mat type maps to by default: CV_8UC1 mono8, CV_8UC3 bgr8, CV_8UC4 bgra8,
// CV_16UC1 mono16, CV_32FC1 32FC1. Empty for a type with no mapping.
std::string default_encoding(int cv_type);

// cv::Mat -> Image. encoding empty: default_encoding(mat.type()). The encoding must fit the
// Mat's type (rgb8 and bgr8 both take CV_8UC3: the bytes are copied as they are).
Result<msg::Image> to_image_msg(const cv::Mat& mat, const msg::Header& header,
                                const std::string& encoding = {});

// Image -> cv::Mat (an owning, continuous copy in the message's own channel order, byte-swapped
// to host order when is_bigendian says so).
Result<cv::Mat> from_image_msg(const msg::Image& image);
// The same into `out`, whose buffer is reused when it has the size and type already (cv::Mat::create:
// a buffer shared with another cv::Mat is written through, so pass one nobody else holds).
Status from_image_msg(const msg::Image& image, cv::Mat& out);

// cv::Mat (8-bit, 1 or 3 channels, BGR) -> JPEG CompressedImage (format "jpeg").
Result<msg::CompressedImage> to_compressed_msg(const cv::Mat& mat, const msg::Header& header,
                                               int jpeg_quality = 80);

// JPEG or PNG CompressedImage -> cv::Mat (BGR or mono, 8-bit).
Result<cv::Mat> from_compressed_msg(const msg::CompressedImage& image);

}  // namespace superion::transport
