#include "state_panels.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "curses_text.h"

namespace superion::console::view {
namespace {

// Lines fit an 80-column terminal.
const std::vector<std::string> kHelp = {
    "superion console - keys (x, Ctrl-X or F12: E-STOP from every screen)",
    "",
    " x Ctrl-X F12  E-STOP: every engine latches zero velocity",
    " R             reset: release the e-stop (servoing stays disengaged)",
    " r             ROI by keyboard: arrows/hjkl move, shift-arrows/HJKL resize,",
    "               Enter sends, Esc cancels",
    " mouse drag    ROI on the preview, then Enter sends, Esc cancels",
    " e / d         engage / disengage servoing",
    " c / v         confirm / reject the grasp pose shown, then y sends",
    "               (any other key cancels)",
    " m             recognition model (opens :model )",
    " :             command line: roi X Y W H (full-frame px), engage, disengage,",
    "               model NAME, confirm, reject, estop, reset, help, quit",
    " l  log screen    h ?  this help    Q  quit the console",
    "",
    "Overlays: red = tracked corners s, green = desired s*, yellow = ROI drawn.",
    "Mode: D detect, T track, LOST. A link is LOST when heartbeats stop.",
    "",
    "any key: back"};

void draw_bar(int y, int x, int width, const char* name, double value, double full_scale, bool saturated) {
  const int bar = std::max(4, width - 14);
  const int half = bar / 2;
  const int fill = static_cast<int>(std::lround(std::clamp(std::abs(value) / full_scale, 0.0, 1.0) * half));
  std::string cells(static_cast<std::size_t>(bar), ' ');
  cells[static_cast<std::size_t>(half)] = '|';
  for (int i = 1; i <= fill; ++i) {
    const int at = value >= 0 ? half + i : half - i;
    if (at >= 0 && at < bar) cells[static_cast<std::size_t>(at)] = '=';
  }
  put(y, x, fmt("%-2s %+6.3f [", name, value), width);
  put(y, x + 11, cells, bar, saturated ? (COLOR_PAIR(kPairRed) | A_BOLD) : COLOR_PAIR(kPairCyan));
  put(y, x + 11 + bar, saturated ? "]!" : "]", 2);
}


}  // namespace

void draw_state_panels(const ViewModel& vm, const ConsoleViewOptions& options, int top, int x, int width, int height,
                       Clock::time_point now) {
  int y = top;
  const int bottom = top + height;
  // IBVS panel.
  if (vm.ibvs()) {
    const auto& s = vm.ibvs()->value;
    put(y, x, "IBVS ", 5, A_BOLD);
    put(y, x + 5, s.engaged ? "ENGAGED" : "disengaged", 10, s.engaged ? (COLOR_PAIR(kPairGreen) | A_BOLD) : A_DIM);
    put(y++, x + 16, fmt("|e| %.1f px", static_cast<double>(s.error_norm)), width - 16);
  } else {
    put(y++, x, "IBVS: no state yet", width, A_BOLD);
  }
  msg::Twist v = vm.ibvs() ? vm.ibvs()->value.velocity : msg::Twist{};
  if (vm.velocity()) v = vm.velocity()->value.twist;  // what the vehicle is told, e-stop zero included
  const std::uint8_t sat = vm.ibvs() ? vm.ibvs()->value.saturated_axes : 0;
  const double lin = options.max_linear_mps, ang = options.max_angular_radps;
  const struct { const char* n; double v; double s; std::uint8_t bit; } dofs[] = {
      {"vx", v.linear.x, lin, msg::kAxisSurge}, {"vy", v.linear.y, lin, msg::kAxisSway},
      {"vz", v.linear.z, lin, msg::kAxisHeave}, {"wx", v.angular.x, ang, msg::kAxisRoll},
      {"wy", v.angular.y, ang, msg::kAxisPitch}, {"wz", v.angular.z, ang, msg::kAxisYaw}};
  for (const auto& d : dofs) {
    if (y >= bottom) return;
    draw_bar(y++, x, width, d.n, d.v, d.s, (sat & d.bit) != 0);
  }
  if (vm.ibvs() && y < bottom) {
    const auto& s = vm.ibvs()->value;
    std::string saturated;
    for (const auto& d : dofs)
      if ((sat & d.bit) != 0) saturated += std::string(d.n) + " ";
    if (saturated.empty()) saturated = "none ";
    put(y++, x, "sat " + saturated + fmt(" appearance update %s", s.appearance_update ? "YES" : "no"), width,
        sat != 0 ? COLOR_PAIR(kPairRed) : A_NORMAL);
  }
  if (++y >= bottom) return;
  // Recognition panel.
  if (!vm.recognition()) {
    put(y, x, "H-ROV recognition: no state yet", width, A_BOLD);
    return;
  }
  const auto& r = vm.recognition()->value;
  put(y, x, "RECOG ", 6, A_BOLD);
  put(y, x + 6, recognition_name(r.mode), 13,
      COLOR_PAIR(r.mode == msg::RecognitionMode::not_detected ? kPairYellow : kPairGreen) | A_BOLD);
  put(y++, x + 20, "model " + r.model_id, width - 20);
  if (y >= bottom) return;
  put(y++, x, fmt("fit %.4f m  seq %u  age %.1fs", static_cast<double>(r.fitness_m), r.pose_seq,
                  std::chrono::duration<double>(now - vm.recognition()->received).count()), width);
  if (y >= bottom) return;
  const auto& p = r.pose.position;
  put(y++, x, fmt("x %+.3f y %+.3f z %+.3f m", p.x, p.y, p.z), width);
  if (y >= bottom) return;
  const auto rpy = rpy_deg(r.pose.orientation);
  put(y++, x, fmt("r %+.1f p %+.1f y %+.1f deg [%s]", rpy[0], rpy[1], rpy[2], r.header.frame_id.c_str()), width);
  if (y >= bottom) return;
  if (r.grasp_confirmed) put(y, x, "GRASP CONFIRMED", width, COLOR_PAIR(kPairOk) | A_BOLD);
  else put(y, x, "c confirm / v reject grasp", width, A_DIM);
}

void draw_log(const ViewModel& vm, int top, int rows) {
  const auto& log = vm.log();
  const int shown = std::min<int>(rows, static_cast<int>(log.size()));
  for (int i = 0; i < shown; ++i) {
    const auto& e = log[log.size() - static_cast<std::size_t>(shown) + static_cast<std::size_t>(i)];
    const attr_t attr = e.severity == Severity::error ? (COLOR_PAIR(kPairRed) | A_BOLD)
                        : e.severity == Severity::warning ? COLOR_PAIR(kPairYellow) : A_NORMAL;
    put(top + i, 0, e.text, COLS, attr);
  }
}

void draw_help() {
  for (std::size_t i = 0; i < kHelp.size() && static_cast<int>(i) + 2 < LINES - 2; ++i)
    put(static_cast<int>(i) + 2, 1, kHelp[i], COLS - 2, i == 0 ? A_BOLD : A_NORMAL);
}


}  // namespace superion::console::view
