#include "client/console/terminal_table.hpp"

#include <gtest/gtest.h>

#include "client/console/terminal_completion.hpp"

namespace naoxcs::console {
namespace {

using nlohmann::json;

TEST(TerminalTableTest, AlignsNumbersRightAndTextLeft) {
  TextTable table({{"id", true}, {"condition", false}, {"fitness", true}});
  table.AddRow({"7", "0#1", "0.125"});
  table.AddRow({"12", "##0##", "1.000"});
  table.AddRow({"3"});
  EXPECT_EQ(table.Render(),
            "id  condition  fitness\n"
            "--  ---------  -------\n"
            " 7  0#1          0.125\n"
            "12  ##0##        1.000\n"
            " 3\n");
}

TEST(TerminalTableTest, PrintsNumbersToSensiblePrecision) {
  EXPECT_EQ(Fixed(0.20800000000000002, 3), "0.208");
  EXPECT_EQ(Fixed(-0.30000000000000004, 3), "-0.300");
  EXPECT_EQ(Fixed(-0.0001, 2), "0.00") << "a sign rounded away is dropped";
  EXPECT_EQ(ScalarText(json(0.30000000000000004)), "0.3");
  EXPECT_EQ(ScalarText(json(100.0)), "100");
  EXPECT_EQ(ScalarText(json(12)), "12");
  EXPECT_EQ(ScalarText(json(nullptr)), "-");
  EXPECT_EQ(ScalarText(json("up")), "up");
  EXPECT_EQ(AgeText(json(10.079617)), "10 ms");
  EXPECT_EQ(AgeText(json(3249.0)), "3.2 s");
  EXPECT_EQ(AgeText(json(nullptr)), "none");
}

json SampleState() {
  return json::parse(R"({
    "run_state": "paused", "mode": "exploit", "strategy": "consistent", "steps_total": 41,
    "trials_finished": 3, "rates": {"beta_p": 0.2, "beta_eps": 0.25, "beta_f": 0.2},
    "trial": {"number": 4, "exploit": true, "open": true, "steps": 2},
    "framework": {"state": "learned", "goal_memory": {"goal_bits": "000010000", "steps": 3},
                  "change_request": "Please change the environment."},
    "last_step": {"bits": "000100100", "next_bits": "000000100", "action": "up",
                  "reward": 100.0, "trial_ended": false},
    "head": {"pose": {"yaw_rad": 0.1, "pitch_rad": -0.30000000000000004}, "moving": false,
             "status": "ok", "reason": ""},
    "connection": {"frame_seq": 44, "frame_age_ms": 12.6, "fps": 9.87, "server": "connected",
                   "backend": "sim", "latency_ms": 1.234, "warnings": ["frames stopped"]},
    "population": {"macro": 17, "micro": 60, "last_saved": "run1", "last_loaded": ""},
    "world": {"label": "two-left", "optimal_steps": 2},
    "environment": {"requests": 0}, "last_error": ""})");
}

TEST(TerminalTableTest, StateIsKeyValueRows) {
  EXPECT_EQ(FormatState(SampleState()),
            "run           paused\n"
            "trial         4, exploit, open, 2 steps\n"
            "steps         41 in all, 3 trials finished\n"
            "mode          exploit, strategy consistent\n"
            "rates         beta_p 0.200  beta_eps 0.250  beta_f 0.200\n"
            "framework     learned\n"
            "goal memory   000010000 in 3 steps\n"
            "change asked  Please change the environment.\n"
            "last step     000100100 -> 000000100, up, reward 100.0\n"
            "head          yaw 0.100  pitch -0.300 rad, ok\n"
            "frame         seq 44, age 13 ms, 9.9 fps\n"
            "population    17 classifiers, numerosity 60, saved as run1\n"
            "world         two-left, optimum 2 steps\n"
            "server        connected, backend sim, latency 1.2 ms\n"
            "warning       frames stopped\n");
}

TEST(TerminalTableTest, StatusIsOneLine) {
  EXPECT_EQ(FormatStatus(SampleState()),
            "[paused] trial 4 exploit, step 2 | 41 steps | mode exploit | learned | frame 13 ms");
  json waiting = SampleState();
  waiting["trial"] = {{"number", 0}};
  waiting["connection"]["server"] = "waiting";
  waiting["connection"]["frame_age_ms"] = nullptr;
  EXPECT_EQ(FormatStatus(waiting),
            "[paused] no trial yet | 41 steps | mode exploit | learned | frame none | server "
            "waiting");
}

TEST(TerminalTableTest, TrialsAndPopulationAreColumns) {
  const json trials = json::parse(R"([
    {"trial": 9, "exploit": false, "reached_goal": true, "steps": 4, "payoff": 1000.0,
     "macro_population": 20, "micro_population": 61, "robot_seconds": 8.44,
     "framework_state": "learning"},
    {"trial": 10, "exploit": true, "reached_goal": false, "steps": 30, "payoff": 12.345,
     "macro_population": 21, "micro_population": 62, "robot_seconds": 60.0,
     "framework_state": "learned"}])");
  EXPECT_EQ(FormatTrials(trials, 8),
            "trial  kind     goal  steps  payoff  macro  micro  robot s  framework\n"
            "-----  -------  ----  -----  ------  -----  -----  -------  ---------\n"
            "    9  explore  yes       4  1000.0     20     61      8.4  learning\n"
            "   10  exploit  no       30    12.3     21     62     60.0  learned\n"
            "2 shown, 8 older not shown (trials N, trials --all)\n");
  EXPECT_EQ(FormatTrials(json::array(), 0), "no trials finished yet\n");

  const json population = json::parse(R"({"total": 5, "matched": 3, "sort": "fitness",
    "order": "desc", "classifiers": [
    {"id": 2, "condition": "0#01#0#0#", "action": "up", "prediction": 207.04,
     "error": 0.123456, "fitness": 0.20800000000000002, "experience": 1, "numerosity": 3,
     "in_match_set": true, "in_action_set": true},
    {"id": 11, "condition": "00######0", "action": "right", "prediction": 10.0, "error": 0.0,
     "fitness": 0.01, "experience": 0, "numerosity": 1, "in_match_set": true,
     "in_action_set": false}]})");
  EXPECT_EQ(FormatPopulation(population),
            "id  condition  action  prediction  error  fitness  exp  num  set\n"
            "--  ---------  ------  ----------  -----  -------  ---  ---  ---\n"
            " 2  0#01#0#0#  up           207.0   0.12    0.208    1    3  A\n"
            "11  00######0  right         10.0   0.00    0.010    0    1  M\n"
            "2 shown of 3 matching (5 in all), sorted by fitness desc\n");
}

TEST(TerminalTableTest, CommandAnswerIsOneLine) {
  EXPECT_EQ(
      FormatResult(json::parse(
          R"({"ok": true, "run_state": "paused", "pose": {"yaw_rad": 0.1, "pitch_rad": 0.0}})")),
      "ok pose.pitch_rad=0 pose.yaw_rad=0.1 run_state=paused");
}

TEST(TerminalCompletionTest, CompletesCommandNames) {
  EXPECT_EQ(Complete("popu").insert, "lation ");
  EXPECT_EQ(Complete("ste").insert, "p ");
  EXPECT_EQ(Complete("head").insert, "") << "head, head-step and head-reset";
  EXPECT_EQ(Complete("head").choices,
            (std::vector<std::string>{"head", "head-reset", "head-step"}));
  EXPECT_EQ(Complete("st").choices,
            (std::vector<std::string>{"start", "state", "status", "step", "stop", "strategy"}));
  EXPECT_EQ(Complete("emer").insert, "gency-stop ");
  EXPECT_TRUE(Complete("xyz").choices.empty());
  EXPECT_TRUE(Complete("xyz").insert.empty());
}

TEST(TerminalCompletionTest, CompletesArgumentsAfterTheName) {
  EXPECT_EQ(Complete("mode ex").insert, "plo");
  EXPECT_EQ(Complete("mode explo").choices, (std::vector<std::string>{"exploit", "explore"}));
  EXPECT_EQ(Complete("mode exploi").insert, "t ");
  EXPECT_EQ(Complete("rates beta_").choices,
            (std::vector<std::string>{"beta_eps=", "beta_f=", "beta_p="}));
  EXPECT_EQ(Complete("rates beta_p").insert, "=") << "a key takes no space after it";
  EXPECT_EQ(Complete("population so").insert, "rt=");
  EXPECT_EQ(Complete("population sort=fi").insert, "tness ");
  EXPECT_EQ(Complete("trials --a").insert, "ll ");
  EXPECT_EQ(Complete("head-step l").insert, "eft ");
  EXPECT_EQ(Complete("change ro").insert, "tate-body ");
  EXPECT_EQ(Complete("change move-target ").choices,
            (std::vector<std::string>{"pitch_rad=", "yaw_rad="}));
  const CompletionWords words{{"two-left", "three-right"}, {"run1.xcs"}};
  EXPECT_EQ(Complete("change scenario t", words).choices,
            (std::vector<std::string>{"three-right", "two-left"}));
  EXPECT_EQ(Complete("load r", words).insert, "un1.xcs ");
  EXPECT_TRUE(Complete("mode explore ").insert.empty()) << "its one value is given";
  EXPECT_TRUE(Complete("mode explore ").choices.empty());
  EXPECT_EQ(Complete("rates beta_p=0.5 beta_").choices,
            (std::vector<std::string>{"beta_eps=", "beta_f="}));
}

}  // namespace
}  // namespace naoxcs::console
