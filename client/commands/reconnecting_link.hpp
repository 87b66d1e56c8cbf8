#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdint>
#include <string>

#include "client/commands/command_context.hpp"
#include "client/commands/link_options.hpp"
#include "client/link/robot_link.hpp"

namespace naoxcs::client {

/// Adds --reconnect-timeout (seconds): how long a command waits for naoxcs-server to come back
/// when its link fails mid-run (a quiet link, or a server that stopped or was restarted).
void AddReconnectOption(CLI::App& command, int& reconnect_timeout_s);

/// A command's DDS link to naoxcs-server that outlives the server: when a run fails with
/// LinkError, Recover() closes the link and opens a new one (a full handshake with whatever
/// server appears: the same one after an outage, or a restarted one, which a new
/// server_status.incarnation tells), waiting at most the reconnect timeout. Past that bound it
/// gives up for good, saying what to do, and every later Recover() fails at once.
class ReconnectingLink {
 public:
  /// Opens the first link (throws LinkError as OpenLink does).
  ReconnectingLink(LinkOptions options, CommandContext& context,
                   std::chrono::seconds reconnect_timeout);

  /// The current link; throws LinkError once Recover() gave up.
  RobotLink& link();

  /// Waits for the server to come back after `error`; true when a new link is open.
  bool Recover(const LinkError& error);

  /// How often the link came back.
  int reconnects() const { return reconnects_; }

 private:
  void Open(std::chrono::milliseconds timeout);

  LinkOptions options_;
  CommandContext& context_;
  std::chrono::seconds reconnect_timeout_;
  OpenedLink opened_;
  std::uint64_t incarnation_ = 0;
  std::string gave_up_;
  int reconnects_ = 0;
};

}  // namespace naoxcs::client
