#include "server/robot_lease.hpp"

#include <set>

namespace naoxcs::server {

bool RobotLease::Update(const std::vector<msg::Lease>& alive) {
  std::set<std::uint64_t> live;
  for (const msg::Lease& claim : alive) {
    if (claim.session_id == 0) continue;  // 0 is never a session
    live.insert(claim.session_id);
    if (!first_seen_.contains(claim.session_id)) first_seen_[claim.session_id] = next_order_++;
  }
  std::erase_if(first_seen_, [&](const auto& entry) { return !live.contains(entry.first); });
  if (holder_session_ != 0 && live.contains(holder_session_)) return false;

  const std::uint64_t before = holder_session_;
  holder_session_ = 0;
  holder_.clear();
  std::uint64_t best = 0;
  for (const msg::Lease& claim : alive) {
    if (claim.session_id == 0) continue;
    const std::uint64_t order = first_seen_.at(claim.session_id);
    if (holder_session_ == 0 || order < best) {
      holder_session_ = claim.session_id;
      holder_ = claim.holder;
      best = order;
    }
  }
  return holder_session_ != before;
}

}  // namespace naoxcs::server
