#pragma once
// Two network namespaces joined by a veth pair, made by the test and removed after it: the
// vehicle side (simulator + engine) and the operator side (console, recorder). An impaired link
// (loss, delay) is a pair of TUN devices joined by link_emulator instead, because this kernel
// has no sch_netem for `tc qdisc ... netem`. Each side gets a
// Cyclone DDS profile bound to its veth end, multicast off, unicast discovery to the two
// addresses only, so no DDS traffic leaves the pair. Needs root (CAP_NET_ADMIN); available()
// says why not otherwise, and the tests skip.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "child_process.h"

namespace superion::testing {

class NetnsPair {
 public:
  enum Side { vehicle = 0, op = 1 };

  // An impaired link: every packet delayed by delay_ms, a fraction `loss` dropped at random.
  struct Impairment {
    double loss = 0;
    int delay_ms = 0;
    std::string emulator;  // path of link_emulator
  };

  // tag: a short unique id (digits/letters), so that parallel tests never share names.
  // Without an impairment the link is a veth pair.
  NetnsPair(const std::string& tag, int subnet, const Impairment* impaired = nullptr) : tag_(tag) {
    ns_[0] = "supv" + tag;
    ns_[1] = "supo" + tag;
    dev_[0] = "sv" + tag;
    dev_[1] = "so" + tag;
    ip_[0] = "10.231." + std::to_string(subnet) + ".1";
    ip_[1] = "10.231." + std::to_string(subnet) + ".2";
    dir_ = std::filesystem::temp_directory_path() / ("superion-netns-" + tag);
    if (geteuid() != 0) {
      why_ = "needs root for network namespaces";
      return;
    }
    remove();  // leftovers of a crashed run
    std::vector<std::string> setup = {"ip netns add " + ns_[0], "ip netns add " + ns_[1]};
    if (impaired == nullptr) {
      setup.insert(setup.end(), {
        "ip link add " + dev_[0] + " netns " + ns_[0] + " type veth peer name " + dev_[1] + " netns " + ns_[1],
        "ip -n " + ns_[0] + " addr add " + ip_[0] + "/30 dev " + dev_[0],
        "ip -n " + ns_[1] + " addr add " + ip_[1] + "/30 dev " + dev_[1],
        "ip -n " + ns_[0] + " link set lo up",
        "ip -n " + ns_[1] + " link set lo up",
        "ip -n " + ns_[0] + " link set " + dev_[0] + " up",
        "ip -n " + ns_[1] + " link set " + dev_[1] + " up"});
    }
    for (const auto& c : setup) {
      if (!sh(c)) {
        why_ = "cannot make the namespaces: '" + c + "' failed";
        remove();
        return;
      }
    }
    if (impaired != nullptr) {
      emulator_ = std::make_unique<ChildProcess>(std::vector<std::string>{
          impaired->emulator, ns_[0], ip_[0], ns_[1], ip_[1], dev_[0], dev_[1], std::to_string(impaired->loss),
          std::to_string(impaired->delay_ms), "600"});
      if (!emulator_->wait_for_line("ready", std::chrono::seconds(10))) {
        why_ = "link_emulator did not start: " + emulator_->output();
        emulator_.reset();
        remove();
        return;
      }
    }
    std::filesystem::create_directories(dir_);
    for (int s = 0; s < 2; ++s) write_profile(static_cast<Side>(s));
    ok_ = true;
  }
  ~NetnsPair() {
    emulator_.reset();
    remove();
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  NetnsPair(const NetnsPair&) = delete;
  NetnsPair& operator=(const NetnsPair&) = delete;

  [[nodiscard]] bool available() const { return ok_; }
  [[nodiscard]] const std::string& why_not() const { return why_; }
  [[nodiscard]] const std::string& address(Side s) const { return ip_[s]; }

  // The command line that runs argv on that side with its DDS profile.
  [[nodiscard]] std::vector<std::string> on(Side s, std::vector<std::string> argv) const {
    std::vector<std::string> full = {"/usr/sbin/ip", "netns", "exec", ns_[s], "/usr/bin/env",
                                     "CYCLONEDDS_URI=file://" + (dir_ / profile_name(s)).string()};
    full.insert(full.end(), argv.begin(), argv.end());
    return full;
  }

  // Cuts or restores the link (the operator side's end goes down: both ends lose carrier).
  bool set_link(bool up) const { return sh("ip -n " + ns_[1] + " link set " + dev_[1] + (up ? " up" : " down")); }

 private:
  static bool sh(const std::string& command) {
    const int rc = std::system((command + " >/dev/null 2>&1").c_str());
    return rc != -1 && WIFEXITED(rc) && WEXITSTATUS(rc) == 0;
  }
  static std::string profile_name(Side s) { return s == vehicle ? "vehicle.xml" : "operator.xml"; }

  void write_profile(Side s) const {
    std::ofstream f(dir_ / profile_name(s));
    f << "<CycloneDDS xmlns=\"https://cdds.io/config\"><Domain id=\"any\">"
      << "<General><Interfaces><NetworkInterface name=\"" << dev_[s] << "\"/></Interfaces>"
      << "<AllowMulticast>false</AllowMulticast></General>"
      << "<Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>30</MaxAutoParticipantIndex>"
      << "<Peers><Peer address=\"" << ip_[0] << "\"/><Peer address=\"" << ip_[1] << "\"/></Peers></Discovery>"
      << "</Domain></CycloneDDS>\n";
  }

  void remove() const {
    sh("ip netns del " + ns_[0]);  // deleting a namespace deletes its veth end and the peer
    sh("ip netns del " + ns_[1]);
  }

  std::string tag_;
  std::string ns_[2], dev_[2], ip_[2];
  std::filesystem::path dir_;
  bool ok_ = false;
  std::string why_;
  std::unique_ptr<ChildProcess> emulator_;
};

}  // namespace superion::testing
