#pragma once
// What the operator sees and which commands exist, without any terminal code: the newest state of
// each topic, the link to each vehicle (from heartbeat age), the commands in flight and their
// acknowledgements, the grasp confirmation that needs a second keystroke, and a log. The ncurses
// view reads it and calls its commands; tests drive it through an InProcessEngineClient.

#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>

#include "superion/console/engine_client.h"

namespace superion::console {

using Clock = std::chrono::steady_clock;

struct ViewModelConfig {
  std::string issuer = "console";    // OperatorCommand::issuer; make it unique per console run
  std::int64_t link_timeout_ms = 3000;  // heartbeat age after which a vehicle's link is lost
  std::int64_t ack_timeout_ms = 3000;   // a command not answered in this time is reported
  std::size_t log_capacity = 200;       // log lines kept
  // The console's own heartbeat (role "console", process = issuer), by which engines know the
  // operator is there; 0: none (an engine then does not supervise this console).
  std::int64_t heartbeat_period_ms = 500;
  // Full camera frame size, used to scale a ROI drawn on the preview before any TrackState told
  // the real size (0: unknown, ROI refused until a TrackState arrives).
  int camera_width_px = 0;
  int camera_height_px = 0;

  // Throws std::invalid_argument naming the bad key and its allowed range.
  void validate() const;
};

enum class LinkState { never_seen, up, lost };
const char* to_string(LinkState state);

struct VehicleLink {
  LinkState state = LinkState::never_seen;
  Clock::time_point last_heartbeat{};
  msg::Heartbeat heartbeat;  // the newest one
  [[nodiscard]] double age_s(Clock::time_point now) const;
};

enum class Severity { info, warning, error };

struct LogEntry {
  Clock::time_point time;
  Severity severity = Severity::info;
  std::string text;
};

struct PendingCommand {
  std::uint64_t command_id = 0;
  std::string what;  // "engage", "roi 120 80 64 48", ...
  Clock::time_point sent;
};

// The answer to the newest command, shown on the status line until the next one.
struct CommandOutcome {
  enum class Kind { waiting, accepted, refused, unanswered, send_failed };
  std::uint64_t command_id = 0;
  std::string what;
  Kind kind = Kind::waiting;
  std::string reason;
  std::string responder;
};

// A grasp decision armed by the first keystroke; the second one sends it.
struct ArmedGraspDecision {
  bool confirm = true;  // false: reject
  std::uint32_t pose_seq = 0;
};

template <class T>
struct Timed {
  T value;
  Clock::time_point received;
};

class ViewModel {
 public:
  ViewModel(EngineClient& client, ViewModelConfig config);

  // Takes what the client delivered; now is this process's clock at reception.
  void apply(const EngineUpdates& updates, Clock::time_point now);
  // Ages links and unanswered commands; call at the view's refresh rate.
  void tick(Clock::time_point now);

  // --- commands (each logs what it sent; a failure is also returned) ---------------------------
  // roi in full-frame image pixels, drawn on the preview frame shown now.
  Status select_roi(const msg::ImageBox& roi_px, Clock::time_point now);
  // roi in pixels of the shown preview frame: scaled to full-frame pixels first.
  Status select_roi_on_preview(const msg::ImageBox& roi_preview_px, Clock::time_point now);
  Status engage(Clock::time_point now);
  Status disengage(Clock::time_point now);
  Status estop(Clock::time_point now);
  Status reset(Clock::time_point now);
  Status select_model(const std::string& model_id, Clock::time_point now);
  // First keystroke: arms a decision on the pose shown now (refused when there is none).
  Status arm_grasp_decision(bool confirm, Clock::time_point now);
  // Second keystroke: yes sends the armed decision (naming the pose seen when arming), no
  // cancels it. A target lost since arming cancels too.
  Status answer_grasp_decision(bool yes, Clock::time_point now);

  // --- what is shown ---------------------------------------------------------------------------
  [[nodiscard]] const std::optional<Timed<PreviewFrame>>& preview() const { return preview_; }
  [[nodiscard]] const std::optional<Timed<msg::TrackState>>& track() const { return track_; }
  [[nodiscard]] const std::optional<Timed<msg::IbvsState>>& ibvs() const { return ibvs_; }
  [[nodiscard]] const std::optional<Timed<msg::TwistStamped>>& velocity() const { return velocity_; }
  [[nodiscard]] const std::optional<Timed<msg::RecognitionState>>& recognition() const { return recognition_; }
  [[nodiscard]] const VehicleLink& auv_link() const { return auv_link_; }
  [[nodiscard]] const VehicleLink& hrov_link() const { return hrov_link_; }
  [[nodiscard]] const std::deque<LogEntry>& log() const { return log_; }
  [[nodiscard]] const std::optional<ArmedGraspDecision>& armed_grasp_decision() const { return armed_; }
  [[nodiscard]] const std::map<std::uint64_t, PendingCommand>& pending() const { return pending_; }
  [[nodiscard]] const std::optional<CommandOutcome>& last_outcome() const { return last_outcome_; }
  // Latched as any engine's heartbeat says; until one does, as our own accepted e-stop says.
  [[nodiscard]] bool estop_latched() const { return estop_latched_; }
  // Full-frame size a preview ROI scales to (from TrackState, else the configured camera size).
  [[nodiscard]] std::optional<std::pair<int, int>> camera_size_px() const;
  [[nodiscard]] const ViewModelConfig& config() const { return config_; }

  void add_log(Severity severity, std::string text, Clock::time_point now);

 private:
  Status send(msg::OperatorCommand command, std::string what, Clock::time_point now);
  void on_ack(const msg::CommandAck& ack, Clock::time_point now);
  void on_heartbeat(const msg::Heartbeat& heartbeat, Clock::time_point now);
  void age_link(VehicleLink& link, const char* name, Clock::time_point now);
  void announce(Clock::time_point now);

  EngineClient& client_;
  ViewModelConfig config_;
  std::uint64_t next_command_id_ = 1;
  std::optional<Timed<PreviewFrame>> preview_;
  std::optional<Timed<msg::TrackState>> track_;
  std::optional<Timed<msg::IbvsState>> ibvs_;
  std::optional<Timed<msg::TwistStamped>> velocity_;
  std::optional<Timed<msg::RecognitionState>> recognition_;
  VehicleLink auv_link_;
  VehicleLink hrov_link_;
  std::deque<LogEntry> log_;
  std::optional<ArmedGraspDecision> armed_;
  std::map<std::uint64_t, PendingCommand> pending_;
  std::map<std::uint64_t, msg::CommandKind> kinds_;  // of every command sent, for the acks
  std::optional<CommandOutcome> last_outcome_;
  bool estop_latched_ = false;
  Clock::time_point started_{};
  Clock::time_point next_announce_{};
  std::uint64_t announce_seq_ = 0;
  bool announce_failing_ = false;
  std::map<std::string, std::string> last_errors_;  // by process, to log each new one once
};

}  // namespace superion::console
