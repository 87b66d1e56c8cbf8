#include "server/command_admission.hpp"

#include <algorithm>

#include "common/config_checker.hpp"

namespace naoxcs::server {
namespace {

// Sessions remembered for their last seq; the oldest are forgotten beyond this.
constexpr std::size_t kMaxSessions = 64;

}  // namespace

void AdmissionOptions::Validate() const {
  ConfigChecker check;
  check.AtLeast("max_commands_per_s", max_commands_per_s, 0, true);
  check.AtLeast("command_burst", burst, 1);
  check.ThrowIfAny("invalid command admission options");
}

CommandAdmission::CommandAdmission(AdmissionOptions options)
    : options_(options), tokens_(options.burst) {
  options_.Validate();
}

Admission CommandAdmission::Admit(const msg::HeadCommand& command, std::uint64_t holder_session,
                                  std::chrono::steady_clock::time_point now) {
  if (holder_session == 0 || command.session_id != holder_session) {
    ++unleased_;
    return Admission::kNotLeaseHolder;
  }
  auto [it, fresh] = last_seq_.try_emplace(command.session_id, 0);
  if (!fresh && command.seq <= it->second) {
    ++out_of_order_;
    return Admission::kOutOfOrder;
  }
  if (last_refill_ != std::chrono::steady_clock::time_point{}) {
    const double elapsed_s = std::chrono::duration<double>(now - last_refill_).count();
    tokens_ = std::min(options_.burst, tokens_ + elapsed_s * options_.max_commands_per_s);
  }
  last_refill_ = now;
  if (tokens_ < 1.0) {
    ++rate_limited_;
    return Admission::kRateLimited;
  }
  tokens_ -= 1.0;
  it->second = command.seq;
  if (last_seq_.size() > kMaxSessions) {
    // Forget some other session; the holder's entry is the one just used.
    for (auto other = last_seq_.begin(); other != last_seq_.end(); ++other) {
      if (other->first != command.session_id) {
        last_seq_.erase(other);
        break;
      }
    }
  }
  return Admission::kAdmitted;
}

void CommandAdmission::Report(msg::ServerStatus& status) const {
  status.commands_unleased = unleased_;
  status.commands_out_of_order = out_of_order_;
  status.commands_rate_limited = rate_limited_;
}

}  // namespace naoxcs::server
