#pragma once
// Private: a recorded bag as a camera or cloud source, for an offline re-run of a trial. Messages
// of one topic are decoded from their stored CDR (transport::from_cdr, validated), in receive-time
// order, at `rate` times the recorded spacing (0: no pacing; the caller takes them one by one).
// Frames keep their recorded header stamps, so a recorded SELECT_ROI (replayed with
// superion-replay) names a frame the engine has buffered. A message that does not decode is an
// error value naming it; the next call goes on with the next message.
#include <filesystem>
#include <memory>
#include <string>

#include "superion/drivers/cloud_source.h"
#include "superion/drivers/frame_source.h"
#include "superion/transport/messages.h"

namespace superion::runtime {

Result<std::unique_ptr<drivers::FrameSource>> open_bag_frames(const std::filesystem::path& bag, const std::string& topic,
                                                               double rate, bool loop);
Result<std::unique_ptr<drivers::CloudSource>> open_bag_clouds(const std::filesystem::path& bag, const std::string& topic,
                                                               double rate, bool loop);

// The image message -> BGR 8-bit (the encodings a camera gives); an error for any other.
Result<cv::Mat> image_to_bgr(const msg::Image& image);
// The same into `out` (reused when it has the size already; nobody else may hold its buffer),
// with `scratch` for the encodings that need a conversion.
Status image_to_bgr(const msg::Image& image, cv::Mat& out, cv::Mat& scratch);

}  // namespace superion::runtime
