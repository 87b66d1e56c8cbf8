#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include "common/dds/head_topics.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/partition.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/wait_set.hpp"
#include "common/dds/writer.hpp"
#include "common/messages.hpp"
#include "server/command_admission.hpp"
#include "server/command_executor.hpp"
#include "server/robot_backend.hpp"
#include "server/robot_lease.hpp"

namespace naoxcs::server {

struct HeadServerOptions {
  std::uint32_t domain_id = 0;
  /// server_status is republished at least this often (and whenever a counter changes).
  std::chrono::milliseconds status_period{250};
  ExecutorOptions executor;
  /// The robot's name on the domain (its topics' DDS partition); empty: DefaultRobotName().
  std::string robot_name;
  /// The scenario the backend started with, announced in server_status (sim).
  std::string scenario;
  /// Lease, sequence and rate checks of head commands.
  AdmissionOptions admission;
  /// Longest speech text accepted; longer ones are dropped and counted.
  std::size_t max_text_bytes = 1000;

  /// Throws std::invalid_argument naming every bad field: status_period > 0 (a zero period would
  /// republish in a busy loop), robot_name (ValidateRobotName), max_text_bytes > 0, and the
  /// executor's and admission's fields.
  void Validate() const;
};

/// The robot side of naoxcs on DDS: owns a RobotBackend and its lifecycle, subscribes
/// head_command, speech and environment_change, and publishes camera, head_state and
/// server_status. Commands go through CommandExecutor, so every command is answered with a head
/// state and a frame tagged with its seq, rejected ones included. Messages that cannot be decoded
/// are counted in server_status.malformed_messages.
///
/// Every topic lives in the robot's DDS partition (dds::RobotPartition), and server_status is
/// also published in the directory partition for clients that look for robots. Only the session
/// that holds the lease (naoxcs/lease, RobotLease) may move the head: other sessions' commands,
/// old seqs and a flood beyond the rate bound are dropped unanswered and counted
/// (CommandAdmission).
class HeadServer final {
 public:
  /// Creates every DDS entity; the backend is started by Run().
  HeadServer(std::unique_ptr<RobotBackend> backend, HeadServerOptions options);
  ~HeadServer();
  HeadServer(const HeadServer&) = delete;
  HeadServer& operator=(const HeadServer&) = delete;

  /// Starts the backend, serves until RequestStop(), then stops the backend. Call once.
  void Run();

  /// Makes Run() return soon. Safe from any thread, e.g. a signal-handling one.
  void RequestStop();

  /// A snapshot of the counters (thread-safe).
  msg::ServerStatus status() const;

 private:
  void ServeCommands();
  void ServeSpeech();
  void ServeEnvironmentChanges();
  void Publish(const CommandOutcome& outcome);
  void PublishStatus();
  void UpdateLease();

  std::unique_ptr<RobotBackend> backend_;
  HeadServerOptions options_;
  CommandExecutor executor_;

  dds::Participant participant_;
  dds::Partition partition_;
  dds::Partition directory_;
  dds::HeadTopics topics_;
  dds::Topic<msg::Lease> lease_topic_;
  dds::Writer<msg::CameraFrame> camera_writer_;
  dds::Writer<msg::HeadState> state_writer_;
  dds::Writer<msg::ServerStatus> status_writer_;
  dds::Writer<msg::ServerStatus> directory_writer_;
  dds::Reader<msg::Lease> lease_reader_;
  dds::Reader<msg::HeadCommand> command_reader_;
  dds::Reader<msg::Speech> speech_reader_;
  dds::Reader<msg::EnvironmentChange> change_reader_;
  dds::ReadCondition command_ready_;
  dds::ReadCondition speech_ready_;
  dds::ReadCondition change_ready_;
  dds::ReadCondition lease_changed_;
  dds::GuardCondition stop_;
  dds::WaitSet wait_set_;

  std::atomic<bool> stop_requested_{false};
  bool ran_ = false;
  /// Random, non-zero, drawn at construction; published in every server_status.
  const std::uint64_t incarnation_;
  mutable std::mutex status_mutex_;
  msg::ServerStatus published_status_;
  RobotLease lease_;
  CommandAdmission admission_;
  std::string scenario_;
  std::string host_;
  std::uint64_t texts_too_long_ = 0;
};

}  // namespace naoxcs::server
