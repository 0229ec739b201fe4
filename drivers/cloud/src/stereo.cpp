#include "superion/drivers/stereo.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <limits>
#include <tuple>

namespace superion::drivers {
namespace {

// A matrix of the file: an !!opencv-matrix, or a plain list of numbers shaped rows x cols.
Result<cv::Mat> read_matrix(const cv::FileStorage& fs, const std::string& file, const char* key, int rows, int cols,
                            bool any_length = false) {
  const cv::FileNode n = fs[key];
  const std::string where = file + ": " + key;
  cv::Mat m;
  if (n.isSeq()) {
    std::vector<double> v;
    for (const auto& e : n) {
      if (!e.isReal() && !e.isInt()) return Result<cv::Mat>::error(where + ": not a list of numbers");
      v.push_back(static_cast<double>(e));
    }
    m = cv::Mat(v, true);
  } else if (n.isMap()) {
    n >> m;
  } else {
    return Result<cv::Mat>::error(where + ": missing");
  }
  if (m.empty()) return Result<cv::Mat>::error(where + ": empty or not a matrix");
  m.convertTo(m, CV_64F);
  if (any_length) {
    if (m.total() > 14) return Result<cv::Mat>::error(where + ": at most 14 distortion coefficients");
    return m.reshape(1, 1).clone();
  }
  if (static_cast<int>(m.total()) != rows * cols) {
    return Result<cv::Mat>::error(where + cv::format(": %d values, expected %dx%d", static_cast<int>(m.total()), rows, cols));
  }
  m = m.reshape(1, rows).clone();
  if (!cv::checkRange(m)) return Result<cv::Mat>::error(where + ": not finite");
  return m;
}

}  // namespace

Result<StereoCalibration> load_stereo_calibration(const std::filesystem::path& file) {
  using R = Result<StereoCalibration>;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return R::error("stereo calibration '" + file.string() + "': no such file");
  cv::FileStorage fs;
  try {
    if (!fs.open(file.string(), cv::FileStorage::READ)) return R::error("stereo calibration '" + file.string() + "': cannot be read");
  } catch (const cv::Exception& e) {
    return R::error("stereo calibration '" + file.string() + "': not a YAML/XML FileStorage file: " + e.msg);
  }
  const std::string name = file.string();
  StereoCalibration c;
  if (!fs["K1"].empty()) {
    const int w = fs["image_width"].empty() ? 0 : static_cast<int>(fs["image_width"]);
    const int h = fs["image_height"].empty() ? 0 : static_cast<int>(fs["image_height"]);
    if (w <= 0 || h <= 0) return R::error(name + ": image_width and image_height are required with K1, D1, K2, D2, R, T");
    c.image_size = {w, h};
    struct Want { const char* key; cv::Mat* out; int rows, cols; bool any; };
    for (const Want& want : {Want{"K1", &c.K1, 3, 3, false}, Want{"D1", &c.D1, 1, 0, true}, Want{"K2", &c.K2, 3, 3, false},
                             Want{"D2", &c.D2, 1, 0, true}, Want{"R", &c.R, 3, 3, false}, Want{"T", &c.T, 3, 1, false}}) {
      auto m = read_matrix(fs, name, want.key, want.rows, want.cols, want.any);
      if (!m) return m.status();
      *want.out = m.value();
    }
    if (cv::norm(c.T) <= 0) return R::error(name + ": T: the baseline is zero");
    return c;
  }
  if (fs["P1"].empty() || fs["P2"].empty() || fs["Q"].empty()) {
    return R::error(name + ": neither K1, D1, K2, D2, R, T nor P1, P2, Q");
  }
  for (auto [key, out, rows, cols] : {std::tuple{"P1", &c.P1, 3, 4}, std::tuple{"P2", &c.P2, 3, 4}, std::tuple{"Q", &c.Q, 4, 4}}) {
    auto m = read_matrix(fs, name, key, rows, cols);
    if (!m) return m.status();
    *out = m.value();
  }
  if (!fs["image_width"].empty() && !fs["image_height"].empty()) {
    c.image_size = {static_cast<int>(fs["image_width"]), static_cast<int>(fs["image_height"])};
  }
  return c;
}

std::string StereoMatcherConfig::check(const std::string& p) const {
  if (num_disparities < 16 || num_disparities > 1024 || num_disparities % 16 != 0) return p + ".num_disparities: must be a multiple of 16 in [16, 1024]";
  if (block_size < 1 || block_size > 31 || block_size % 2 == 0) return p + ".block_size: must be odd, in [1, 31]";
  if (min_disparity < -512 || min_disparity > 512) return p + ".min_disparity: must be in [-512, 512]";
  if (uniqueness_ratio < 0 || uniqueness_ratio > 100) return p + ".uniqueness_ratio: must be in [0, 100]";
  if (speckle_window_size < 0 || speckle_window_size > 10000) return p + ".speckle_window_size: must be in [0, 10000]";
  if (speckle_range < 0 || speckle_range > 64) return p + ".speckle_range: must be in [0, 64]";
  if (!(max_depth_m > 0 && max_depth_m <= 1000)) return p + ".max_depth_m: must be in (0, 1000]";
  return {};
}

struct StereoCloudMaker::Impl {
  StereoMatcherConfig config;
  cv::Size size;              // expected input size (empty: any, for pre-rectified input without one)
  cv::Mat map1x, map1y, map2x, map2y;  // rectification maps (empty: input already rectified)
  cv::Mat Q;
  cv::Matx33f R1t = cv::Matx33f::eye();  // rectified left -> left camera frame
  cv::Ptr<cv::StereoSGBM> sgbm;
};

Result<StereoCloudMaker> StereoCloudMaker::create(const StereoCalibration& c, const StereoMatcherConfig& config) {
  using R = Result<StereoCloudMaker>;
  if (const std::string e = config.check(); !e.empty()) return R::error(e);
  auto im = std::make_shared<Impl>();
  im->config = config;
  im->size = c.image_size;
  try {
    if (c.needs_rectification()) {
      cv::Mat R1, R2, P1, P2;
      cv::stereoRectify(c.K1, c.D1, c.K2, c.D2, c.image_size, c.R, c.T, R1, R2, P1, P2, im->Q, cv::CALIB_ZERO_DISPARITY, 0);
      cv::initUndistortRectifyMap(c.K1, c.D1, R1, P1, c.image_size, CV_32FC1, im->map1x, im->map1y);
      cv::initUndistortRectifyMap(c.K2, c.D2, R2, P2, c.image_size, CV_32FC1, im->map2x, im->map2y);
      cv::Mat R1f;
      R1.convertTo(R1f, CV_32F);
      im->R1t = cv::Matx33f(R1f).t();
    } else {
      if (c.Q.empty()) return R::error("stereo calibration: no Q");
      im->Q = c.Q.clone();
    }
  } catch (const cv::Exception& e) {
    return R::error("stereo calibration: rectification failed: " + e.msg);
  }
  const int channels = 1;
  const int p1 = 8 * channels * config.block_size * config.block_size;  // OpenCV's suggested smoothness penalties
  im->sgbm = cv::StereoSGBM::create(config.min_disparity, config.num_disparities, config.block_size, p1, 4 * p1, 1, 0,
                                    config.uniqueness_ratio, config.speckle_window_size, config.speckle_range,
                                    cv::StereoSGBM::MODE_SGBM);
  return StereoCloudMaker(std::move(im));
}

namespace {
Result<cv::Mat> to_gray(const cv::Mat& in, const char* which, const cv::Size& size) {
  if (in.empty()) return Result<cv::Mat>::error(std::string{which} + " image is empty");
  if (in.depth() != CV_8U) return Result<cv::Mat>::error(std::string{which} + " image is not 8-bit");
  if (!size.empty() && in.size() != size) {
    return Result<cv::Mat>::error(cv::format("%s image is %dx%d, the calibration's %dx%d", which, in.cols, in.rows, size.width, size.height));
  }
  cv::Mat g;
  if (in.channels() == 3) {
    cv::cvtColor(in, g, cv::COLOR_BGR2GRAY);
  } else if (in.channels() == 1) {
    g = in;
  } else {
    return Result<cv::Mat>::error(std::string{which} + " image: unsupported channel count");
  }
  return g;
}
}  // namespace

Result<cv::Mat> StereoCloudMaker::disparity(const cv::Mat& left, const cv::Mat& right) const {
  const Impl& im = *impl_;
  auto l = to_gray(left, "left", im.size);
  if (!l) return l;
  auto r = to_gray(right, "right", im.size);
  if (!r) return r;
  if (l.value().size() != r.value().size()) return Result<cv::Mat>::error("stereo: left and right images differ in size");
  cv::Mat lr = l.value(), rr = r.value();
  if (!im.map1x.empty()) {
    cv::remap(l.value(), lr, im.map1x, im.map1y, cv::INTER_LINEAR);
    cv::remap(r.value(), rr, im.map2x, im.map2y, cv::INTER_LINEAR);
  }
  cv::Mat raw, disp;
  im.sgbm->compute(lr, rr, raw);  // fixed point, 4 fractional bits; invalid: (min_disparity - 1) * 16
  raw.convertTo(disp, CV_32F, 1.0 / 16.0);
  const float invalid_below = static_cast<float>(im.config.min_disparity);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int y = 0; y < disp.rows; ++y) {
    auto* row = disp.ptr<float>(y);
    for (int x = 0; x < disp.cols; ++x) {
      if (!(row[x] > invalid_below)) row[x] = nan;
    }
  }
  return disp;
}

Result<std::shared_ptr<recognition::InputCloud>> StereoCloudMaker::compute(const cv::Mat& left, const cv::Mat& right) const {
  using R = Result<std::shared_ptr<recognition::InputCloud>>;
  auto disp = disparity(left, right);
  if (!disp) return disp.status();
  cv::Mat filled = disp.value().clone();
  cv::patchNaNs(filled, 0.0);  // reprojectImageTo3D takes no NaN; these pixels are dropped below
  cv::Mat xyz;
  cv::reprojectImageTo3D(filled, xyz, impl_->Q, false, CV_32F);
  auto cloud = std::make_shared<recognition::InputCloud>(static_cast<std::uint32_t>(xyz.cols), static_cast<std::uint32_t>(xyz.rows));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::size_t valid = 0;
  for (int y = 0; y < xyz.rows; ++y) {
    const auto* p = xyz.ptr<cv::Vec3f>(y);
    const auto* d = disp.value().ptr<float>(y);
    for (int x = 0; x < xyz.cols; ++x) {
      auto& out = (*cloud)(static_cast<std::size_t>(x), static_cast<std::size_t>(y));
      const cv::Vec3f q = impl_->R1t * cv::Vec3f(p[x]);
      if (std::isnan(d[x]) || !std::isfinite(q[2]) || q[2] <= 0 || q[2] > impl_->config.max_depth_m) {
        out = pcl::PointXYZ{nan, nan, nan};
      } else {
        out = pcl::PointXYZ{q[0], q[1], q[2]};
        ++valid;
      }
    }
  }
  cloud->is_dense = false;
  if (valid == 0) return R::error("stereo: no valid disparity in the pair (textureless, out of range or not a stereo pair)");
  return cloud;
}

}  // namespace superion::drivers
