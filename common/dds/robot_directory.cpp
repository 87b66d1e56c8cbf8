#include "common/dds/robot_directory.hpp"

#include <thread>

namespace naoxcs::dds {
namespace {

// The reader keeps every server's latest status (the topic is keyless, so keep-last 1 would
// hold one sample for all servers together).
Qos DirectoryQos() {
  Qos q = qos::Status();
  dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, 256);
  return q;
}

constexpr std::chrono::milliseconds kPoll{20};

}  // namespace

RobotDirectory::RobotDirectory(const Participant& participant)
    : partition_(participant, kDirectoryPartition),
      topic_(participant),
      reader_(partition_, topic_, DirectoryQos()) {}

void RobotDirectory::Poll() {
  const auto now = std::chrono::steady_clock::now();
  for (msg::ServerStatus& status : reader_.Take().samples) {
    if (status.robot_name.empty()) continue;
    std::string name = status.robot_name;  // the right side is evaluated first
    robots_[std::move(name)] = Entry{std::move(status), now};
  }
  std::erase_if(
      robots_, [&](const auto& entry) { return now - entry.second.heard > 2 * qos::kStatusLease; });
}

std::vector<msg::ServerStatus> RobotDirectory::Present() {
  Poll();
  std::vector<msg::ServerStatus> present;
  for (const auto& [name, entry] : robots_) present.push_back(entry.status);
  return present;
}

std::vector<msg::ServerStatus> RobotDirectory::Discover(std::chrono::milliseconds settle,
                                                        std::chrono::milliseconds timeout) {
  const auto start = std::chrono::steady_clock::now();
  for (;;) {
    Poll();
    const auto elapsed = std::chrono::steady_clock::now() - start;
    const bool all_heard = !robots_.empty() && robots_.size() >= reader_.matched();
    if ((all_heard && elapsed >= settle) || elapsed >= timeout) return Present();
    std::this_thread::sleep_for(kPoll);
  }
}

std::optional<msg::ServerStatus> RobotDirectory::Find(const std::string& name,
                                                      std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    Poll();
    if (const auto it = robots_.find(name); it != robots_.end()) return it->second.status;
    if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    std::this_thread::sleep_for(kPoll);
  }
}

std::string DescribeRobots(const std::vector<msg::ServerStatus>& robots, std::uint32_t domain) {
  std::string text = std::to_string(robots.size()) + (robots.size() == 1 ? " robot" : " robots") +
                     " on domain " + std::to_string(domain);
  for (std::size_t i = 0; i < robots.size(); ++i) {
    text += (i == 0 ? ": " : ", ") + robots[i].robot_name + " (" + robots[i].backend + ")";
  }
  return text;
}

}  // namespace naoxcs::dds
