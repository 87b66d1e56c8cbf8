// frame_relay: a test tool that joins two network interfaces the way a poor link would. It
// forwards every Ethernet frame read on one interface (AF_PACKET) out of the other, after a delay
// with jitter, letting a share of frames skip the delay (so they overtake the others: reordering),
// dropping a share of IPv4 frames (loss; ARP is spared so addresses stay resolved), and dropping
// everything for --outage-ms after each SIGUSR1 (a cut link). It runs in a network namespace the
// test created, between two veth ends. With --mark-frames N it says so on stderr once it has
// read N frames, so a test can act (cut the link, kill the server) in the middle of a run. It is
// bounded: it exits after --max-seconds or
// --max-frames, whichever comes first. On exit it prints its counters as one JSON line.
#include <arpa/inet.h>
#include <linux/if_packet.h>
#include <net/ethernet.h>
#include <net/if.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

std::atomic<int> outages_requested{0};
std::atomic<bool> stop_requested{false};

extern "C" void OnOutage(int) {
  outages_requested.fetch_add(1);
}
extern "C" void OnStop(int) {
  stop_requested.store(true);
}

struct Options {
  std::string a, b;
  double delay_ms = 0, jitter_ms = 0, reorder = 0, loss = 0;
  double outage_ms = 5000;
  double max_seconds = 120;
  std::uint64_t max_frames = 2'000'000;
  std::uint64_t mark_frames = 0;
  std::uint64_t seed = 1;
};

int OpenOn(const std::string& interface) {
  const unsigned index = ::if_nametoindex(interface.c_str());
  if (index == 0) throw std::runtime_error("no interface " + interface);
  const int fd = ::socket(AF_PACKET, SOCK_RAW, htons(ETH_P_ALL));
  if (fd < 0) throw std::runtime_error("socket(AF_PACKET): " + std::string(std::strerror(errno)));
  sockaddr_ll address{};
  address.sll_family = AF_PACKET;
  address.sll_protocol = htons(ETH_P_ALL);
  address.sll_ifindex = static_cast<int>(index);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    throw std::runtime_error("bind " + interface + ": " + std::strerror(errno));
  }
  const int one = 1;
  ::setsockopt(fd, SOL_PACKET, PACKET_IGNORE_OUTGOING, &one, sizeof one);
  const int buffer = 4 << 20;
  ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &buffer, sizeof buffer);
  ::setsockopt(fd, SOL_SOCKET, SO_SNDBUF, &buffer, sizeof buffer);
  return fd;
}

bool IsIpv4(const std::vector<std::uint8_t>& frame) {
  return frame.size() >= 34 && frame[12] == 0x08 && frame[13] == 0x00;
}

// The sending host's veth leaves UDP checksums to "hardware" that a frame read here never passed;
// IPv4 lets a datagram go without one (0), which the receiving host then accepts.
void DropUdpChecksum(std::vector<std::uint8_t>& frame) {
  if (!IsIpv4(frame) || frame[23] != IPPROTO_UDP) return;
  const std::size_t header = std::size_t(frame[14] & 0x0f) * 4;
  const bool first_fragment = ((frame[20] & 0x1f) | frame[21]) == 0;
  if (!first_fragment || frame.size() < 14 + header + 8) return;
  frame[14 + header + 6] = 0;
  frame[14 + header + 7] = 0;
}

struct Counters {
  std::uint64_t read = 0, forwarded = 0, lost = 0, cut = 0, overtaking = 0, outages = 0;
};

int Relay(const Options& options) {
  const int fds[2] = {OpenOn(options.a), OpenOn(options.b)};
  std::mt19937_64 random(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // Frames waiting for their time, in release order; the sequence keeps equal times in order.
  std::map<std::pair<Clock::time_point, std::uint64_t>, std::pair<int, std::vector<std::uint8_t>>>
      queue;
  std::uint64_t sequence = 0;
  Counters counters;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(options.max_seconds));
  auto outage_until = Clock::time_point::min();
  int outages_seen = 0;
  std::fprintf(stderr, "frame_relay: ready between %s and %s\n", options.a.c_str(),
               options.b.c_str());
  std::vector<std::uint8_t> buffer(65536 + 64);
  const auto ms = [](double v) {
    return std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double, std::milli>(v));
  };
  int code = 0;
  while (!stop_requested.load()) {
    auto now = Clock::now();
    if (now >= deadline) {
      std::fprintf(stderr, "frame_relay: --max-seconds reached\n");
      code = 3;
      break;
    }
    if (counters.read >= options.max_frames) {
      std::fprintf(stderr, "frame_relay: --max-frames reached\n");
      code = 3;
      break;
    }
    if (const int requested = outages_requested.load(); requested != outages_seen) {
      outages_seen = requested;
      outage_until = now + ms(options.outage_ms);
      ++counters.outages;
      std::fprintf(stderr, "frame_relay: link cut for %.0f ms\n", options.outage_ms);
    }
    while (!queue.empty() && queue.begin()->first.first <= now) {
      auto& [out, frame] = queue.begin()->second;
      if (::send(out, frame.data(), frame.size(), 0) >= 0) ++counters.forwarded;
      queue.erase(queue.begin());
    }
    auto wake = now + std::chrono::milliseconds(5);
    if (!queue.empty()) wake = std::min(wake, queue.begin()->first.first);
    const int timeout_ms = static_cast<int>(std::max<long long>(
        0, std::chrono::duration_cast<std::chrono::milliseconds>(wake - now).count()));
    pollfd polls[2] = {{fds[0], POLLIN, 0}, {fds[1], POLLIN, 0}};
    if (::poll(polls, 2, timeout_ms) <= 0) continue;
    now = Clock::now();
    for (int side = 0; side < 2; ++side) {
      if ((polls[side].revents & POLLIN) == 0) continue;
      sockaddr_ll from{};
      socklen_t from_size = sizeof from;
      const ssize_t n = ::recvfrom(fds[side], buffer.data(), buffer.size(), MSG_DONTWAIT,
                                   reinterpret_cast<sockaddr*>(&from), &from_size);
      if (n <= 0 || from.sll_pkttype == PACKET_OUTGOING) continue;
      if (++counters.read == options.mark_frames) {
        std::fprintf(stderr, "frame_relay: mark: %llu frames read\n",
                     static_cast<unsigned long long>(counters.read));
      }
      std::vector<std::uint8_t> frame(buffer.begin(), buffer.begin() + n);
      if (now < outage_until) {
        ++counters.cut;
        continue;
      }
      if (IsIpv4(frame) && unit(random) < options.loss) {
        ++counters.lost;
        continue;
      }
      double delay = options.delay_ms;
      if (options.reorder > 0 && unit(random) < options.reorder) {
        delay = 0;
        ++counters.overtaking;
      } else if (options.jitter_ms > 0) {
        delay = std::max(0.0, delay + options.jitter_ms * (2 * unit(random) - 1));
      }
      DropUdpChecksum(frame);
      queue.emplace(std::make_pair(now + ms(delay), sequence++),
                    std::make_pair(fds[1 - side], std::move(frame)));
    }
  }
  std::printf(
      "{\"read\": %llu, \"forwarded\": %llu, \"lost\": %llu, \"cut\": %llu, \"overtaking\": "
      "%llu, \"outages\": %llu}\n",
      static_cast<unsigned long long>(counters.read),
      static_cast<unsigned long long>(counters.forwarded),
      static_cast<unsigned long long>(counters.lost), static_cast<unsigned long long>(counters.cut),
      static_cast<unsigned long long>(counters.overtaking),
      static_cast<unsigned long long>(counters.outages));
  ::close(fds[0]);
  ::close(fds[1]);
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App app(
      "frame_relay: forwards frames between two interfaces, delayed, reordered, lost "
      "and cut as asked (a test tool)");
  app.add_option("--a", options.a, "one interface")->required();
  app.add_option("--b", options.b, "the other interface")->required();
  app.add_option("--delay-ms", options.delay_ms, "delay each way")->check(CLI::Range(0.0, 5000.0));
  app.add_option("--jitter-ms", options.jitter_ms, "uniform +- jitter on the delay")
      ->check(CLI::Range(0.0, 5000.0));
  app.add_option("--reorder", options.reorder, "share of frames sent at once, overtaking")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--loss", options.loss, "share of IPv4 frames dropped")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--outage-ms", options.outage_ms, "how long SIGUSR1 cuts the link")
      ->check(CLI::Range(0.0, 600000.0));
  app.add_option("--max-seconds", options.max_seconds, "exit after this long")
      ->check(CLI::Range(0.1, 3600.0));
  app.add_option("--max-frames", options.max_frames, "exit after reading this many frames");
  app.add_option("--mark-frames", options.mark_frames, "say 'mark' after reading this many");
  app.add_option("--seed", options.seed, "seed of the loss and jitter draws");
  CLI11_PARSE(app, argc, argv);
  struct sigaction action {};
  action.sa_handler = OnOutage;
  ::sigaction(SIGUSR1, &action, nullptr);
  action.sa_handler = OnStop;
  ::sigaction(SIGTERM, &action, nullptr);
  ::sigaction(SIGINT, &action, nullptr);
  try {
    return Relay(options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "frame_relay: %s\n", e.what());
    return 1;
  }
}
