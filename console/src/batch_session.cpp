#include "superion/console/batch_session.h"

#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <ostream>
#include <stdexcept>
#include <string>

#include "superion/common/json.h"
#include "superion/console/command_line.h"

namespace superion::console {
namespace {

using json::number;
using json::quote;

const char* severity_name(Severity s) {
  switch (s) {
    case Severity::info: return "info";
    case Severity::warning: return "warning";
    case Severity::error: return "error";
  }
  return "?";
}

const char* link_name(LinkState s) {
  switch (s) {
    case LinkState::never_seen: return "never_seen";
    case LinkState::up: return "up";
    case LinkState::lost: return "lost";
  }
  return "?";
}

const char* track_mode_name(msg::TrackMode m) {
  switch (m) {
    case msg::TrackMode::detect: return "detect";
    case msg::TrackMode::track: return "track";
    case msg::TrackMode::lost: return "lost";
    case msg::TrackMode::hold: return "hold";
  }
  return "?";
}

const char* recognition_mode_name(msg::RecognitionMode m) {
  switch (m) {
    case msg::RecognitionMode::not_detected: return "not_detected";
    case msg::RecognitionMode::detected: return "detected";
    case msg::RecognitionMode::tracking: return "tracking";
  }
  return "?";
}

const char* outcome_name(CommandOutcome::Kind k) {
  using K = CommandOutcome::Kind;
  switch (k) {
    case K::waiting: return "waiting";
    case K::accepted: return "accepted";
    case K::refused: return "refused";
    case K::unanswered: return "unanswered";
    case K::send_failed: return "send_failed";
  }
  return "?";
}

double ms_between(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double, std::milli>(to - from).count();
}

std::string vec3(double x, double y, double z) {
  std::string out = "[";
  out += number(x);
  out += ',';
  out += number(y);
  out += ',';
  out += number(z);
  out += ']';
  return out;
}

class Session {
 public:
  Session(ViewModel& vm, EngineClient& client, std::ostream& out, const BatchOptions& options)
      : vm_(vm), client_(client), out_(out), options_(options), start_(Clock::now()) {}

  int run(int fd, const std::atomic<bool>& stop) {
    const auto status_period = options_.status_hz > 0
                                   ? std::chrono::duration_cast<Clock::duration>(
                                         std::chrono::duration<double>(1.0 / options_.status_hz))
                                   : Clock::duration::max();
    auto next_status = start_;
    bool input_open = true;
    while (!stop && !quit_) {
      // What arrived first, so that a command acts on the state the engines have reported.
      const auto updates = client_.poll(std::chrono::milliseconds(input_open ? 0 : 20));
      vm_.apply(updates, Clock::now());
      if (input_open) input_open = read_input(fd);
      const auto now = Clock::now();
      vm_.tick(now);
      emit_new_log_entries();
      if (!completed_ && complete()) {
        completed_ = true;
        out_ << "{\"event\":\"complete\",\"t_ms\":" << number(ms_between(start_, now)) << "}\n";
      }
      if (!input_open && options_.exit_at_end_of_input) break;
      if (status_period != Clock::duration::max() && now >= next_status) {
        emit_status(now);
        next_status = now + status_period;
      }
      out_.flush();
    }
    emit_new_log_entries();
    emit_status(Clock::now());
    out_.flush();
    return failed_ ? 1 : 0;
  }

 private:
  // Reads what is available on fd (waiting up to 20 ms) and runs every complete line. false when
  // the input has ended.
  bool read_input(int fd) {
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, 20);
    if (ready < 0) {
      if (errno == EINTR) return true;
      error(std::string("input: ") + std::strerror(errno));
      return false;
    }
    if (ready == 0) return true;
    char buffer[4096];
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN) return true;
      error(std::string("input: ") + std::strerror(errno));
      return false;
    }
    if (n == 0) {
      if (!pending_.empty()) run_line(pending_);
      pending_.clear();
      return false;
    }
    pending_.append(buffer, static_cast<std::size_t>(n));
    for (auto eol = pending_.find('\n'); eol != std::string::npos; eol = pending_.find('\n')) {
      run_line(pending_.substr(0, eol));
      pending_.erase(0, eol + 1);
    }
    if (pending_.size() > 4096) {  // not a command line: drop it rather than grow without bound
      error("input line longer than 4096 bytes dropped");
      pending_.clear();
    }
    return true;
  }

  void run_line(std::string line) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') return;  // blank or comment
    const auto now = Clock::now();
    const std::string word = line.substr(first, line.find_last_not_of(" \t") + 1 - first);
    if (word == "yes" || word == "y" || word == "no" || word == "n") {
      const Status s = vm_.answer_grasp_decision(word[0] == 'y', now);
      if (!s) error(word + ": " + s.message());
      return;
    }
    const auto parsed = parse_command_line(line);
    if (!parsed) {
      error(parsed.error());
      return;
    }
    if (parsed.value().kind == ConsoleCommand::Kind::quit) {
      quit_ = true;
      return;
    }
    if (parsed.value().kind == ConsoleCommand::Kind::help) {
      error("help: the terminal console's command-line language, one command a line, plus yes/no");
      return;
    }
    const Status s = execute(vm_, parsed.value(), now);
    if (!s) error(word + ": " + s.message());
  }

  void error(const std::string& why) {
    failed_ = true;
    out_ << "{\"event\":\"error\",\"t_ms\":" << number(ms_between(start_, Clock::now())) << ",\"message\":" << quote(why)
         << "}\n";
  }

  // The log is a bounded deque: find the newest entry already printed, print what follows it.
  void emit_new_log_entries() {
    const auto& log = vm_.log();
    std::size_t from = 0;
    if (printed_any_) {
      // Not found: the printed entry has rotated out, so the whole log is new.
      for (std::size_t i = log.size(); i-- > 0;) {
        if (log[i].time == last_printed_.time && log[i].text == last_printed_.text) {
          from = i + 1;
          break;
        }
      }
    }
    for (std::size_t i = from; i < log.size(); ++i) {
      const auto& e = log[i];
      out_ << "{\"event\":\"log\",\"t_ms\":" << number(ms_between(start_, e.time)) << ",\"severity\":\""
           << severity_name(e.severity) << "\",\"text\":" << quote(e.text) << "}\n";
      last_printed_ = e;
      printed_any_ = true;
    }
  }

  [[nodiscard]] bool complete() const {
    if (options_.expect_auv &&
        (vm_.auv_link().state != LinkState::up || !vm_.track() || !vm_.ibvs() || !vm_.velocity()))
      return false;
    if (options_.expect_hrov && (vm_.hrov_link().state != LinkState::up || !vm_.recognition())) return false;
    return options_.expect_auv || options_.expect_hrov;
  }

  void emit_status(Clock::time_point now) {
    auto& o = out_;
    o << "{\"event\":\"status\",\"t_ms\":" << number(ms_between(start_, now)) << ",\"auv_link\":\""
      << link_name(vm_.auv_link().state) << "\",\"hrov_link\":\"" << link_name(vm_.hrov_link().state)
      << "\",\"estop\":" << (vm_.estop_latched() ? "true" : "false") << ",\"complete\":" << (completed_ ? "true" : "false");
    o << ",\"track\":";
    if (const auto& t = vm_.track()) {
      const auto& b = t->value.box;
      o << "{\"mode\":\"" << track_mode_name(t->value.mode) << "\",\"box\":[" << number(b.x) << "," << number(b.y) << ","
        << number(b.width) << "," << number(b.height) << "],\"age_ms\":" << number(ms_between(t->received, now)) << "}";
    } else {
      o << "null";
    }
    o << ",\"ibvs\":";
    if (const auto& s = vm_.ibvs()) {
      o << "{\"engaged\":" << (s->value.engaged ? "true" : "false") << ",\"error_px\":" << number(s->value.error_norm)
        << ",\"age_ms\":" << number(ms_between(s->received, now)) << "}";
    } else {
      o << "null";
    }
    o << ",\"velocity\":";
    if (const auto& v = vm_.velocity()) {
      const auto& tw = v->value.twist;
      o << "{\"linear\":" << vec3(tw.linear.x, tw.linear.y, tw.linear.z)
        << ",\"angular\":" << vec3(tw.angular.x, tw.angular.y, tw.angular.z)
        << ",\"age_ms\":" << number(ms_between(v->received, now)) << "}";
    } else {
      o << "null";
    }
    o << ",\"recognition\":";
    if (const auto& r = vm_.recognition()) {
      const auto& p = r->value.pose.position;
      o << "{\"mode\":\"" << recognition_mode_name(r->value.mode) << "\",\"model\":" << quote(r->value.model_id)
        << ",\"pose_seq\":" << r->value.pose_seq << ",\"confirmed\":" << (r->value.grasp_confirmed ? "true" : "false")
        << ",\"position\":" << vec3(p.x, p.y, p.z) << ",\"age_ms\":" << number(ms_between(r->received, now)) << "}";
    } else {
      o << "null";
    }
    o << ",\"pending\":" << vm_.pending().size() << ",\"last_outcome\":";
    if (const auto& c = vm_.last_outcome()) {
      o << "{\"command_id\":" << c->command_id << ",\"what\":" << quote(c->what) << ",\"kind\":\""
        << outcome_name(c->kind) << "\",\"reason\":" << quote(c->reason) << ",\"responder\":" << quote(c->responder)
        << "}";
    } else {
      o << "null";
    }
    o << "}\n";
  }

  ViewModel& vm_;
  EngineClient& client_;
  std::ostream& out_;
  BatchOptions options_;
  Clock::time_point start_;
  std::string pending_;
  LogEntry last_printed_;
  bool printed_any_ = false;
  bool completed_ = false;
  bool quit_ = false;
  bool failed_ = false;
};

}  // namespace

void BatchOptions::validate() const {
  if (!std::isfinite(status_hz) || status_hz < 0 || status_hz > 100)
    throw std::invalid_argument("batch.status_hz = " + std::to_string(status_hz) + " is out of range [0, 100]");
}

int run_batch(ViewModel& view_model, EngineClient& client, int input_fd, std::ostream& out,
              const BatchOptions& options, const std::atomic<bool>& stop) {
  options.validate();
  Session session(view_model, client, out, options);
  return session.run(input_fd, stop);
}

}  // namespace superion::console
