#pragma once

#include <chrono>
#include <cstdint>
#include <map>

#include "common/messages.hpp"

namespace naoxcs::server {

/// Bounds of what a controlling client may send.
struct AdmissionOptions {
  /// Sustained head commands per second; a lockstep client sends one per answer, so only a flood
  /// reaches it.
  double max_commands_per_s = 5000.0;
  /// Commands admitted at once beyond the sustained rate.
  double burst = 50.0;

  /// Throws std::invalid_argument naming every bad field: both finite and > 0, burst >= 1.
  void Validate() const;
};

/// Why a head command was or was not let through to the executor.
enum class Admission { kAdmitted, kNotLeaseHolder, kOutOfOrder, kRateLimited };

/// The gate in front of CommandExecutor on DDS: only the lease holder's session may command, its
/// seqs must increase (a replayed or old command is refused), and the command rate is bounded by
/// a token bucket. Refused commands are counted, never executed and never answered, so they
/// cannot disturb the holder's lockstep. DDS-free; one thread.
class CommandAdmission {
 public:
  explicit CommandAdmission(AdmissionOptions options = {});

  /// Judges `command` arriving at `now` while `holder_session` holds the lease (0: nobody).
  Admission Admit(const msg::HeadCommand& command, std::uint64_t holder_session,
                  std::chrono::steady_clock::time_point now);

  /// Adds the refusal counters to `status`.
  void Report(msg::ServerStatus& status) const;

 private:
  AdmissionOptions options_;
  double tokens_;
  std::chrono::steady_clock::time_point last_refill_{};
  std::map<std::uint64_t, std::uint64_t> last_seq_;  ///< per session that held the lease
  std::uint64_t unleased_ = 0;
  std::uint64_t out_of_order_ = 0;
  std::uint64_t rate_limited_ = 0;
};

}  // namespace naoxcs::server
