#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "client/commands/command_context.hpp"
#include "client/link/dds_robot_link.hpp"
#include "client/link/robot_link.hpp"
#include "common/shutdown_signal.hpp"
#include "server/backend_options.hpp"
#include "server/command_executor.hpp"

namespace naoxcs::client {

/// Which robot a subcommand talks to, as --link, --backend and --connect-timeout-ms set it.
struct LinkOptions {
  std::string link = "dds";  ///< "dds": a running naoxcs-server; "inprocess": a backend here
  std::string backend = "sim";
  int connect_timeout_ms = 5000;
  std::string robot{};  ///< --robot: the server's --robot-name; empty: the only one on the domain
  /// Take the robot's lease when the link opens (commands that drive the robot from their
  /// start); otherwise it is taken at the first head command, and a watch-only use never takes
  /// it.
  bool lease_at_open = false;
  std::string role = "naoxcs-client";  ///< how the lease holder is described

  bool over_dds() const { return link == "dds"; }
};

/// Which links a subcommand offers.
enum class LinkKinds { kDdsOnly, kDdsOrInProcess };

/// Adds --connect-timeout-ms, --robot and, for kDdsOrInProcess, --link (dds | inprocess; the old
/// spelling in-process is accepted with a deprecation warning) and --backend. The defaults are
/// `options`'.
void AddLinkOptions(CLI::App& command, LinkOptions& options, LinkKinds kinds);

/// An open link. Over DDS a shutdown (Ctrl-C) interrupts it; `interrupt` is declared after `link`
/// so it is unregistered before the link goes.
struct OpenedLink {
  std::unique_ptr<RobotLink> link;
  DdsRobotLink* dds = nullptr;  ///< the same link when it runs over DDS, else null
  ShutdownSignal::Registration interrupt;
};

/// Opens the link `options` choose: connects to naoxcs-server (throws LinkError when none appears
/// within the timeout or shutdown is requested while waiting), or creates the backend with
/// `backend` and runs it in this process.
OpenedLink OpenLink(const LinkOptions& options, CommandContext& context,
                    const server::BackendOptions& backend = {},
                    const server::ExecutorOptions& executor = {});

}  // namespace naoxcs::client
