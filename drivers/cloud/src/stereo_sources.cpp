// Stereo pairs as a CloudSource: from a folder (left/ and right/ images of the same names) or
// from two cameras (drivers/camera).
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <iterator>
#include <set>

#include "superion/drivers/frame_source.h"
#include "superion/drivers/playlist.h"
#include "superion/drivers/stereo.h"

namespace superion::drivers {
namespace {

class StereoFolderSource final : public CloudSource {
 public:
  StereoFolderSource(std::filesystem::path folder, std::vector<std::string> names, StereoCloudMaker maker, double rate_hz, bool loop)
      : folder_(std::move(folder)), names_(std::move(names)), maker_(std::move(maker)), playlist_(names_.size(), loop),
        pacer_(rate_hz) {}

  Result<CloudFrame> next() override {
    const auto at = playlist_.next();
    if (!at) return Result<CloudFrame>::error(describe() + ": end of input");
    pacer_.wait();
    const std::string& name = names_[*at];
    const cv::Mat left = cv::imread((folder_ / "left" / name).string(), cv::IMREAD_COLOR);
    const cv::Mat right = cv::imread((folder_ / "right" / name).string(), cv::IMREAD_COLOR);
    if (left.empty() || right.empty()) {
      return Result<CloudFrame>::error(describe() + ": " + (left.empty() ? "left/" : "right/") + name + ": corrupt or unreadable image");
    }
    auto cloud = maker_.compute(left, right);
    if (!cloud) return Result<CloudFrame>::error(describe() + ": " + name + ": " + cloud.error());
    return CloudFrame{cloud.value(), wall_now_ns(), seq_++, name};
  }
  [[nodiscard]] bool finished() const override { return playlist_.finished(); }
  [[nodiscard]] std::string describe() const override { return "stereo folder '" + folder_.string() + "'"; }

 private:
  std::filesystem::path folder_;
  std::vector<std::string> names_;
  StereoCloudMaker maker_;
  Playlist playlist_;
  Pacer pacer_;
  std::uint64_t seq_ = 0;
};

class StereoDeviceSource final : public CloudSource {
 public:
  StereoDeviceSource(std::unique_ptr<FrameSource> left, std::unique_ptr<FrameSource> right, StereoCloudMaker maker, double rate_hz)
      : left_(std::move(left)), right_(std::move(right)), maker_(std::move(maker)), pacer_(rate_hz) {}

  Result<CloudFrame> next() override {
    pacer_.wait();
    // Grab both before matching, so the pair is as close in time as two free-running cameras allow.
    auto l = left_->next();
    auto r = right_->next();
    if (!l) return Result<CloudFrame>::error("stereo left: " + l.error());
    if (!r) return Result<CloudFrame>::error("stereo right: " + r.error());
    auto cloud = maker_.compute(l.value().image, r.value().image);
    if (!cloud) return Result<CloudFrame>::error(describe() + ": " + cloud.error());
    return CloudFrame{cloud.value(), l.value().stamp_ns, seq_++, "pair " + std::to_string(seq_)};
  }
  [[nodiscard]] bool finished() const override { return left_->finished() || right_->finished(); }
  [[nodiscard]] std::string describe() const override { return "stereo pair " + left_->describe() + " + " + right_->describe(); }

 private:
  std::unique_ptr<FrameSource> left_, right_;
  StereoCloudMaker maker_;
  Pacer pacer_;
  std::uint64_t seq_ = 0;
};

bool is_image(const std::filesystem::path& p) { return has_extension(p, kImageExtensions); }

}  // namespace

Result<std::unique_ptr<CloudSource>> open_stereo_folder(const std::filesystem::path& folder, const StereoCloudMaker& maker,
                                                        double rate_hz, bool loop) {
  using R = Result<std::unique_ptr<CloudSource>>;
  std::error_code ec;
  if (!std::filesystem::is_directory(folder / "left", ec) || !std::filesystem::is_directory(folder / "right", ec)) {
    return R::error("stereo folder '" + folder.string() + "': needs left/ and right/ subfolders");
  }
  if (!(rate_hz > 0)) return R::error("stereo folder: rate_hz must be positive");
  std::set<std::string> left, right;
  for (const auto& e : std::filesystem::directory_iterator(folder / "left", ec)) {
    if (is_image(e.path())) left.insert(e.path().filename().string());
  }
  for (const auto& e : std::filesystem::directory_iterator(folder / "right", ec)) {
    if (is_image(e.path())) right.insert(e.path().filename().string());
  }
  std::vector<std::string> names;
  std::set_intersection(left.begin(), left.end(), right.begin(), right.end(), std::back_inserter(names));
  if (names.empty()) return R::error("stereo folder '" + folder.string() + "': no image name is in both left/ and right/");
  return std::unique_ptr<CloudSource>{std::make_unique<StereoFolderSource>(folder, std::move(names), maker, rate_hz, loop)};
}

Result<std::unique_ptr<CloudSource>> open_stereo_devices(const std::string& left_uri, const std::string& right_uri,
                                                         const StereoCloudMaker& maker, double rate_hz) {
  using R = Result<std::unique_ptr<CloudSource>>;
  auto left = open_video_capture(left_uri);
  if (!left) return R::error("stereo left: " + left.error());
  auto right = open_video_capture(right_uri);
  if (!right) return R::error("stereo right: " + right.error());
  return std::unique_ptr<CloudSource>{
      std::make_unique<StereoDeviceSource>(std::move(left).value(), std::move(right).value(), maker, rate_hz)};
}

}  // namespace superion::drivers
