// link_emulator: an impaired point-to-point link between two network namespaces, for the
// fault-injection tests. This machine's kernel has no sch_netem (tc netem), so the impairment is
// done in user space: a TUN device in each namespace, and this process forwarding every IP
// packet from one to the other after a fixed delay, dropping a given fraction at random.
//
//   link_emulator NS_A ADDR_A NS_B ADDR_B DEVICE_A DEVICE_B LOSS DELAY_MS SECONDS
//
// Runs as root for SECONDS (bounded, like every load loop of the tests), then removes nothing:
// the devices go with their namespaces, or when this process exits. Prints "ready" once the
// link is up, and the packet counts at the end.
#include <fcntl.h>
#include <linux/if.h>
#include <linux/if_tun.h>
#include <poll.h>
#include <sched.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <random>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

[[noreturn]] void die(const std::string& what) {
  std::fprintf(stderr, "link_emulator: %s: %s\n", what.c_str(), std::strerror(errno));
  std::exit(1);
}

// Opens a TUN device named `device` inside namespace `ns` (the device lives in the namespace of
// the thread that creates it; the descriptor keeps working after we switch back).
int open_tun_in(const std::string& ns, const std::string& device) {
  const int self = open("/proc/self/ns/net", O_RDONLY);
  const int target = open(("/var/run/netns/" + ns).c_str(), O_RDONLY);
  if (self < 0 || target < 0) die("cannot open the namespaces");
  if (setns(target, CLONE_NEWNET) != 0) die("setns " + ns);
  const int fd = open("/dev/net/tun", O_RDWR | O_NONBLOCK);
  if (fd < 0) die("/dev/net/tun");
  ifreq ifr{};
  ifr.ifr_flags = IFF_TUN | IFF_NO_PI;
  std::strncpy(ifr.ifr_name, device.c_str(), IFNAMSIZ - 1);
  if (ioctl(fd, TUNSETIFF, &ifr) != 0) die("TUNSETIFF " + device);
  if (setns(self, CLONE_NEWNET) != 0) die("setns back");
  close(self);
  close(target);
  return fd;
}

bool sh(const std::string& command) { return std::system((command + " >/dev/null 2>&1").c_str()) == 0; }

struct Packet {
  Clock::time_point due;
  int to = -1;
  std::vector<char> bytes;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 10) {
    std::fprintf(stderr, "usage: link_emulator NS_A ADDR_A NS_B ADDR_B DEVICE_A DEVICE_B LOSS DELAY_MS SECONDS\n");
    return 2;
  }
  const std::string ns[2] = {argv[1], argv[3]};
  const std::string addr[2] = {argv[2], argv[4]};
  const std::string dev[2] = {argv[5], argv[6]};
  const double loss = std::atof(argv[7]);
  const auto delay = std::chrono::milliseconds(std::atoi(argv[8]));
  const auto end = Clock::now() + std::chrono::seconds(std::atoi(argv[9]));
  if (loss < 0 || loss >= 1 || delay.count() < 0) {
    std::fprintf(stderr, "link_emulator: LOSS in [0, 1), DELAY_MS >= 0\n");
    return 2;
  }
  int fd[2];
  for (int i = 0; i < 2; ++i) {
    fd[i] = open_tun_in(ns[i], dev[i]);
    const std::string in = "ip -n " + ns[i] + " ";
    if (!sh(in + "addr add " + addr[i] + " peer " + addr[1 - i] + " dev " + dev[i]) ||
        !sh(in + "link set " + dev[i] + " up") || !sh(in + "link set lo up"))
      die("cannot configure " + dev[i] + " in " + ns[i]);
  }
  std::printf("ready\n");
  std::fflush(stdout);

  std::mt19937 random(12345);  // a fixed seed: the same run loses the same packets
  std::bernoulli_distribution lost(loss);
  std::deque<Packet> queue;  // due times grow: one fixed delay for every packet
  long forwarded = 0, dropped = 0;
  std::vector<char> buffer(65536);
  while (Clock::now() < end) {
    int wait_ms = 50;
    if (!queue.empty()) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(queue.front().due - Clock::now());
      wait_ms = static_cast<int>(std::max<long>(0, std::min<long>(50, left.count())));
    }
    pollfd p[2] = {{fd[0], POLLIN, 0}, {fd[1], POLLIN, 0}};
    poll(p, 2, wait_ms);
    for (int i = 0; i < 2; ++i) {
      if ((p[i].revents & POLLIN) == 0) continue;
      for (;;) {
        const ssize_t n = read(fd[i], buffer.data(), buffer.size());
        if (n <= 0) break;
        if (lost(random)) {
          ++dropped;
          continue;
        }
        queue.push_back({Clock::now() + delay, fd[1 - i], std::vector<char>(buffer.begin(), buffer.begin() + n)});
      }
    }
    const auto now = Clock::now();
    while (!queue.empty() && queue.front().due <= now) {
      const Packet& packet = queue.front();
      if (write(packet.to, packet.bytes.data(), packet.bytes.size()) > 0) ++forwarded;
      queue.pop_front();
    }
    // Bounded memory: a link holds at most ~10,000 packets in flight; beyond, it drops.
    while (queue.size() > 10000) {
      queue.pop_front();
      ++dropped;
    }
  }
  std::printf("forwarded %ld dropped %ld\n", forwarded, dropped);
  return 0;
}
