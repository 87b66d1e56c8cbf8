#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "client/link/robot_link.hpp"
#include "common/dds/head_topics.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/partition.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/wait_set.hpp"
#include "common/dds/writer.hpp"

namespace naoxcs::client {

struct DdsLinkOptions {
  std::uint32_t domain_id = 0;
  /// How long the constructor waits for a naoxcs-server to appear.
  std::chrono::milliseconds connect_timeout{5000};
  /// Polled while connecting (every 50 ms at most); true ends the wait with LinkError, e.g. on
  /// Ctrl-C before Interrupt() can be reached.
  std::function<bool()> should_stop;
  /// The robot to talk to (its server's --robot-name); empty: the only one on the domain.
  std::string robot{};
  /// Who this client is, for the lease holder's description ("experiment", "console", ...).
  std::string role = "naoxcs-client";

  /// Throws std::invalid_argument naming every bad field: connect_timeout > 0.
  void Validate() const;
};

/// Counters of one link, for reports.
struct LinkCounters {
  std::uint64_t commands_sent = 0;
  std::uint64_t stale_frames = 0;       ///< frames that answered an older command, skipped
  std::uint64_t malformed_samples = 0;  ///< samples that did not decode
};

/// RobotLink over DDS to a naoxcs-server.
///
/// The constructor waits (bounded) until the server's writers and readers are matched in both
/// directions and its current head state has arrived, then numbers commands on from the last one
/// the server answered, so a frame left over from an earlier session can never pass as an answer.
/// While waiting for an answer the link watches the server: a lost match or an expired liveliness
/// lease on server_status ends the wait at once with LinkError, as does Interrupt().
///
/// Use from one thread; only Interrupt() may be called from another.
class DdsRobotLink final : public RobotLink {
 public:
  /// Throws LinkError when no server appears within options.connect_timeout.
  explicit DdsRobotLink(DdsLinkOptions options);

  StepResult Execute(msg::HeadCommand command, std::chrono::milliseconds timeout) override;
  std::optional<msg::CameraFrame> LatestFrame() override;
  void Say(const std::string& text) override;
  msg::ServerStatus RequestEnvironmentChange(msg::EnvironmentChange change,
                                             std::chrono::milliseconds timeout) override;
  std::optional<msg::ServerStatus> LatestStatus() override;
  /// False while a match is lost or the server_status liveliness lease has expired.
  bool ServerAlive() override { return ServerProblem().empty(); }

  /// Waits at most `timeout` for a server_status that satisfies `accept` (the newest one is
  /// checked first); std::nullopt if none did.
  std::optional<msg::ServerStatus> AwaitStatus(
      const std::function<bool(const msg::ServerStatus&)>& accept,
      std::chrono::milliseconds timeout);

  /// Takes the robot's lease (one controlling client per robot): claims it on naoxcs/lease and
  /// waits at most `timeout` until server_status names this session as the holder. Throws
  /// LinkError naming the holder when another client has it. Execute() calls it when the lease
  /// is not held yet, so a watch-only client (frames, state, status) never takes it.
  void AcquireLease(std::chrono::milliseconds timeout);
  bool holds_lease() const { return holds_lease_; }
  /// This link's session: random, non-zero, drawn when the link opened.
  std::uint64_t session_id() const { return session_id_; }
  /// The robot this link talks to.
  const std::string& robot_name() const { return robot_; }
  /// What this session announces as the lease holder.
  const std::string& holder() const { return holder_; }

  /// Makes a pending or later Execute()/RequestEnvironmentChange() throw LinkError("interrupted").
  void Interrupt();

  const LinkCounters& counters() const { return counters_; }

 private:
  void Drain();
  /// Empty while the server looks present; otherwise what is missing.
  std::string ServerProblem() const;
  void WaitOnce(std::chrono::steady_clock::time_point deadline);

  DdsLinkOptions options_;
  dds::Participant participant_;
  std::string robot_;
  dds::Partition partition_;
  dds::HeadTopics topics_;
  dds::Topic<msg::Lease> lease_topic_;
  std::optional<dds::Writer<msg::Lease>> lease_writer_;
  dds::Reader<msg::CameraFrame> camera_reader_;
  dds::Reader<msg::HeadState> state_reader_;
  dds::Reader<msg::ServerStatus> status_reader_;
  dds::Writer<msg::HeadCommand> command_writer_;
  dds::Writer<msg::Speech> speech_writer_;
  dds::Writer<msg::EnvironmentChange> change_writer_;
  dds::ReadCondition camera_ready_;
  dds::ReadCondition state_ready_;
  dds::ReadCondition status_ready_;
  dds::GuardCondition interrupt_;
  dds::WaitSet wait_set_;

  std::atomic<bool> interrupted_{false};
  std::uint64_t session_id_;
  std::string holder_;
  bool holds_lease_ = false;
  std::uint64_t next_command_seq_ = 1;
  std::uint64_t next_speech_seq_ = 1;
  std::uint64_t next_change_seq_ = 1;
  std::uint64_t incarnation_ = 0;  ///< server_status.incarnation seen at the handshake
  std::optional<msg::CameraFrame> latest_frame_;
  std::optional<msg::HeadState> latest_state_;
  std::optional<msg::ServerStatus> latest_status_;
  LinkCounters counters_;
};

}  // namespace naoxcs::client
