#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "common/messages.hpp"

namespace naoxcs::server {

/// Who controls the robot: at most one session at a time. DDS-free; HeadServer feeds it the
/// lease claims (naoxcs/lease) whose writers are alive.
///
/// The holder keeps the lease while its claim lives (its writer is alive: DDS liveliness ends the
/// claim of a client that died within the lease period). A free lease goes to the claim that was
/// seen first; the others wait and are told who holds it (ServerStatus::lease_holder).
class RobotLease {
 public:
  /// Updates the holder from the claims alive now; true when the holder changed.
  bool Update(const std::vector<msg::Lease>& alive);

  bool busy() const { return holder_session_ != 0; }
  /// The holder's session id, 0 when free.
  std::uint64_t holder_session() const { return holder_session_; }
  /// The holder's description, empty when free.
  const std::string& holder() const { return holder_; }
  /// Claims alive at the last Update(), the holder's included.
  std::size_t claims() const { return first_seen_.size(); }

 private:
  std::uint64_t holder_session_ = 0;
  std::string holder_;
  std::uint64_t next_order_ = 0;
  std::map<std::uint64_t, std::uint64_t> first_seen_;  ///< session -> order of arrival
};

}  // namespace naoxcs::server
