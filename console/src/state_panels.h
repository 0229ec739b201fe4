#pragma once
// The parts of the ncurses view that only show the view-model's state: the IBVS and recognition
// panels beside the preview, the event log and the help screen.
#include "superion/console/console_view.h"
#include "superion/console/view_model.h"

namespace superion::console::view {

// IBVS state with a bar per degree of freedom (what the vehicle is told, saturated axes marked),
// then the recognition state and the grasp pose; within rows [top, top + height).
void draw_state_panels(const ViewModel& vm, const ConsoleViewOptions& options, int top, int x, int width, int height,
                       Clock::time_point now);

// The newest `rows` log entries from row `top`, coloured by severity.
void draw_log(const ViewModel& vm, int top, int rows);

// The key help screen.
void draw_help();

}  // namespace superion::console::view
