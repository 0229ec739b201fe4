#pragma once
// Text helpers of the ncurses view, shared by the main screen and the state panels: colour pairs,
// printf into a string, clipped output, and the names the console shows for wire enums.
#include <curses.h>

#include <array>
#include <string>

#include "superion/transport/messages.h"

namespace superion::console::view {

enum Pair : short { kPairRed = 1, kPairGreen, kPairYellow, kPairCyan, kPairAlarm, kPairOk, kPairTitle };

// printf into a std::string (checked by the compiler like printf); at most 255 characters.
__attribute__((format(printf, 1, 2))) std::string fmt(const char* format, ...);

// Writes text at (y, x), cut to max_width and to the screen; nothing outside the screen.
void put(int y, int x, const std::string& text, int max_width, attr_t attr = A_NORMAL);

const char* mode_name(msg::TrackMode m);
const char* recognition_name(msg::RecognitionMode m);

// Roll, pitch, yaw (Z-Y-X Tait-Bryan) of a unit quaternion, degrees.
std::array<double, 3> rpy_deg(const msg::Quaternion& q);

// " name 9.9Hz" for every pipeline of a heartbeat (the e-stop entries left out).
std::string rates(const msg::Heartbeat& h);

}  // namespace superion::console::view
