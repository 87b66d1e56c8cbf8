#include "client/commands/link_options.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

namespace naoxcs::client {
namespace {

void Parse(CLI::App& app, std::vector<std::string> args) {
  std::reverse(args.begin(), args.end());  // CLI11 takes the arguments back to front
  app.parse(args);
}

TEST(LinkOptionsTest, AcceptsOneSpellingAndTheOldOneWithAWarning) {
  for (const char* spelling : {"inprocess", "in-process"}) {
    CLI::App app;
    LinkOptions options;
    AddLinkOptions(app, options, LinkKinds::kDdsOrInProcess);
    Parse(app, {"--link", spelling, "--backend", "mock", "--connect-timeout-ms", "300"});
    EXPECT_EQ(options.link, "inprocess") << spelling;
    EXPECT_FALSE(options.over_dds());
    EXPECT_EQ(options.backend, "mock");
    EXPECT_EQ(options.connect_timeout_ms, 300);
  }
  CLI::App app;
  LinkOptions options;
  AddLinkOptions(app, options, LinkKinds::kDdsOrInProcess);
  EXPECT_THROW(Parse(app, {"--link", "carrier-pigeon"}), CLI::ValidationError);
}

TEST(LinkOptionsTest, DdsOnlyCommandsOfferNoLinkChoice) {
  CLI::App app;
  LinkOptions options;
  AddLinkOptions(app, options, LinkKinds::kDdsOnly);
  EXPECT_THROW(Parse(app, {"--link", "inprocess"}), CLI::ParseError);
  EXPECT_THROW(Parse(app, {"--connect-timeout-ms", "0"}), CLI::ValidationError);
}

TEST(LinkOptionsTest, OpensAnInProcessBackendThatAnswersCommands) {
  cli::CommonOptions common;
  ShutdownSignal shutdown;
  CommandContext context{common, shutdown, {}};
  LinkOptions options;
  options.link = "inprocess";
  options.backend = "mock";
  OpenedLink opened = OpenLink(options, context);
  ASSERT_NE(opened.link, nullptr);
  EXPECT_EQ(opened.dds, nullptr);
  msg::HeadCommand command;
  command.kind = msg::HeadCommandKind::kStep;
  command.direction = msg::Direction::kLeft;
  command.step_rad = 0.1;
  command.speed_rad_per_s = 1.0;
  const StepResult result = opened.link->Execute(command, std::chrono::seconds(5));
  EXPECT_EQ(result.state.status, msg::CommandStatus::kOk);
  EXPECT_EQ(result.frame.answers_command_seq, result.state.last_command_seq);
  EXPECT_DOUBLE_EQ(result.state.pose.yaw_rad, 0.1);
}

}  // namespace
}  // namespace naoxcs::client
