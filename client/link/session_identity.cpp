#include "client/link/session_identity.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <random>

namespace naoxcs::client {
namespace {

constexpr std::uint64_t kRestartAbove = std::uint64_t{1} << 62;

}  // namespace

std::uint64_t NewSessionId() {
  std::random_device device;
  for (;;) {
    const std::uint64_t id = (std::uint64_t{device()} << 32) ^ device();
    if (id != 0) return id;
  }
}

std::string SessionHolder(const std::string& role, std::uint64_t session_id) {
  std::array<char, 256> host{};
  if (gethostname(host.data(), host.size() - 1) != 0 || host[0] == '\0')
    host = {'h', 'o', 's', 't'};
  std::array<char, 24> hex{};
  std::snprintf(hex.data(), hex.size(), "%016llx", static_cast<unsigned long long>(session_id));
  return role + " on " + host.data() + " pid " + std::to_string(getpid()) + " session 0x" +
         hex.data();
}

std::uint64_t FirstCommandSeq(std::uint64_t last_state_seq, std::uint64_t last_frame_seq) {
  const std::uint64_t last = std::max(last_state_seq, last_frame_seq);
  return last >= kRestartAbove ? 1 : last + 1;
}

}  // namespace naoxcs::client
