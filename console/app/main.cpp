// superion-console: the operator's terminal console. Joins the DDS domain through
// transport::Participant, shows the engines' state and sends the operator's commands.
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>

#include "superion/console/batch_session.h"
#include "superion/console/console_view.h"
#include "superion/console/dds_engine_client.h"
#include "superion/transport/dds_config.h"
#include "superion/transport/participant.h"

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }
}  // namespace

int main(int argc, char** argv) {
  using namespace superion;
  CLI::App app{"superion-console: terminal operator console (live view, ROI, IBVS, grasp confirmation)"};
  int domain = -1;
  std::string colour = "auto", camera_size = "640x480", issuer;
  console::ViewModelConfig vm_config;
  console::ConsoleViewOptions view_options;
  app.add_option("-d,--domain", domain, "DDS domain id (default: SUPERION_DOMAIN_ID, else 0)")->check(CLI::Range(0, 232));
  app.add_option("--color", colour, "preview colours")->check(CLI::IsMember({"auto", "truecolor", "256", "plain"}));
  app.add_option("--camera-size", camera_size,
                 "full camera frame WxH a preview ROI is scaled to until a track state tells the real size");
  app.add_option("--issuer", issuer, "issuer name on commands (default: console-<host>-<pid>)");
  app.add_option("--link-timeout-ms", vm_config.link_timeout_ms, "heartbeat age after which a link is LOST");
  app.add_option("--refresh-hz", view_options.refresh_hz, "screen refresh rate");
  app.add_option("--max-linear-mps", view_options.max_linear_mps, "full scale of the linear velocity bars");
  app.add_option("--max-angular-radps", view_options.max_angular_radps, "full scale of the angular velocity bars");
  bool batch = false;
  std::string expect = "auv";
  console::BatchOptions batch_options;
  app.add_flag("--batch", batch,
               "no terminal UI: commands one per line on stdin (the : language, plus yes/no), JSON lines on stdout");
  app.add_option("--status-hz", batch_options.status_hz, "--batch: status lines a second (0: none)");
  app.add_option("--expect", expect, "--batch: the vehicles whose states make the picture complete")
      ->check(CLI::IsMember({"auv", "hrov", "both"}));
  app.add_flag("--exit-at-eof", batch_options.exit_at_end_of_input, "--batch: stop when stdin ends");
  CLI11_PARSE(app, argc, argv);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    if (const auto x = camera_size.find('x'); x != std::string::npos) {
      vm_config.camera_width_px = std::stoi(camera_size.substr(0, x));
      vm_config.camera_height_px = std::stoi(camera_size.substr(x + 1));
    } else if (camera_size != "0") {
      throw std::invalid_argument("--camera-size must be WxH (e.g. 640x480) or 0 for unknown");
    }
    if (issuer.empty()) {
      char host[64] = {};
      gethostname(host, sizeof host - 1);
      issuer = "console-" + std::string(host) + "-" + std::to_string(getpid());
    }
    vm_config.issuer = issuer.substr(0, superion::msg::kMaxIdLength);
    if (colour == "truecolor") view_options.color_mode = console::ColorMode::truecolor;
    if (colour == "256") view_options.color_mode = console::ColorMode::palette256;
    if (colour == "plain") view_options.color_mode = console::ColorMode::plain;
    if (domain < 0) domain = transport::default_domain_id();
    view_options.validate();
    transport::Participant participant(domain, "superion-console");
    console::DdsEngineClient client(participant);
    console::ViewModel view_model(client, vm_config);
    view_model.add_log(console::Severity::info,
                       "console " + vm_config.issuer + " on DDS domain " + std::to_string(domain) + "; h for help",
                       console::Clock::now());
    if (batch) {
      batch_options.expect_auv = expect != "hrov";
      batch_options.expect_hrov = expect != "auv";
      return console::run_batch(view_model, client, STDIN_FILENO, std::cout, batch_options, g_stop);
    }
    console::ConsoleView view(view_model, client, view_options);
    view.run(g_stop);
  } catch (const std::exception& e) {
    std::cerr << "superion-console: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
