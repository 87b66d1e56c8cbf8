#include "server/command_admission.hpp"

#include <gtest/gtest.h>

namespace naoxcs::server {
namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

msg::HeadCommand Command(std::uint64_t session, std::uint64_t seq) {
  msg::HeadCommand command;
  command.session_id = session;
  command.seq = seq;
  return command;
}

TEST(CommandAdmissionTest, OnlyTheLeaseHolderMayCommand) {
  CommandAdmission admission;
  const auto now = Clock::now();
  EXPECT_EQ(admission.Admit(Command(5, 1), 0, now), Admission::kNotLeaseHolder);
  EXPECT_EQ(admission.Admit(Command(5, 2), 9, now), Admission::kNotLeaseHolder);
  EXPECT_EQ(admission.Admit(Command(9, 1), 9, now), Admission::kAdmitted);
  msg::ServerStatus status;
  admission.Report(status);
  EXPECT_EQ(status.commands_unleased, 2u);
}

TEST(CommandAdmissionTest, ReplayedAndOldSeqsAreRefusedPerSession) {
  CommandAdmission admission;
  const auto now = Clock::now();
  EXPECT_EQ(admission.Admit(Command(9, 20), 9, now), Admission::kAdmitted);
  EXPECT_EQ(admission.Admit(Command(9, 20), 9, now), Admission::kOutOfOrder);
  EXPECT_EQ(admission.Admit(Command(9, 1), 9, now), Admission::kOutOfOrder);
  EXPECT_EQ(admission.Admit(Command(9, 21), 9, now), Admission::kAdmitted);
  // Another session counts on its own: its first seq may be anything above 0.
  EXPECT_EQ(admission.Admit(Command(4, 1), 4, now), Admission::kAdmitted);
  msg::ServerStatus status;
  admission.Report(status);
  EXPECT_EQ(status.commands_out_of_order, 2u);
}

TEST(CommandAdmissionTest, AFloodBeyondTheBurstIsDroppedAndCounted) {
  CommandAdmission admission(AdmissionOptions{.max_commands_per_s = 1000, .burst = 10});
  const auto now = Clock::now();
  int admitted = 0;
  for (std::uint64_t seq = 1; seq <= 100; ++seq) {
    admitted += admission.Admit(Command(9, seq), 9, now) == Admission::kAdmitted ? 1 : 0;
  }
  EXPECT_EQ(admitted, 10) << "all at one instant: only the burst";
  // 5 ms later the bucket holds 5 more.
  for (std::uint64_t seq = 101; seq <= 120; ++seq) {
    admitted += admission.Admit(Command(9, seq), 9, now + 5ms) == Admission::kAdmitted ? 1 : 0;
  }
  EXPECT_EQ(admitted, 15);
  msg::ServerStatus status;
  admission.Report(status);
  EXPECT_EQ(status.commands_rate_limited, 105u);
}

TEST(CommandAdmissionTest, ALockstepClientIsNeverLimited) {
  CommandAdmission admission;  // the defaults: 5000/s
  auto now = Clock::now();
  for (std::uint64_t seq = 1; seq <= 10000; ++seq) {
    now += 250us;  // 4000 steps/s, faster than any lockstep round trip measured
    ASSERT_EQ(admission.Admit(Command(9, seq), 9, now), Admission::kAdmitted) << seq;
  }
}

TEST(AdmissionOptionsTest, NamesEveryBadField) {
  try {
    AdmissionOptions{.max_commands_per_s = 0, .burst = 0.5}.Validate();
    FAIL() << "bad options accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("max_commands_per_s"), std::string::npos) << what;
    EXPECT_NE(what.find("command_burst"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace naoxcs::server
