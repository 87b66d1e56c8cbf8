#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>

#include "common/dds/head_topics.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/reader.hpp"
#include "common/dds/wait_set.hpp"
#include "common/dds/writer.hpp"
#include "common/messages.hpp"
#include "server/command_executor.hpp"
#include "server/robot_backend.hpp"

namespace naoxcs::server {

struct HeadServerOptions {
  std::uint32_t domain_id = 0;
  /// server_status is republished at least this often (and whenever a counter changes).
  std::chrono::milliseconds status_period{250};
  ExecutorOptions executor;

  /// Throws std::invalid_argument naming every bad field: status_period > 0 (a zero period would
  /// republish in a busy loop) and the executor's fields.
  void Validate() const;
};

/// The robot side of naoxcs on DDS: owns a RobotBackend and its lifecycle, subscribes
/// head_command, speech and environment_change, and publishes camera, head_state and
/// server_status. Commands go through CommandExecutor, so every command is answered with a head
/// state and a frame tagged with its seq, rejected ones included. Messages that cannot be decoded
/// are counted in server_status.malformed_messages.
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

  std::unique_ptr<RobotBackend> backend_;
  HeadServerOptions options_;
  CommandExecutor executor_;

  dds::Participant participant_;
  dds::HeadTopics topics_;
  dds::Writer<msg::CameraFrame> camera_writer_;
  dds::Writer<msg::HeadState> state_writer_;
  dds::Writer<msg::ServerStatus> status_writer_;
  dds::Reader<msg::HeadCommand> command_reader_;
  dds::Reader<msg::Speech> speech_reader_;
  dds::Reader<msg::EnvironmentChange> change_reader_;
  dds::ReadCondition command_ready_;
  dds::ReadCondition speech_ready_;
  dds::ReadCondition change_ready_;
  dds::GuardCondition stop_;
  dds::WaitSet wait_set_;

  std::atomic<bool> stop_requested_{false};
  bool ran_ = false;
  /// Random, non-zero, drawn at construction; published in every server_status.
  const std::uint64_t incarnation_;
  mutable std::mutex status_mutex_;
  msg::ServerStatus published_status_;
};

}  // namespace naoxcs::server
