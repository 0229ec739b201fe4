#pragma once
// A stereo pair turned into an organised point cloud: rectification from a calibration file,
// OpenCV's semi-global block matching (StereoSGBM, Hirschmuller 2008), reprojection through Q
// (cv::reprojectImageTo3D). A pixel without a valid disparity is a NaN point, so the cloud keeps
// the left image's width x height. Points are in the left camera's optical frame (x right,
// y down, z forward, metres); the mount on the robot is the recognizer's T_robot_sensor.
#include <opencv2/core.hpp>

#include <filesystem>
#include <memory>
#include <string>

#include "superion/common/result.h"
#include "superion/drivers/cloud_source.h"

namespace superion::drivers {

// What a calibration file holds (OpenCV FileStorage, YAML or XML; matrices as !!opencv-matrix or
// plain lists, row-major). Either the raw calibration, K1, D1, K2, D2, R, T with image_width and
// image_height (the pair is rectified here; R, T: the right camera in the left camera's frame, as
// cv::stereoCalibrate gives them, T in metres), or, for images already rectified, P1, P2 and Q.
struct StereoCalibration {
  cv::Size image_size;
  cv::Mat K1, D1, K2, D2, R, T;  // raw calibration (CV_64F)
  cv::Mat P1, P2, Q;             // rectified projections and the disparity-to-depth matrix
  [[nodiscard]] bool needs_rectification() const { return !K1.empty(); }
};

Result<StereoCalibration> load_stereo_calibration(const std::filesystem::path& file);

struct StereoMatcherConfig {
  int min_disparity = 0;
  int num_disparities = 64;      // multiple of 16
  int block_size = 5;            // odd, 1..31
  int uniqueness_ratio = 10;     // percent
  int speckle_window_size = 100; // 0: no speckle filtering
  int speckle_range = 2;
  double max_depth_m = 30.0;     // farther points become NaN (tiny disparities are noise)
  // An error naming the bad key ("stereo.num_disparities: ...") or empty.
  [[nodiscard]] std::string check(const std::string& prefix = "stereo") const;
};

class StereoCloudMaker {
 public:
  // Precomputes the rectification maps. An error for an inconsistent calibration or config.
  static Result<StereoCloudMaker> create(const StereoCalibration& calibration, const StereoMatcherConfig& config = {});

  // left and right: 8-bit BGR or mono images of the calibration's size. An error (naming what is
  // wrong) for an empty image, a size mismatch or a pair without a single valid disparity.
  [[nodiscard]] Result<std::shared_ptr<recognition::InputCloud>> compute(const cv::Mat& left, const cv::Mat& right) const;
  // The disparity map (CV_32F, pixels; NaN where invalid) of the rectified pair.
  [[nodiscard]] Result<cv::Mat> disparity(const cv::Mat& left, const cv::Mat& right) const;

 private:
  struct Impl;
  explicit StereoCloudMaker(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<const Impl> impl_;
};

// Stereo pairs from a folder with left/ and right/ subfolders holding images of the same names,
// played in name order at rate_hz.
Result<std::unique_ptr<CloudSource>> open_stereo_folder(const std::filesystem::path& folder, const StereoCloudMaker& maker,
                                                        double rate_hz, bool loop = false);
// Stereo pairs from two cameras (device numbers, files or URLs, through drivers/camera).
Result<std::unique_ptr<CloudSource>> open_stereo_devices(const std::string& left_uri, const std::string& right_uri,
                                                         const StereoCloudMaker& maker, double rate_hz = 0);

}  // namespace superion::drivers
