#include "client/commands/link_options.hpp"

#include "client/link/in_process_robot_link.hpp"
#include "common/log.hpp"
#include "server/backend_registry.hpp"

namespace naoxcs::client {

void AddLinkOptions(CLI::App& command, LinkOptions& options, LinkKinds kinds) {
  if (kinds == LinkKinds::kDdsOrInProcess) {
    command
        .add_option("--link", options.link,
                    "dds: a running naoxcs-server; inprocess: the backend inside this process")
        ->transform(CLI::Validator(
            [](std::string& value) {
              if (value == "in-process") {
                NAOXCS_LOG(kWarn, "--link in-process is deprecated; use --link inprocess");
                value = "inprocess";
              }
              return std::string();
            },
            "", "old spelling"))
        ->check(CLI::IsMember({"dds", "inprocess"}))
        ->capture_default_str();
    command.add_option("--backend", options.backend, "the backend of --link inprocess")
        ->capture_default_str();
  }
  command
      .add_option("--connect-timeout-ms", options.connect_timeout_ms,
                  "longest wait for naoxcs-server to appear")
      ->check(CLI::Range(1, 600000))
      ->capture_default_str();
  command.add_option("--robot", options.robot,
                     "the robot (naoxcs-server --robot-name) to talk to over DDS; needed when "
                     "several are on the domain");
}

OpenedLink OpenLink(const LinkOptions& options, CommandContext& context,
                    const server::BackendOptions& backend,
                    const server::ExecutorOptions& executor) {
  OpenedLink opened;
  if (!options.over_dds()) {
    opened.link = std::make_unique<InProcessRobotLink>(
        server::MakeBackend(options.backend, backend), executor);
    return opened;
  }
  DdsLinkOptions dds;
  dds.domain_id = static_cast<std::uint32_t>(context.common.domain);
  dds.connect_timeout = std::chrono::milliseconds(options.connect_timeout_ms);
  dds.should_stop = [&context] { return context.shutdown.requested(); };
  dds.robot = options.robot;
  dds.role = options.role;
  auto link = std::make_unique<DdsRobotLink>(dds);
  if (options.lease_at_open) link->AcquireLease(dds.connect_timeout);
  opened.dds = link.get();
  opened.interrupt =
      context.shutdown.OnShutdown([dds_link = link.get()] { dds_link->Interrupt(); });
  opened.link = std::move(link);
  return opened;
}

}  // namespace naoxcs::client
