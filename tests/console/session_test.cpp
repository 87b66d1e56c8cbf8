#include "client/console/session.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "client/console/command_error.hpp"
#include "tests/console/rig.hpp"

namespace naoxcs::console {
namespace {

using nlohmann::json;
using testing::Rig;
using testing::WaitFor;

int StatusOf(Session& s, const std::string& command, const json& args = json::object()) {
  try {
    s.Execute(command, args);
    return 200;
  } catch (const CommandError& e) {
    return e.status();
  }
}

TEST(SessionTest, StartsIdleWithTheLearnersSettings) {
  Rig rig;
  // The robot's status comes with the session's first poll of the link, not with its start.
  ASSERT_TRUE(WaitFor([&] { return rig.session->State()["connection"]["backend"] == "fake"; }))
      << "the fake robot's status did not reach the session";
  const json state = rig.session->State();
  EXPECT_EQ(state["run_state"], "idle");
  EXPECT_EQ(state["mode"], "paper");
  EXPECT_EQ(state["strategy"], "consistent");
  EXPECT_EQ(state["trial"]["number"], 0);
  EXPECT_EQ(state["connection"]["backend"], "fake");
}

TEST(SessionTest, SingleStepRunsExactlyOneStepThenPauses) {
  Rig rig;
  rig.session->Execute("step", {});
  json state = rig.session->State();
  EXPECT_EQ(state["run_state"], "paused");
  EXPECT_EQ(state["steps_total"], 1);
  EXPECT_EQ(state["trial"]["number"], 1);
  EXPECT_EQ(state["trial"]["steps"], 1);
  EXPECT_EQ(state["last_step"]["bits"], "100000000");
  EXPECT_EQ(state["last_step"]["action"], "left");
  rig.session->Execute("step", {});
  EXPECT_EQ(rig.session->State()["steps_total"], 2);
  EXPECT_EQ(rig.robot.commands().size(), 2u);
}

TEST(SessionTest, StartRunsTrialsUntilPaused) {
  Rig rig;
  rig.session->Execute("start", {});
  ASSERT_TRUE(WaitFor([&] { return rig.session->Trials(0).size() >= 3; }))
      << "three trials of three steps should finish within 5 s";
  rig.session->Execute("pause", {});
  const std::uint64_t steps = rig.session->State()["steps_total"];
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(rig.session->State()["steps_total"], steps) << "no step may run while paused";
  EXPECT_EQ(rig.session->State()["run_state"], "paused");
  const json trials = rig.session->Trials(1);
  ASSERT_GE(trials.size(), 2u);
  EXPECT_EQ(trials[0]["trial"], 2);
  EXPECT_EQ(trials[0]["payoff"], 1200.0);
}

TEST(SessionTest, TrialsCsvHoldsEveryTrialOfTheSessionWithAHeader) {
  SessionConfig config;
  config.max_trials_kept = 2;  // the plots keep two; the CSV must still have every trial
  Rig rig(config);
  EXPECT_EQ(rig.session->TrialsCsv(), std::string(TrialLog::kHeader) + "\n");
  rig.session->Execute("start", {});
  ASSERT_TRUE(WaitFor([&] { return rig.session->State()["trials_finished"] >= 5; }))
      << "five trials of three steps should finish within 5 s";
  rig.session->Execute("pause", {});
  const std::uint32_t finished = rig.session->State()["trials_finished"];
  EXPECT_EQ(rig.session->Trials(0).size(), 2u);
  std::istringstream csv(rig.session->TrialsCsv());
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  EXPECT_EQ(line, TrialLog::kHeader);
  std::uint32_t rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    // The fake learner's trials: three steps each, 100 + 100 + 1000, all reaching the goal.
    EXPECT_EQ(line.rfind(std::to_string(rows) + ",0,1,3,1200,", 0), 0u) << line;
    EXPECT_EQ(line.substr(line.rfind(',') + 1), "learning") << line;
  }
  EXPECT_EQ(rows, finished);
}

TEST(SessionTest, TrialLogRowsReadBackWithQuotedTextAndBadRowsNamed) {
  msg::LearningProgress a;
  a.trial = 1;
  a.steps = 7;
  a.payoff = 0.125;
  a.reached_goal = true;
  a.macro_population = 12;
  a.micro_population = 40;
  a.robot_seconds = 3.5;
  a.framework_state = "learning";
  msg::LearningProgress b = a;
  b.trial = 2;
  b.exploit = true;
  b.reached_goal = false;
  b.framework_state = "say \"a, b\"\nthen";
  const std::string csv =
      std::string(TrialLog::kHeader) + "\n" + TrialLog::Row(a) + "\n" + TrialLog::Row(b) + "\n";
  const json rows = TrialLog::ParseCsv(csv);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0], json({{"trial", 1},
                           {"exploit", false},
                           {"reached_goal", true},
                           {"steps", 7},
                           {"payoff", 0.125},
                           {"macro_population", 12},
                           {"micro_population", 40},
                           {"robot_seconds", 3.5},
                           {"framework_state", "learning"}}));
  EXPECT_EQ(rows[1]["framework_state"], "say \"a, b\"\nthen");
  EXPECT_EQ(rows[1]["exploit"], true);
  EXPECT_EQ(TrialLog::ParseCsv(csv, 1).size(), 1u);
  EXPECT_TRUE(TrialLog::ParseCsv(std::string(TrialLog::kHeader) + "\n").empty());
  try {
    TrialLog::ParseCsv(csv + "3,0,1,x,0,0,0,0,learning\n");
    ADD_FAILURE() << "a row with a bad step count was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("line 5"), std::string::npos) << e.what();
  }
}

TEST(SessionTest, TrialLogQuotesTextWithACommaAndRemovesItsTemporaryFile) {
  msg::LearningProgress t;
  t.trial = 4;
  t.exploit = true;
  t.steps = 2;
  t.payoff = 0.5;
  t.robot_seconds = 1.25;
  t.framework_state = "say \"a, b\"";
  EXPECT_EQ(TrialLog::Row(t), "4,1,0,2,0.5,0,0,1.25,\"say \"\"a, b\"\"\"");
  std::filesystem::path file;
  {
    TrialLog log({});
    file = log.path();
    log.Append(t);
    EXPECT_EQ(log.rows(), 1u);
    EXPECT_TRUE(std::filesystem::exists(file));
  }
  EXPECT_FALSE(std::filesystem::exists(file));
}

TEST(SessionTest, StopClosesTheOpenTrial) {
  Rig rig;
  rig.session->Execute("step", {});
  rig.session->Execute("stop", {});
  EXPECT_EQ(rig.session->State()["run_state"], "idle");
  EXPECT_EQ(rig.learner.aborted(), 1);
  rig.session->Execute("step", {});
  EXPECT_EQ(rig.session->State()["trial"]["number"], 2) << "the next step opens a new trial";
}

TEST(SessionTest, SettingsChangeLiveAndBadValuesAreRefused) {
  Rig rig;
  rig.session->Execute("mode", {{"mode", "exploit"}});
  rig.session->Execute("strategy", {{"strategy", "uniform"}});
  rig.session->Execute("rates", {{"beta_p", 0.8}});
  EXPECT_EQ(rig.learner.mode(), RunMode::kExploit);
  EXPECT_EQ(rig.learner.strategy(), controller::ExploreStrategy::kUniform);
  EXPECT_DOUBLE_EQ(rig.learner.learning_rates().prediction, 0.8);
  EXPECT_DOUBLE_EQ(rig.learner.learning_rates().error, 0.2) << "untouched rates are kept";
  EXPECT_EQ(rig.session->State()["rates"]["beta_p"], 0.8);
  EXPECT_EQ(StatusOf(*rig.session, "rates", {{"beta_p", 0.0}}), 400);
  EXPECT_EQ(StatusOf(*rig.session, "rates", {{"beta_f", "high"}}), 400);
  EXPECT_EQ(StatusOf(*rig.session, "rates", json::object()), 400);
  EXPECT_EQ(StatusOf(*rig.session, "mode", {{"mode", "greedy"}}), 400);
  EXPECT_EQ(StatusOf(*rig.session, "strategy", {{"strategy", 3}}), 400);
  EXPECT_DOUBLE_EQ(rig.learner.learning_rates().prediction, 0.8)
      << "a refused change changes nothing";
}

TEST(SessionTest, ManualHeadMovesStayInsideTheLimits) {
  Rig rig;
  rig.session->Execute("head", {{"yaw_rad", 0.3}, {"pitch_rad", -0.2}});
  EXPECT_DOUBLE_EQ(rig.robot.pose().yaw_rad, 0.3);
  EXPECT_EQ(StatusOf(*rig.session, "head", {{"yaw_rad", 0.6}, {"pitch_rad", 0.0}}), 400);
  rig.session->Execute("head-step", {{"direction", "left"}});
  EXPECT_NEAR(rig.robot.pose().yaw_rad, 0.4, 1e-9);
  rig.session->Execute("head-step", {{"direction", "left"}});
  EXPECT_EQ(StatusOf(*rig.session, "head-step", {{"direction", "left"}}), 400)
      << "a step to yaw 0.6 crosses the 0.5 limit";
  EXPECT_NEAR(rig.robot.pose().yaw_rad, 0.5, 1e-9);
  rig.session->Execute("head-reset", {});
  EXPECT_DOUBLE_EQ(rig.robot.pose().yaw_rad, 0.0);
  rig.session->Execute("start", {});
  EXPECT_EQ(StatusOf(*rig.session, "head", {{"yaw_rad", 0.1}, {"pitch_rad", 0.0}}), 409);
}

TEST(SessionTest, EmergencyStopHaltsTheHeadAndBlocksEveryMove) {
  Rig rig;
  rig.robot.set_delay(std::chrono::milliseconds(20));
  rig.session->Execute("start", {});
  ASSERT_TRUE(WaitFor([&] { return rig.session->State()["steps_total"] >= 2; }));
  const json answer = rig.session->Execute("emergency-stop", {});
  EXPECT_TRUE(answer["halt_answered"]);
  EXPECT_EQ(rig.robot.halts(), 1);
  EXPECT_EQ(rig.session->State()["run_state"], "halted");
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(rig.session->State()["last_error"], "")
      << "a step cut short by the stop is not reported as a robot fault";
  const std::size_t commands = rig.robot.commands().size();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  // The move in flight when the stop came may finish; nothing after it may be sent.
  EXPECT_LE(rig.robot.commands().size(), commands + 1);
  EXPECT_EQ(StatusOf(*rig.session, "start"), 409);
  EXPECT_EQ(StatusOf(*rig.session, "step"), 409);
  EXPECT_EQ(StatusOf(*rig.session, "head-reset"), 409);
  rig.session->Execute("release", {});
  EXPECT_EQ(rig.session->State()["run_state"], "paused");
  EXPECT_EQ(StatusOf(*rig.session, "release"), 409);
  rig.session->Execute("step", {});
  EXPECT_EQ(rig.session->State()["trial"]["steps"], 1)
      << "the halted trial is closed: the next step opens a new one";
}

TEST(SessionTest, ARobotThatStopsAnsweringPausesTheRunWithTheReason) {
  Rig rig;
  rig.session->Execute("start", {});
  ASSERT_TRUE(WaitFor([&] { return rig.session->State()["steps_total"] >= 1; }));
  rig.robot.set_fail(true);
  ASSERT_TRUE(WaitFor([&] { return rig.session->State()["run_state"] == "paused"; }));
  const json state = rig.session->State();
  EXPECT_NE(state["last_error"].get<std::string>().find("did not answer"), std::string::npos);
  EXPECT_EQ(StatusOf(*rig.session, "step"), 503);
  rig.robot.set_fail(false);
  rig.session->Execute("step", {});
  EXPECT_EQ(rig.session->State()["last_error"], "");
}

TEST(SessionTest, AppliedChangeReachesTheLearner) {
  Rig rig;
  const json r =
      rig.session->Execute("change", {{"kind", "scenario"}, {"scenario", "three-right"}});
  EXPECT_EQ(r["outcome"], "applied");
  ASSERT_EQ(rig.robot.changes().size(), 1u);
  EXPECT_EQ(rig.robot.changes()[0].scenario, "three-right");
  EXPECT_EQ(rig.learner.changes_seen(), 1);
  EXPECT_EQ(rig.session->State()["environment"]["outcome"], "applied");
}

TEST(SessionTest, RealRobotChangeWaitsForTheOperatorsConfirmation) {
  Rig rig;
  rig.robot.set_change_outcome(msg::ChangeOutcome::kOperatorMustAct);
  EXPECT_EQ(StatusOf(*rig.session, "confirm-change"), 409);
  rig.session->Execute("change", {{"kind", "rotate-body"}, {"yaw_rad", 0.5}});
  EXPECT_EQ(rig.learner.changes_seen(), 0);
  EXPECT_TRUE(rig.session->State()["environment"]["awaiting_confirmation"]);
  rig.session->Execute("confirm-change", {});
  EXPECT_EQ(rig.learner.changes_seen(), 1);
  EXPECT_FALSE(rig.session->State()["environment"]["awaiting_confirmation"]);
}

TEST(SessionTest, ConfirmAnswersTheLearnersOwnRequest) {
  Rig rig;
  rig.learner.set_change_request("Please move the target");
  rig.session->Execute("step", {});
  EXPECT_EQ(rig.session->State()["framework"]["change_request"], "Please move the target");
  rig.session->Execute("confirm-change", {});
  EXPECT_EQ(rig.learner.changes_seen(), 1);
  EXPECT_TRUE(rig.session->State()["framework"]["change_request"].is_null());
}

// The paper's framework, once learned, asks for the change and exploits on until it comes: a fast
// simulation then ran ~97 000 trials in 4 minutes. The run pauses at the end of the trial that
// asked instead, and each Start runs one more trial while the request stands.
TEST(SessionTest, ARequestForTheChangePausesTheRunInsteadOfExploitingOn) {
  Rig rig;
  rig.learner.set_change_request("Please move the target");
  rig.session->Execute("start", {});
  const auto paused_after = [&](int trials) {
    return WaitFor([&] {
      const json s = rig.session->State();
      return s["run_state"] == "paused" && s["trials_finished"] == trials;
    });
  };
  ASSERT_TRUE(paused_after(1)) << rig.session->State().dump();
  json state = rig.session->State();
  EXPECT_TRUE(state["paused_for_change"]) << state.dump();
  EXPECT_EQ(state["steps_total"], 3) << "the run went on after the trial that asked";
  rig.session->Execute("start", {});
  ASSERT_TRUE(paused_after(2)) << rig.session->State().dump();
  EXPECT_EQ(rig.session->State()["steps_total"], 6);

  // Once the change is made (confirmed), the run goes on by itself.
  rig.session->Execute("confirm-change", {});
  rig.session->Execute("start", {});
  EXPECT_FALSE(rig.session->State()["paused_for_change"]);
  ASSERT_TRUE(WaitFor([&] { return rig.session->Trials(0).size() >= 4; }))
      << rig.session->State().dump();
  rig.session->Execute("pause", {});
  EXPECT_FALSE(rig.session->State()["paused_for_change"]);
}

TEST(SessionTest, ClickOnTheImageBecomesATargetDirection) {
  Rig rig;
  rig.session->Execute("head", {{"yaw_rad", 0.2}, {"pitch_rad", 0.0}});
  ASSERT_TRUE(WaitFor([&] { return rig.frames.latest() != nullptr; }));
  rig.session->Execute("change", {{"kind", "target-at-pixel"}, {"x", 0.5}, {"y", 0.5}});
  rig.session->Execute("change", {{"kind", "target-at-pixel"}, {"x", 1.0}, {"y", 0.0}});
  const auto changes = rig.robot.changes();
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_EQ(changes[0].kind, msg::EnvironmentChangeKind::kMoveTarget);
  EXPECT_NEAR(changes[0].yaw_rad, 0.2, 1e-9) << "the image centre is where the head looks";
  EXPECT_NEAR(changes[0].pitch_rad, 0.0, 1e-9);
  const SessionConfig defaults;
  EXPECT_NEAR(changes[1].yaw_rad, 0.2 - defaults.horizontal_fov_rad / 2, 1e-9)
      << "the right edge is half a field of view to the right (negative yaw)";
  EXPECT_NEAR(changes[1].pitch_rad, -defaults.vertical_fov_rad / 2, 1e-9)
      << "the top edge is half a field of view up (negative pitch)";
}

TEST(SessionTest, RejectedChangeIsA422WithTheServersReason) {
  Rig rig;
  rig.robot.set_change_outcome(msg::ChangeOutcome::kRejected);
  try {
    rig.session->Execute("change", {{"kind", "scenario"}, {"scenario", "nowhere"}});
    FAIL() << "a rejected change must throw";
  } catch (const CommandError& e) {
    EXPECT_EQ(e.status(), 422);
    EXPECT_NE(std::string(e.what()).find("unknown scenario 'nowhere'"), std::string::npos);
  }
  EXPECT_EQ(rig.learner.changes_seen(), 0);
}

TEST(SessionTest, SaveAndLoadRoundTripAndABadFileLosesNothing) {
  Rig rig;
  rig.session->Execute("start", {});
  ASSERT_TRUE(WaitFor([&] { return rig.session->Trials(0).size() >= 3; }));
  rig.session->Execute("pause", {});
  const std::size_t saved = rig.learner.Population().size();
  const json r = rig.session->Execute("save", {{"name", "run1.pop"}});
  EXPECT_EQ(r["classifiers"], saved);
  EXPECT_EQ(StatusOf(*rig.session, "save", {{"name", "run1.pop"}}), 409) << "no silent overwrite";
  rig.session->Execute("save", {{"name", "run1.pop"}, {"overwrite", true}});
  EXPECT_EQ(StatusOf(*rig.session, "save", {{"name", "../escape"}}), 400);
  EXPECT_EQ(StatusOf(*rig.session, "save", {{"name", ".hidden"}}), 400);

  rig.session->Execute("step", {});
  rig.session->Execute("step", {});
  rig.session->Execute("step", {});
  ASSERT_GT(rig.learner.Population().size(), saved);
  rig.session->Execute("load", {{"name", "run1.pop"}});
  EXPECT_EQ(rig.learner.Population().size(), saved);
  EXPECT_EQ(rig.session->State()["population"]["macro"], saved);

  std::ofstream(rig.dir / "broken.pop") << "garbage\n";
  try {
    rig.session->Execute("load", {{"name", "broken.pop"}});
    FAIL() << "a corrupt file must be refused";
  } catch (const CommandError& e) {
    EXPECT_EQ(e.status(), 422);
    EXPECT_NE(std::string(e.what()).find("current population is kept"), std::string::npos);
  }
  EXPECT_EQ(rig.learner.Population().size(), saved);
  EXPECT_EQ(StatusOf(*rig.session, "load", {{"name", "missing.pop"}}), 404);
  const json files = rig.session->PopulationFiles()["files"];
  ASSERT_EQ(files.size(), 2u) << "no temporary file is left behind";
  EXPECT_EQ(files[0]["name"], "broken.pop");
  EXPECT_EQ(files[1]["name"], "run1.pop");
}

TEST(SessionTest, PopulationIsSortedFilteredAndMarked) {
  Rig rig;
  for (int i = 0; i < 12; ++i) rig.session->Execute("step", {});
  json p = rig.session->Population({{"sort", "prediction"}, {"order", "desc"}});
  ASSERT_EQ(p["total"], 4);
  EXPECT_EQ(p["classifiers"][0]["prediction"], 400.0);
  EXPECT_EQ(p["classifiers"][3]["prediction"], 100.0);
  p = rig.session->Population({{"condition", "1#"}});
  EXPECT_EQ(p["matched"], 2);
  for (const json& c : p["classifiers"]) EXPECT_EQ(c["condition"], "1#00#0###");
  p = rig.session->Population({{"set", "A"}});
  ASSERT_EQ(p["matched"], 1);
  EXPECT_TRUE(p["classifiers"][0]["in_action_set"]);
  EXPECT_EQ(rig.session->Population({{"set", "M"}})["matched"], 2);
  EXPECT_EQ(rig.session->Population({{"action", "right"}, {"limit", "5"}})["matched"], 1);
  EXPECT_EQ(rig.session->Population({{"limit", "1"}})["classifiers"].size(), 1u);
  for (const json& bad : {json{{"sort", "colour"}}, json{{"order", "up"}}, json{{"condition", "2"}},
                          json{{"set", "X"}}, json{{"limit", "-1"}}, json{{"foo", "1"}}}) {
    EXPECT_THROW(rig.session->Population(bad), CommandError) << bad.dump();
  }
}

TEST(SessionTest, ConnectionWarnsWhenTheServerDisappearsAndRecovers) {
  Rig rig;
  EXPECT_EQ(rig.session->State()["connection"]["server"], "connected");
  EXPECT_TRUE(rig.session->State()["connection"]["warnings"].empty());
  rig.robot.set_alive(false);
  json c = rig.session->State()["connection"];
  EXPECT_EQ(c["server"], "lost");
  ASSERT_EQ(c["warnings"].size(), 1u);
  EXPECT_NE(c["warnings"][0].get<std::string>().find("disappeared"), std::string::npos);
  rig.robot.set_alive(true);
  EXPECT_TRUE(rig.session->State()["connection"]["warnings"].empty());
}

TEST(SessionTest, TheWorldIsTheScenarioOrThePhotographTheServerNames) {
  Rig rig;
  // No scenario in the status (a backend without one): nothing is claimed.
  json w = rig.session->State()["world"];
  EXPECT_EQ(w["scenario"], "");
  EXPECT_EQ(w["label"], "unknown");
  EXPECT_EQ(rig.session->State()["connection"]["status"]["scenario"], "");
  rig.robot.set_scenario("two-left");
  ASSERT_TRUE(WaitFor([&] { return rig.session->State()["world"]["scenario"] == "two-left"; }))
      << rig.session->State()["world"].dump();
  w = rig.session->State()["world"];
  EXPECT_EQ(w["label"], "two-left");
  EXPECT_FALSE(w["photo"].get<bool>());
  EXPECT_EQ(rig.session->State()["connection"]["status"]["scenario"], "two-left");
  // A photograph world: the scenario that selects it, and its file when the server names it.
  rig.robot.set_scenario("world-image");
  ASSERT_TRUE(WaitFor([&] { return rig.session->State()["world"]["photo"] == true; }));
  w = rig.session->State()["world"];
  EXPECT_EQ(w["scenario"], "world-image");
  EXPECT_EQ(w["label"], "photo");
  rig.robot.set_scenario("world-image:/data/office.jpg");
  ASSERT_TRUE(WaitFor([&] { return rig.session->State()["world"]["photo_file"] != ""; }));
  w = rig.session->State()["world"];
  EXPECT_EQ(w["scenario"], "world-image");
  EXPECT_EQ(w["photo_file"], "/data/office.jpg");
  EXPECT_EQ(w["label"], "photo /data/office.jpg");
  // A scenario whose name merely starts like it is not a photograph.
  rig.robot.set_scenario("world-images");
  ASSERT_TRUE(WaitFor([&] { return rig.session->State()["world"]["scenario"] == "world-images"; }));
  EXPECT_FALSE(rig.session->State()["world"]["photo"].get<bool>());
}

TEST(SessionTest, PlotsGetMarkersForChangesAndRequestsAndTheOptimumWhileItHolds) {
  SessionConfig config;
  config.optimal_steps = {{"two-left", 2}, {"three-right", 3}};
  Rig rig(config);
  rig.robot.set_scenario("two-left");
  ASSERT_TRUE(WaitFor([&] { return rig.session->State()["world"]["optimal_steps"] == 2; }))
      << rig.session->State()["world"].dump();
  EXPECT_TRUE(rig.session->State()["markers"].empty());
  for (int i = 0; i < 3; ++i) rig.session->Execute("step", {});  // trial 1 ends
  rig.session->Execute("change", {{"kind", "scenario"}, {"scenario", "three-right"}});
  json markers = rig.session->State()["markers"];
  ASSERT_EQ(markers.size(), 1u);
  EXPECT_EQ(markers[0]["after_trial"], 1);
  EXPECT_EQ(markers[0]["kind"], "change");
  EXPECT_NE(markers[0]["text"].get<std::string>().find("three-right"), std::string::npos)
      << markers.dump();
  ASSERT_TRUE(WaitFor([&] { return rig.session->State()["world"]["optimal_steps"] == 3; }))
      << rig.session->State()["world"].dump();
  // A turned body: the scenario's optimum no longer holds.
  rig.session->Execute("change", {{"kind", "rotate-body"}, {"yaw_rad", 0.5}});
  EXPECT_TRUE(rig.session->State()["world"]["optimal_steps"].is_null());
  EXPECT_EQ(rig.session->State()["markers"].size(), 2u);
  // The robot asks for a change: one marker when the request appears, not one per step.
  rig.learner.set_change_request("please move the target");
  for (int i = 0; i < 4; ++i) rig.session->Execute("step", {});  // trial 2 ends, trial 3 opens
  markers = rig.session->State()["markers"];
  ASSERT_EQ(markers.size(), 3u) << markers.dump();
  EXPECT_EQ(markers[2]["kind"], "request");
  EXPECT_EQ(markers[2]["after_trial"], 1);
  EXPECT_EQ(markers[2]["text"], "please move the target");
  // Back to a named scenario: its optimum again.
  rig.session->Execute("change", {{"kind", "scenario"}, {"scenario", "two-left"}});
  ASSERT_TRUE(WaitFor([&] { return rig.session->State()["world"]["optimal_steps"] == 2; }))
      << rig.session->State()["world"].dump();
}

TEST(SessionTest, ConnectionWarnsWhenStreamedFramesStop) {
  SessionConfig config;
  config.frame_stall = std::chrono::milliseconds(150);
  Rig rig(config);
  rig.robot.set_streaming(true);
  ASSERT_TRUE(WaitFor([&] { return rig.session->State()["connection"]["fps"] > 5.0; }));
  EXPECT_TRUE(rig.session->State()["connection"]["warnings"].empty());
  rig.robot.set_frozen(true);  // the frame stays, no new ones come
  ASSERT_TRUE(WaitFor([&] { return !rig.session->State()["connection"]["warnings"].empty(); }))
      << rig.session->State()["connection"].dump();
  rig.robot.set_frozen(false);
  EXPECT_TRUE(WaitFor([&] { return rig.session->State()["connection"]["warnings"].empty(); }))
      << "the warning clears when frames come back";
}

TEST(SessionTest, UnknownCommandsAndArgumentsAreNamed) {
  Rig rig;
  try {
    rig.session->Execute("dance", {});
    FAIL();
  } catch (const CommandError& e) {
    EXPECT_EQ(e.status(), 404);
    EXPECT_NE(std::string(e.what()).find("dance"), std::string::npos);
  }
  try {
    rig.session->Execute("mode", {{"mode", "explore"}, {"speed", 2}});
    FAIL();
  } catch (const CommandError& e) {
    EXPECT_EQ(e.status(), 400);
    EXPECT_NE(std::string(e.what()).find("speed"), std::string::npos);
  }
  EXPECT_EQ(StatusOf(*rig.session, "start", json::array()), 400);
}

}  // namespace
}  // namespace naoxcs::console
