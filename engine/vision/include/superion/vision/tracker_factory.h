#pragma once
// Trackers by name, so that DAT and the evaluators choose one from configuration. Every tracker's
// own config lives in TrackerOptions; a new tracker adds its name, its config field and a line
// in the factory table.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "superion/common/result.h"
#include "superion/vision/kcf.h"
#include "superion/vision/opencv_trackers.h"
#include "superion/vision/struck.h"
#include "superion/vision/tracker.h"

namespace superion::vision {

struct TrackerOptions {
  KcfConfig kcf{};
  KcfConfig bacf = bacf_config();  // our KCF with the background-aware translation filter
  StruckConfig struck{};
  OpenCvKcfConfig opencv_kcf{};
  OpenCvCsrtConfig opencv_csrt{};

  // Throws std::invalid_argument naming the bad key ("<prefix>.kcf.padding", ...).
  void validate(std::string_view prefix = "trackers") const;
};

// The names make_tracker knows: "kcf", "bacf", "struck", "opencv-kcf", "opencv-csrt".
std::vector<std::string> tracker_names();
bool is_tracker_name(std::string_view name);

// A new, uninitialised tracker; an error naming the known trackers when `name` is not one.
// Invalid options throw std::invalid_argument (validate them at start-up).
Result<std::unique_ptr<Tracker>> make_tracker(std::string_view name, const TrackerOptions& options = {});

}  // namespace superion::vision
