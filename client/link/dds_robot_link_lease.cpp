// DdsRobotLink's lease: one controlling client per robot (see HeadServer and RobotLease).
#include <algorithm>

#include "client/link/dds_robot_link.hpp"
#include "common/log.hpp"

namespace naoxcs::client {

void DdsRobotLink::AcquireLease(std::chrono::milliseconds timeout) {
  if (holds_lease_) return;
  if (!lease_writer_) lease_writer_.emplace(partition_, lease_topic_);
  // Judge only statuses the server publishes after it saw the claim (it answers a claim at once).
  Drain();
  latest_status_.reset();
  lease_writer_->Write(msg::Lease{session_id_, holder_});
  std::string other;
  std::optional<msg::ServerStatus> verdict;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  // A holder that ended without withdrawing its claim (killed, or its last words lost on a lossy
  // link) keeps the lease until the server sees its claim's liveliness lapse; the server then
  // grants the oldest live claim. So a lease held by another is waited for that long, this
  // claim kept alive, before it counts as refused.
  constexpr auto kHolderGrace = 2 * dds::qos::kStatusLease + std::chrono::milliseconds(1000);
  std::optional<std::chrono::steady_clock::time_point> held_since;
  while (!verdict && !interrupted_.load() && std::chrono::steady_clock::now() < deadline) {
    Drain();
    const auto now = std::chrono::steady_clock::now();
    if (latest_status_ && latest_status_->lease_holder == holder_) {
      verdict = latest_status_;
      break;
    }
    if (latest_status_ && latest_status_->busy) {
      other = latest_status_->lease_holder;
      if (!held_since) held_since = now;
      if (now - *held_since >= kHolderGrace) {
        verdict = latest_status_;
        break;
      }
    }
    if (const std::string problem = ServerProblem(); !problem.empty()) {
      lease_writer_.reset();
      throw LinkError("naoxcs-server went away while taking the lease of '" + robot_ +
                      "': " + problem);
    }
    WaitOnce(held_since ? std::min(deadline, *held_since + kHolderGrace) : deadline);
  }
  if (verdict && verdict->lease_holder == holder_) {
    holds_lease_ = true;
    NAOXCS_LOG(kInfo, "holding the lease of robot '" << robot_ << "' as " << holder_);
    return;
  }
  // Withdraw the claim, so it is not granted later to a client that gave up.
  lease_writer_.reset();
  if (interrupted_.load())
    throw LinkError("interrupted while taking the lease of '" + robot_ + "'");
  if (!other.empty()) {
    throw LinkError("robot '" + robot_ + "' is controlled by " + other +
                    "; watch-only commands (observe, the console's view) still work");
  }
  throw LinkError("robot '" + robot_ + "' did not grant its lease within " +
                  std::to_string(timeout.count()) + " ms");
}

}  // namespace naoxcs::client
