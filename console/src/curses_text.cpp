#include "curses_text.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>

namespace superion::console::view {

std::string fmt(const char* format, ...) {
  char text[256];
  va_list args;
  va_start(args, format);
  std::vsnprintf(text, sizeof text, format, args);
  va_end(args);
  return text;
}

const char* mode_name(msg::TrackMode m) {
  switch (m) {
    case msg::TrackMode::detect: return "D";
    case msg::TrackMode::track: return "T";
    case msg::TrackMode::lost: return "LOST";
    case msg::TrackMode::hold: return "HOLD";
  }
  return "?";
}

const char* recognition_name(msg::RecognitionMode m) {
  switch (m) {
    case msg::RecognitionMode::not_detected: return "NOT DETECTED";
    case msg::RecognitionMode::detected: return "DETECTED";
    case msg::RecognitionMode::tracking: return "TRACKING";
  }
  return "?";
}

std::array<double, 3> rpy_deg(const msg::Quaternion& q) {
  const double roll = std::atan2(2 * (q.w * q.x + q.y * q.z), 1 - 2 * (q.x * q.x + q.y * q.y));
  const double pitch = std::asin(std::clamp(2 * (q.w * q.y - q.z * q.x), -1.0, 1.0));
  const double yaw = std::atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z));
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  return {roll * kDeg, pitch * kDeg, yaw * kDeg};
}

std::string rates(const msg::Heartbeat& h) {
  std::string out;
  for (const auto& p : h.pipelines) {
    if (p.name.rfind("estop", 0) == 0) continue;
    out += fmt(" %s %.1fHz", p.name.c_str(), static_cast<double>(p.rate_hz));
  }
  return out;
}

void put(int y, int x, const std::string& text, int max_width, attr_t attr) {
  if (max_width <= 0 || y < 0 || y >= LINES || x < 0 || x >= COLS) return;
  attron(attr);
  mvaddnstr(y, x, text.c_str(), std::min(max_width, COLS - x));
  attroff(attr);
}

}  // namespace superion::console::view
