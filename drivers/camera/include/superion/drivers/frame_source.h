#pragma once
// Camera input behind one small interface: an OpenCV VideoCapture (device, file, stream URL) or
// a folder of images played at a set rate. A frame that cannot be read is an error value; the
// caller decides whether to retry (a camera that comes back) or to stop.
#include <opencv2/core.hpp>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "superion/common/result.h"

namespace superion::drivers {

struct Frame {
  cv::Mat image;              // BGR 8-bit (mono sources are converted)
  std::int64_t stamp_ns = 0;  // capture time, ns since the epoch
  std::uint64_t seq = 0;
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // Blocks until the next frame is due and returns it. At the end of a finite source (a file, a
  // folder without loop) returns an error and finished() becomes true.
  virtual Result<Frame> next() = 0;
  [[nodiscard]] virtual bool finished() const = 0;
  [[nodiscard]] virtual std::string describe() const = 0;
};

// uri: a device number ("0"), a video file, or a stream URL. rate_hz 0: as fast as the source
// delivers (a live camera paces itself).
Result<std::unique_ptr<FrameSource>> open_video_capture(const std::string& uri, double rate_hz = 0);

// Every image file of the folder (kImageExtensions of playlist.h) in name order, at rate_hz.
Result<std::unique_ptr<FrameSource>> open_image_folder(const std::filesystem::path& folder, double rate_hz,
                                                       bool loop = false);

}  // namespace superion::drivers
