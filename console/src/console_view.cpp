#include "superion/console/console_view.h"

#include <curses.h>

#include <algorithm>
#include <clocale>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "superion/console/command_line.h"
#include "superion/console/roi_editor.h"
#include "curses_text.h"
#include "state_panels.h"

namespace superion::console {
namespace {

constexpr int kKeyEnter = 10;
constexpr int kKeyEscape = 27;
constexpr int kKeyCtrlX = 24;  // e-stop, even while typing a command line
constexpr float kMoveStepPx = 4.0F;

enum class Screen { main, help, log };

using enum view::Pair;
using view::draw_help;
using view::draw_log;
using view::draw_state_panels;
using view::fmt;
using view::mode_name;
using view::put;
using view::rates;

}  // namespace

void ConsoleViewOptions::validate() const {
  if (refresh_hz < 1 || refresh_hz > 60) throw std::invalid_argument("console.refresh_hz must be in [1, 60]");
  if (!(max_linear_mps > 0) || max_linear_mps > 100)
    throw std::invalid_argument("console.max_linear_mps must be in (0, 100]");
  if (!(max_angular_radps > 0) || max_angular_radps > 100)
    throw std::invalid_argument("console.max_angular_radps must be in (0, 100]");
}

struct ConsoleView::Impl {
  ViewModel& vm;
  EngineClient& client;
  ConsoleViewOptions options;
  ColorMode color_mode = ColorMode::plain;
  Screen screen = Screen::main;
  bool typing = false;
  std::string command_buffer;
  RoiEditor roi;
  bool quit = false;
  // Where the preview is drawn (screen cells), for the mouse and the raw colour output.
  int area_row = 0, area_col = 0, area_rows = 0, area_cols = 0;
  CellLayout layout;
  bool full_repaint = true;
  std::string last_raw_signature;
  Clock::time_point last_raw = Clock::time_point{};

  Impl(ViewModel& v, EngineClient& c, ConsoleViewOptions o) : vm(v), client(c), options(o) {}

  // --- input ------------------------------------------------------------------------------------
  void handle_key(int ch, Clock::time_point now) {
    if (ch == kKeyCtrlX || ch == KEY_F(12)) return (void)vm.estop(now);
    if (ch == KEY_RESIZE) {
      full_repaint = true;
      return;
    }
    if (ch == KEY_MOUSE) return handle_mouse(now);
    if (typing) return handle_typing(ch, now);
    if (ch == 'x') {
      roi.cancel();
      return (void)vm.estop(now);
    }
    if (vm.armed_grasp_decision()) return (void)vm.answer_grasp_decision(ch == 'y' || ch == 'Y', now);
    if (roi.active()) return handle_roi_key(ch, now);
    if (screen != Screen::main) {
      if (ch == ':') {
        typing = true;
        command_buffer.clear();
      }
      screen = Screen::main;
      full_repaint = true;
      return;
    }
    switch (ch) {
      case ':': typing = true; command_buffer.clear(); break;
      case 'm': typing = true; command_buffer = "model "; break;
      case 'e': vm.engage(now); break;
      case 'd': vm.disengage(now); break;
      case 'R': vm.reset(now); break;
      case 'c': vm.arm_grasp_decision(true, now); break;
      case 'v': vm.arm_grasp_decision(false, now); break;
      case 'r':
        if (vm.preview()) roi.begin(vm.preview()->value.width, vm.preview()->value.height);
        else vm.add_log(Severity::warning, "no preview frame yet: use :roi X Y W H", now);
        break;
      case 'h': case '?': screen = Screen::help; full_repaint = true; break;
      case 'l': screen = Screen::log; full_repaint = true; break;
      case 'Q': quit = true; break;
      default: break;
    }
  }

  void handle_typing(int ch, Clock::time_point now) {
    if (ch == kKeyEscape) {
      typing = false;
      return;
    }
    if (ch == kKeyEnter || ch == KEY_ENTER || ch == '\r') {
      typing = false;
      const auto parsed = parse_command_line(command_buffer);
      if (!parsed) return vm.add_log(Severity::warning, ":" + command_buffer + ": " + parsed.error(), now);
      const ConsoleCommand& c = parsed.value();
      if (c.kind == ConsoleCommand::Kind::quit) quit = true;
      if (c.kind == ConsoleCommand::Kind::help) {
        screen = Screen::help;
        full_repaint = true;
      }
      execute(vm, c, now);
      return;
    }
    if (ch == KEY_BACKSPACE || ch == 127 || ch == 8) {
      if (!command_buffer.empty()) command_buffer.pop_back();
      return;
    }
    if (ch >= 32 && ch < 127 && command_buffer.size() < 200) command_buffer.push_back(static_cast<char>(ch));
  }

  void handle_roi_key(int ch, Clock::time_point now) {
    switch (ch) {
      case KEY_LEFT: case 'h': roi.move(-kMoveStepPx, 0); break;
      case KEY_RIGHT: case 'l': roi.move(kMoveStepPx, 0); break;
      case KEY_UP: case 'k': roi.move(0, -kMoveStepPx); break;
      case KEY_DOWN: case 'j': roi.move(0, kMoveStepPx); break;
      case KEY_SLEFT: case 'H': roi.resize(-kMoveStepPx, 0); break;
      case KEY_SRIGHT: case 'L': roi.resize(kMoveStepPx, 0); break;
      case KEY_SR: case 'K': roi.resize(0, -kMoveStepPx); break;
      case KEY_SF: case 'J': roi.resize(0, kMoveStepPx); break;
      case kKeyEnter: case KEY_ENTER: case '\r':
        if (const auto box = roi.finish()) vm.select_roi_on_preview(*box, now);
        break;
      case kKeyEscape: roi.cancel(); vm.add_log(Severity::info, "ROI cancelled", now); break;
      default: break;
    }
  }

  void handle_mouse(Clock::time_point now) {
    MEVENT e;
    if (getmouse(&e) != OK || screen != Screen::main || typing || !vm.preview()) return;
    const int col = e.x - area_col, row = e.y - area_row;
    const auto px = layout.cell_to_image(col, row);
    const auto x = static_cast<float>(px[0]), y = static_cast<float>(px[1]);
    if ((e.bstate & BUTTON1_PRESSED) != 0U) {
      if (layout.contains_cell(col, row)) roi.begin_drag(x, y, vm.preview()->value.width, vm.preview()->value.height);
    } else if ((e.bstate & BUTTON1_RELEASED) != 0U) {
      if (roi.dragging()) {
        roi.drag_to(x, y);
        roi.move(0, 0);  // ends the drag; the box stays for Enter / Esc
        vm.add_log(Severity::info, "ROI drawn: Enter sends, Esc cancels, arrows adjust", now);
      }
    } else if (roi.dragging()) {
      roi.drag_to(x, y);
    }
  }

  // --- drawing ----------------------------------------------------------------------------------
  void draw(Clock::time_point now) {
    if (full_repaint) clearok(curscr, TRUE);
    erase();
    draw_top_bar(now);
    if (screen == Screen::help) draw_help();
    else if (screen == Screen::log) draw_log(vm, 1, LINES - 3);
    else draw_main(now);
    draw_bottom(now);
    wnoutrefresh(stdscr);
    doupdate();
    if (screen == Screen::main) draw_raw_preview(now);
    full_repaint = false;
  }

  void draw_top_bar(Clock::time_point now) {
    const auto link = [&](const char* name, const VehicleLink& l) {
      if (l.state == LinkState::never_seen) return fmt("%s: no engine", name);
      return fmt("%s %s %.1fs%s", name, to_string(l.state), l.age_s(now), rates(l.heartbeat).c_str());
    };
    const bool down = vm.auv_link().state != LinkState::up || vm.hrov_link().state != LinkState::up;
    std::string bar = " SUPERION | " + link("AUV", vm.auv_link()) + " | ";
    // One engine with both roles: its rates are already shown.
    if (vm.hrov_link().state != LinkState::never_seen && vm.auv_link().state != LinkState::never_seen &&
        vm.hrov_link().heartbeat.process == vm.auv_link().heartbeat.process)
      bar += fmt("HROV %s", to_string(vm.hrov_link().state));
    else
      bar += link("HROV", vm.hrov_link());
    bar.resize(static_cast<std::size_t>(std::max(COLS, 1)), ' ');
    put(0, 0, bar, COLS, COLOR_PAIR(down ? kPairAlarm : kPairTitle) | A_BOLD);
    if (vm.estop_latched()) put(0, std::max(0, COLS - 9), " E-STOP ", 8, COLOR_PAIR(kPairAlarm) | A_BOLD | A_BLINK);
  }

  void draw_main(Clock::time_point now) {
    const int log_rows = std::max(3, (LINES - 3) / 4);
    const int mid_top = 1, mid_bottom = LINES - 2 - log_rows;  // exclusive
    const int panel_cols = std::clamp(COLS * 9 / 20, 30, 56);
    area_row = mid_top + 1;
    area_col = 0;
    area_rows = std::max(0, mid_bottom - area_row);
    area_cols = std::max(0, COLS - panel_cols - 1);
    // Preview title line.
    std::string title = "AUV camera";
    if (vm.preview()) {
      const auto& f = vm.preview()->value;
      title += fmt(" %dx%d  age %.1fs  %s", f.width, f.height,
                   std::chrono::duration<double>(now - vm.preview()->received).count(), to_string(color_mode));
    } else {
      title += ": waiting for the preview";
    }
    put(mid_top, 0, title, area_cols, A_BOLD);
    // A lost link is said plainly where the operator looks: over the picture it froze.
    if (vm.auv_link().state == LinkState::lost)
      put(mid_top, 0, fmt(" AUV LINK LOST %.0fs: last picture ", vm.auv_link().age_s(now)), area_cols,
          COLOR_PAIR(kPairAlarm) | A_BOLD);
    if (!vm.preview() || area_rows <= 0) {
      layout = {};
    } else {
      layout = fit_preview(vm.preview()->value.width, vm.preview()->value.height, area_cols, area_rows);
      if (color_mode == ColorMode::plain) draw_plain_preview();
    }
    draw_state_panels(vm, options, mid_top, COLS - panel_cols, panel_cols, mid_bottom - mid_top, now);
    draw_log(vm, mid_bottom, log_rows);
  }

  SampleGrid preview_grid() const {
    const auto& f = vm.preview()->value;
    SampleGrid g = sample_preview(f, layout);
    // Track and IBVS corners are in full-frame pixels: scale to the preview.
    const auto size = vm.camera_size_px();
    const double scale = size ? static_cast<double>(f.width) / size->first : 1.0;
    const auto scaled = [&](std::array<msg::ImagePoint, 4> c) {
      for (auto& p : c) {
        p.x = static_cast<float>(p.x * scale);
        p.y = static_cast<float>(p.y * scale);
      }
      return c;
    };
    if (vm.ibvs() && vm.ibvs()->value.engaged) draw_polygon(g, layout, scaled(vm.ibvs()->value.desired), Overlay::desired);
    if (vm.track() && vm.track()->value.mode != msg::TrackMode::lost)
      draw_polygon(g, layout, scaled(vm.track()->value.corners), Overlay::tracked);
    if (roi.active()) draw_box(g, layout, roi.box(), Overlay::roi);
    return g;
  }

  void draw_plain_preview() {
    const SampleGrid g = preview_grid();
    for (int r = 0; r < layout.rows; ++r) {
      const std::string row = render_row(g, r, ColorMode::plain);
      for (std::size_t i = 0; i < row.size(); ++i) {
        const char c = row[i];
        const int pair = c == 'o' ? kPairRed : c == '+' ? kPairGreen : c == '#' ? kPairYellow : 0;
        const attr_t attr = pair != 0 ? (COLOR_PAIR(pair) | A_BOLD) : A_NORMAL;
        put(area_row + layout.offset_row + r, area_col + layout.offset_col + static_cast<int>(i), std::string(1, c), 1,
            attr);
      }
    }
    if (vm.track()) {
      const msg::TrackMode m = vm.track()->value.mode;
      const int pair = m == msg::TrackMode::track ? kPairOk : m == msg::TrackMode::lost ? kPairAlarm : kPairYellow;
      put(area_row + layout.offset_row, area_col + layout.offset_col, fmt(" %s ", mode_name(m)), 8,
          COLOR_PAIR(pair) | A_BOLD);
    }
  }

  // 24-bit and 256 colours go straight to the terminal, over cells ncurses keeps blank; only
  // when something shown changed (or once a second), so the link carries little when idle.
  void draw_raw_preview(Clock::time_point now) {
    if (color_mode == ColorMode::plain || !vm.preview() || layout.cols == 0) return;
    const auto& f = vm.preview()->value;
    std::string signature = fmt("%d.%u %d %d %d %d", f.stamp.sec, f.stamp.nanosec, layout.cols, layout.rows, area_row,
                                area_col);
    if (roi.active()) signature += fmt(" r%.0f,%.0f,%.0f,%.0f", static_cast<double>(roi.box().x),
                                       static_cast<double>(roi.box().y), static_cast<double>(roi.box().width),
                                       static_cast<double>(roi.box().height));
    if (vm.track()) signature += fmt(" t%d.%u", vm.track()->value.header.stamp.sec, vm.track()->value.header.stamp.nanosec);
    if (signature == last_raw_signature && now - last_raw < std::chrono::seconds(1)) return;
    last_raw_signature = signature;
    last_raw = now;
    const SampleGrid g = preview_grid();
    std::string out = "\0337";  // save cursor and attributes: ncurses must find them as it left them
    for (int r = 0; r < layout.rows; ++r) {
      out += fmt("\033[%d;%dH", area_row + layout.offset_row + r + 1, area_col + layout.offset_col + 1);
      out += render_row(g, r, color_mode);
    }
    if (vm.track()) {
      const msg::TrackMode m = vm.track()->value.mode;
      const char* sgr = m == msg::TrackMode::track ? "\033[1;30;42m" : m == msg::TrackMode::lost ? "\033[1;97;41m" : "\033[1;30;43m";
      out += fmt("\033[%d;%dH%s %s \033[0m", area_row + layout.offset_row + 1, area_col + layout.offset_col + 1, sgr,
                 mode_name(m));
    }
    out += "\0338";
    std::fwrite(out.data(), 1, out.size(), stdout);
    std::fflush(stdout);
  }

  void draw_bottom(Clock::time_point now) {
    (void)now;
    // Status line: the armed grasp decision first, then the newest command's outcome.
    if (const auto& a = vm.armed_grasp_decision()) {
      put(LINES - 2, 0, fmt(" %s grasp pose %u ?  y = send, any other key = cancel ", a->confirm ? "CONFIRM" : "REJECT",
                            a->pose_seq), COLS, COLOR_PAIR(kPairAlarm) | A_BOLD);
    } else if (const auto& o = vm.last_outcome()) {
      using K = CommandOutcome::Kind;
      const char* state = o->kind == K::waiting ? "waiting for ack" : o->kind == K::accepted ? "ACCEPTED"
                          : o->kind == K::refused ? "REFUSED" : o->kind == K::unanswered ? "NO ANSWER" : "NOT SENT";
      const int pair = o->kind == K::accepted ? kPairGreen : o->kind == K::waiting ? kPairCyan : kPairRed;
      put(LINES - 2, 0, fmt("#%llu %s: %s %s", static_cast<unsigned long long>(o->command_id), o->what.c_str(), state,
                            o->reason.c_str()), COLS, COLOR_PAIR(pair) | A_BOLD);
    }
    if (typing) {
      put(LINES - 1, 0, ":" + command_buffer, COLS, A_BOLD);
      move(LINES - 1, std::min(COLS - 1, static_cast<int>(command_buffer.size()) + 1));
      curs_set(1);
      return;
    }
    curs_set(0);
    const char* hints = roi.active() ? "ROI: arrows/hjkl move  HJKL resize  Enter send  Esc cancel  x E-STOP"
                                     : "x E-STOP  r ROI  e engage  d disengage  c/v grasp  m model  : cmd  h help  Q quit";
    put(LINES - 1, 0, hints, COLS, A_DIM);
  }
};

ConsoleView::ConsoleView(ViewModel& vm, EngineClient& client, ConsoleViewOptions options) {
  options.validate();
  impl_ = std::make_unique<Impl>(vm, client, options);
  std::setlocale(LC_ALL, "");
  initscr();
  cbreak();
  noecho();
  keypad(stdscr, TRUE);
  set_escdelay(25);
  curs_set(0);
  if (has_colors()) {
    start_color();
    use_default_colors();
    init_pair(kPairRed, COLOR_RED, -1);
    init_pair(kPairGreen, COLOR_GREEN, -1);
    init_pair(kPairYellow, COLOR_YELLOW, -1);
    init_pair(kPairCyan, COLOR_CYAN, -1);
    init_pair(kPairAlarm, COLOR_WHITE, COLOR_RED);
    init_pair(kPairOk, COLOR_BLACK, COLOR_GREEN);
    init_pair(kPairTitle, COLOR_BLACK, COLOR_CYAN);
  }
  impl_->color_mode = options.color_mode ? *options.color_mode
                                         : detect_color_mode(std::getenv("COLORTERM"), has_colors() ? COLORS : 0);
  mousemask(ALL_MOUSE_EVENTS | REPORT_MOUSE_POSITION, nullptr);
  mouseinterval(0);
  std::fputs("\033[?1002h", stdout);  // report motion while a button is down (drag)
  std::fflush(stdout);
  timeout(1000 / options.refresh_hz / 2);
}

ConsoleView::~ConsoleView() {
  std::fputs("\033[?1002l", stdout);
  std::fflush(stdout);
  endwin();
}

void ConsoleView::run(const std::atomic<bool>& stop) {
  auto& im = *impl_;
  const auto period = std::chrono::milliseconds(1000 / im.options.refresh_hz);
  auto next_draw = Clock::now();
  while (!stop && !im.quit) {
    // getch waits (half a period) for a key: that is the loop's pacing, no busy wait.
    const int ch = getch();
    const auto now = Clock::now();
    if (ch != ERR) {
      im.handle_key(ch, now);
      // Drain a burst (pasted text, mouse motion) before drawing.
      nodelay(stdscr, TRUE);
      for (int more = getch(); more != ERR && !im.quit; more = getch()) im.handle_key(more, Clock::now());
      timeout(static_cast<int>(period.count() / 2));
    }
    im.vm.apply(im.client.poll(std::chrono::milliseconds(0)), Clock::now());
    if (Clock::now() >= next_draw || ch != ERR) {
      im.draw(Clock::now());
      next_draw = Clock::now() + period;
    }
  }
}

}  // namespace superion::console
