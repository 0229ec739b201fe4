#include "superion/drivers/frame_source.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <thread>

#include "superion/drivers/playlist.h"

namespace superion::drivers {
namespace {

std::int64_t now_ns() { return wall_now_ns(); }

// Converts what a source delivers to BGR 8-bit; an error for what cannot be.
Result<cv::Mat> to_bgr8(const cv::Mat& in, const std::string& what) {
  if (in.empty()) return Result<cv::Mat>::error(what + ": empty frame");
  cv::Mat m = in;
  if (m.depth() == CV_16U) m.convertTo(m, CV_8U, 1.0 / 257.0);
  if (m.depth() != CV_8U) return Result<cv::Mat>::error(what + ": unsupported pixel type " + cv::typeToString(in.type()));
  cv::Mat out;
  switch (m.channels()) {
    case 1: cv::cvtColor(m, out, cv::COLOR_GRAY2BGR); break;
    case 3: out = m; break;
    case 4: cv::cvtColor(m, out, cv::COLOR_BGRA2BGR); break;
    default: return Result<cv::Mat>::error(what + ": " + std::to_string(m.channels()) + " channels");
  }
  return out;
}

class VideoCaptureSource final : public FrameSource {
 public:
  VideoCaptureSource(std::string uri, double rate_hz, bool is_file) : uri_(std::move(uri)), pacer_(rate_hz), is_file_(is_file) {}
  bool open() {
    const bool numeric = !uri_.empty() && std::all_of(uri_.begin(), uri_.end(), [](char c) { return c >= '0' && c <= '9'; });
    return numeric ? capture_.open(std::stoi(uri_)) : capture_.open(uri_);
  }
  Result<Frame> next() override {
    if (finished_) return Result<Frame>::error(describe() + ": end of input");
    pacer_.wait();
    cv::Mat raw;
    if (!capture_.read(raw) || raw.empty()) {
      if (is_file_) finished_ = true;
      return Result<Frame>::error(describe() + (is_file_ ? ": end of input" : ": no frame (camera gone?)"));
    }
    auto bgr = to_bgr8(raw, describe());
    if (!bgr) return bgr.status();
    return Frame{bgr.value(), now_ns(), seq_++};
  }
  [[nodiscard]] bool finished() const override { return finished_; }
  [[nodiscard]] std::string describe() const override { return "camera '" + uri_ + "'"; }

 private:
  std::string uri_;
  cv::VideoCapture capture_;
  Pacer pacer_;
  bool is_file_;
  bool finished_ = false;
  std::uint64_t seq_ = 0;
};

class ImageFolderSource final : public FrameSource {
 public:
  ImageFolderSource(std::filesystem::path folder, std::vector<std::filesystem::path> files, double rate_hz, bool loop)
      : folder_(std::move(folder)), files_(std::move(files)), playlist_(files_.size(), loop), pacer_(rate_hz) {}
  Result<Frame> next() override {
    const auto at = playlist_.next();
    if (!at) return Result<Frame>::error(describe() + ": end of input");
    pacer_.wait();
    const auto& file = files_[*at];
    cv::Mat raw = cv::imread(file.string(), cv::IMREAD_UNCHANGED);
    auto bgr = to_bgr8(raw, file.filename().string());
    if (!bgr) return Result<Frame>::error(describe() + ": " + bgr.error() + " (corrupt or unreadable file)");
    return Frame{bgr.value(), now_ns(), seq_++};
  }
  [[nodiscard]] bool finished() const override { return playlist_.finished(); }
  [[nodiscard]] std::string describe() const override { return "image folder '" + folder_.string() + "'"; }

 private:
  std::filesystem::path folder_;
  std::vector<std::filesystem::path> files_;
  Playlist playlist_;
  Pacer pacer_;
  std::uint64_t seq_ = 0;
};

}  // namespace

Result<std::unique_ptr<FrameSource>> open_video_capture(const std::string& uri, double rate_hz) {
  using R = Result<std::unique_ptr<FrameSource>>;
  if (uri.empty()) return R::error("camera: empty device/file/URL");
  if (rate_hz < 0) return R::error("camera: rate_hz must not be negative");
  const bool is_file = std::filesystem::is_regular_file(uri);
  auto source = std::make_unique<VideoCaptureSource>(uri, rate_hz, is_file);
  if (!source->open()) return R::error("camera '" + uri + "': cannot open");
  return std::unique_ptr<FrameSource>{std::move(source)};
}

Result<std::unique_ptr<FrameSource>> open_image_folder(const std::filesystem::path& folder, double rate_hz, bool loop) {
  using R = Result<std::unique_ptr<FrameSource>>;
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return R::error("image folder '" + folder.string() + "': not a folder");
  if (!(rate_hz > 0)) return R::error("image folder: rate_hz must be positive");
  auto files = files_with_extension(folder, kImageExtensions);
  if (files.empty()) return R::error("image folder '" + folder.string() + "': no images");
  return std::unique_ptr<FrameSource>{std::make_unique<ImageFolderSource>(folder, std::move(files), rate_hz, loop)};
}

}  // namespace superion::drivers
