#include "superion/vision/target_model.h"

#include <cmath>
#include <string>

#include "config_check.h"
#include "superion/vision/frame.h"

namespace superion::vision {

void TargetModelConfig::validate(std::string_view prefix) const {
  detail::require_above(prefix, "scale", scale, 0.0, 4.0);
  sift.validate(detail::key_name(prefix, "sift"));
  detail::require_in_range(prefix, "min_keypoints", min_keypoints, 2, 100000);
  detail::require_in_range(prefix, "min_roi_side_px", min_roi_side_px, 4, 4096);
  phog.validate(detail::key_name(prefix, "phog"));
}

Result<TargetModel> build_target_model(const cv::Mat& frame, const cv::Rect2d& roi, const TargetModelConfig& config) {
  const Result<cv::Mat> gray = to_gray8(frame);
  if (!gray) return Result<TargetModel>::error("model frame: " + gray.error());
  if (!std::isfinite(roi.x) || !std::isfinite(roi.y) || !std::isfinite(roi.width) || !std::isfinite(roi.height)) {
    return Result<TargetModel>::error("ROI has non-finite coordinates");
  }
  TargetModel model;
  model.image_size = gray.value().size();
  model.roi = clip_to_image(roi, model.image_size);
  if (!(model.roi.area() > 0.0)) return Result<TargetModel>::error("ROI lies outside the frame");
  if (model.roi.width < config.min_roi_side_px || model.roi.height < config.min_roi_side_px) {
    return Result<TargetModel>::error("ROI " + std::to_string(int(model.roi.width)) + "x" +
                                      std::to_string(int(model.roi.height)) + " inside the frame is smaller than " +
                                      std::to_string(config.min_roi_side_px) + " pixels a side");
  }
  model.corners = box_corners(model.roi);

  Result<SiftFeatures> features = extract_sift(gray.value(), model.roi, config.scale, config.sift);
  if (!features) return features.status();
  model.keypoints = std::move(features.value().keypoints);
  model.descriptors = std::move(features.value().descriptors);
  model.quality.keypoints = static_cast<int>(model.keypoints.size());
  model.quality.textured = model.quality.keypoints >= config.min_keypoints;

  Result<Phog> phog = compute_phog(gray.value(), model.roi, config.phog);
  if (!phog) return phog.status();
  model.phog = std::move(phog.value());
  for (int levels = 0; levels < config.phog.levels; ++levels) {
    PhogConfig fewer = config.phog;
    fewer.levels = levels;
    Result<Phog> coarse = compute_phog(gray.value(), model.roi, fewer);
    if (!coarse) return coarse.status();
    model.phog_by_levels.push_back(std::move(coarse.value()));
  }
  model.phog_by_levels.push_back(model.phog);
  return model;
}

}  // namespace superion::vision
