#pragma once
// The console without a terminal: commands come one per line on an input stream (the `:`
// command-line language, plus `yes`/`no` to answer an armed grasp decision), and what the console
// knows goes out as one JSON object per line. For scripted operation (a mission script, a CI
// check, a fault-injection test) with exactly the view-model and engine client the terminal
// console uses, so a script sees what an operator would.
//
// Output lines, each a JSON object with "event":
//   "log"      every console log entry (commands sent, acknowledgements, refusals, link changes)
//   "status"   at status_hz: links, e-stop, track, IBVS, velocity, recognition, pending commands
//   "complete" once, when every state the console shows has arrived (the link(s) up with a
//              heartbeat, and for the AUV the track, IBVS and velocity; for the H-ROV the
//              recognition state): how long the console took to get the full picture
//   "error"    a line that is not a command (the reason), or input that ended
#include <atomic>
#include <chrono>
#include <iosfwd>

#include "superion/console/engine_client.h"
#include "superion/console/view_model.h"

namespace superion::console {

struct BatchOptions {
  double status_hz = 2.0;       // status lines a second; 0: none
  bool expect_auv = true;       // "complete" waits for the AUV's states
  bool expect_hrov = false;     // ... and for the H-ROV's
  bool exit_at_end_of_input = false;  // stop when the input ends (else keep reporting until stopped)

  void validate() const;  // throws std::invalid_argument naming the key
};

// Runs until stop, a `quit` line, or (exit_at_end_of_input) the end of `input_fd`'s data. Reads
// `input_fd` without blocking the engine updates (poll). Returns 0, or 1 when a command line
// could not be parsed or sent (the session goes on after it).
int run_batch(ViewModel& view_model, EngineClient& client, int input_fd, std::ostream& out,
              const BatchOptions& options, const std::atomic<bool>& stop);

}  // namespace superion::console
