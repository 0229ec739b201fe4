#include "wire_mapping.h"

#include <limits>

namespace superion::runtime {

static_assert(static_cast<int>(vision::TrackMode::hold) == static_cast<int>(msg::TrackMode::hold) &&
                  static_cast<int>(vision::TrackMode::lost) == static_cast<int>(msg::TrackMode::lost) &&
                  static_cast<int>(vision::TrackMode::track) == static_cast<int>(msg::TrackMode::track),
              "the tracker's modes go on the wire by value");

msg::TrackState to_track_state(const vision::TrackFrame& f, const msg::Header& header) {
  msg::TrackState s;
  s.header = header;
  s.mode = static_cast<msg::TrackMode>(f.mode);
  for (std::size_t i = 0; i < 4; ++i) s.corners[i] = {static_cast<float>(f.corners[i].x), static_cast<float>(f.corners[i].y)};
  s.box = {static_cast<float>(f.box.x), static_cast<float>(f.box.y), static_cast<float>(f.box.width),
           static_cast<float>(f.box.height)};
  s.image_width = static_cast<std::uint32_t>(f.image_size.width);
  s.image_height = static_cast<std::uint32_t>(f.image_size.height);
  s.inliers = static_cast<std::uint32_t>(f.inliers);
  s.matches = static_cast<std::uint32_t>(f.matches);
  s.phog_distance = f.phog_distance;
  s.tracker_confidence = f.tracker_confidence;
  s.processing_time_ms = static_cast<float>(f.processing_time_ms);
  return s;
}

msg::IbvsState to_ibvs_state(const servo::IbvsState& st, const msg::Header& header) {
  msg::IbvsState s;
  s.header = header;
  // Features, s* and e mean something only when the step had features: NaN otherwise.
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i < 4; ++i) {
    s.features[i] = st.has_features ? msg::ImagePoint{static_cast<float>(st.features_px[i].x()), static_cast<float>(st.features_px[i].y())}
                                    : msg::ImagePoint{nan, nan};
    s.desired[i] = st.has_features ? msg::ImagePoint{static_cast<float>(st.desired_px[i].x()), static_cast<float>(st.desired_px[i].y())}
                                   : msg::ImagePoint{nan, nan};
  }
  for (int i = 0; i < 8; ++i) s.error[static_cast<std::size_t>(i)] = st.has_features ? static_cast<float>(st.error_px[i]) : nan;
  s.error_norm = st.has_features ? static_cast<float>(st.error_norm_px) : nan;
  s.velocity.linear = {st.velocity[0], st.velocity[1], st.velocity[2]};
  s.velocity.angular = {st.velocity[3], st.velocity[4], st.velocity[5]};
  s.engaged = st.engaged;
  s.saturated_axes = static_cast<std::uint8_t>(st.saturated_axes);
  s.appearance_update = st.appearance_update;
  s.condition_number = static_cast<float>(st.condition_number);
  return s;
}

msg::RecognitionState to_recognition_state(const recognition::RecognitionResult& r, const msg::Header& header,
                                           bool grasp_confirmed) {
  msg::RecognitionState s;
  s.header = header;
  s.mode = static_cast<msg::RecognitionMode>(r.mode);
  s.model_id = r.model_id;
  s.fitness_m = static_cast<float>(r.fitness_m);
  s.pose = to_pose_msg(r.world_valid ? r.T_world_model : r.T_robot_model);
  s.pose_seq = r.pose_seq;
  s.consecutive_failures = r.consecutive_failures;
  s.grasp_confirmed = grasp_confirmed;
  return s;
}

}  // namespace superion::runtime
