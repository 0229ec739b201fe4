#include "superion/vision/tracker_factory.h"

#include <array>

#include "config_check.h"

namespace superion::vision {
namespace {

struct Entry {
  std::string_view name;
  std::unique_ptr<Tracker> (*make)(const TrackerOptions&);
};

constexpr std::array kTrackers{
    Entry{"kcf", [](const TrackerOptions& o) { return make_kcf_tracker(o.kcf); }},
    Entry{"bacf", [](const TrackerOptions& o) { return make_kcf_tracker(o.bacf); }},
    Entry{"struck", [](const TrackerOptions& o) { return make_struck_tracker(o.struck); }},
    Entry{"opencv-kcf", [](const TrackerOptions& o) { return make_opencv_kcf_tracker(o.opencv_kcf); }},
    Entry{"opencv-csrt", [](const TrackerOptions& o) { return make_opencv_csrt_tracker(o.opencv_csrt); }},
};

}  // namespace

void TrackerOptions::validate(std::string_view prefix) const {
  kcf.validate(detail::key_name(prefix, "kcf"));
  bacf.validate(detail::key_name(prefix, "bacf"));
  struck.validate(detail::key_name(prefix, "struck"));
  opencv_kcf.validate(detail::key_name(prefix, "opencv_kcf"));
  opencv_csrt.validate(detail::key_name(prefix, "opencv_csrt"));
}

std::vector<std::string> tracker_names() {
  std::vector<std::string> names;
  for (const Entry& e : kTrackers) names.emplace_back(e.name);
  return names;
}

bool is_tracker_name(std::string_view name) {
  for (const Entry& e : kTrackers) {
    if (e.name == name) return true;
  }
  return false;
}

Result<std::unique_ptr<Tracker>> make_tracker(std::string_view name, const TrackerOptions& options) {
  for (const Entry& e : kTrackers) {
    if (e.name == name) return e.make(options);
  }
  std::string known;
  for (const Entry& e : kTrackers) known += (known.empty() ? "" : ", ") + std::string{e.name};
  return Result<std::unique_ptr<Tracker>>::error("unknown tracker '" + std::string{name} + "' (known: " + known + ")");
}

}  // namespace superion::vision
