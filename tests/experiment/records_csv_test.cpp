#include "client/experiment/records_csv.hpp"

#include <gtest/gtest.h>

namespace naoxcs::experiment {
namespace {

TEST(RecordsCsvTest, TrialsRoundTrip) {
  TrialRow row;
  row.record.trial = 7;
  row.record.kind = controller::TrialKind::kExploit;
  row.record.state = controller::FrameworkState::kVerifying;
  row.record.outcome = controller::TrialOutcome::kGoal;
  row.record.steps = 3;
  row.record.payoff = 1200.5;
  row.record.goal_input = "000010000";
  row.record.macro_population = 41;
  row.record.micro_population = 100;
  row.record.robot_seconds = 6.3;
  row.record.reset_seconds = 12.1;
  row.record.environment_changed = true;
  row.record.scenario = "three-right";
  row.record.rates = {0.8, 0.2, 0.25};
  row.trials_since_change = 1;
  TrialRow second = row;
  second.record.trial = 8;
  second.record.goal_input.clear();
  second.record.outcome = controller::TrialOutcome::kBoundary;
  const auto parsed = ParseTrialsCsv(TrialsCsv({row, second}), "t.csv");
  ASSERT_EQ(parsed.size(), 2u);
  EXPECT_EQ(parsed[0].record.trial, 7u);
  EXPECT_EQ(parsed[0].record.state, controller::FrameworkState::kVerifying);
  EXPECT_EQ(parsed[0].record.goal_input, "000010000");
  EXPECT_DOUBLE_EQ(parsed[0].record.payoff, 1200.5);
  EXPECT_DOUBLE_EQ(parsed[0].record.robot_seconds, 6.3);
  EXPECT_DOUBLE_EQ(parsed[0].record.reset_seconds, 12.1);
  EXPECT_TRUE(parsed[0].record.environment_changed);
  EXPECT_EQ(parsed[0].record.rates, (controller::LearningRates{0.8, 0.2, 0.25}));
  EXPECT_EQ(parsed[0].trials_since_change, 1u);
  EXPECT_EQ(parsed[1].record.outcome, controller::TrialOutcome::kBoundary);
  EXPECT_TRUE(parsed[1].record.goal_input.empty());
}

// Runs recorded before the reset time was: 16 columns, read with a reset of 0.
TEST(RecordsCsvTest, FilesWithoutTheResetColumnStillRead) {
  const std::string text =
      "trial,kind,state,outcome,steps,payoff,goal_input,macro_population,micro_population,"
      "robot_seconds,environment_changed,scenario,trials_since_change,beta_p,beta_eps,beta_f\n"
      "1,explore,learning,goal,2,1100,000110000,4,4,4.2,0,two-left,0,0.2,0.2,0.2\n";
  const auto parsed = ParseTrialsCsv(text, "old.csv");
  ASSERT_EQ(parsed.size(), 1u);
  EXPECT_DOUBLE_EQ(parsed[0].record.robot_seconds, 4.2);
  EXPECT_DOUBLE_EQ(parsed[0].record.reset_seconds, 0.0);
  // A 17-field row under the old header is refused, naming the line.
  EXPECT_THROW(ParseTrialsCsv(text + "2,explore,learning,goal,2,1100,000110000,4,4,4.2,0,two-left,"
                                     "0,0.2,0.2,0.2,3.1\n",
                              "old.csv"),
               std::runtime_error);
}

TEST(RecordsCsvTest, CorruptFilesAreRefusedWithTheLine) {
  EXPECT_THROW(ParseTrialsCsv("not,a,header\n", "x.csv"), std::runtime_error);
  TrialRow row;
  std::string text = TrialsCsv({row});
  text.replace(text.find("explore"), 7, "wander!");
  try {
    ParseTrialsCsv(text, "x.csv");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("x.csv:2"), std::string::npos) << e.what();
  }
  const std::string header = TrialsCsv({}).substr(0, TrialsCsv({}).size());
  EXPECT_THROW(ParseTrialsCsv(header + "1,explore\n", "x.csv"), std::runtime_error);
}

TEST(RecordsCsvTest, StepsHaveAHeaderAndOneLinePerStep) {
  controller::StepRecord s;
  s.trial = 1;
  s.step = 2;
  s.input = "000100000";
  s.next_input = "000010000";
  s.choice = "continue";
  s.robot_time_ns = 4'200'000'000;
  const std::string text = StepsCsv({s, s});
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3);
  EXPECT_NE(text.find("1,2,explore,000100000,0,continue,0,000010000,0,0,0,4.2,0,0,0"),
            std::string::npos)
      << text;
}

}  // namespace
}  // namespace naoxcs::experiment
