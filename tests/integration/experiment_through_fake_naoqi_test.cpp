// `naoxcs-client experiment` driving a (fake) NAO: naoxcs-fake-naoqi ↔ naoxcs-server --backend
// naoqi-ros2 ↔ the experiment command, three processes on loopback DDS on a domain of their own.
// The naoqi backend cannot change the world itself and answers every change request
// operator-must-act; the command's --operator-command is the person at the robot, here a shell
// script that writes the scenario asked for into the fake NAO's --scene-file and signals it.
#include <gtest/gtest.h>

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "common/atomic_file.hpp"
#include "tests/integration/server_fixture.hpp"

namespace naoxcs::testing {
namespace {

using namespace std::chrono_literals;

// Two runs of 22 trials at 4 rad/s take 20-45 s on the 2-core machine; the bound is for a
// sanitizer build beside other builds.
constexpr auto kBound = 300s;

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> fields;
  std::istringstream in(line);
  for (std::string f; std::getline(in, f, ',');) fields.push_back(f);
  return fields;
}

// trials.csv as rows of column name -> value.
std::vector<std::map<std::string, std::string>> ReadTrials(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::vector<std::map<std::string, std::string>> rows;
  if (!std::getline(in, line)) return rows;
  const std::vector<std::string> header = Split(line);
  while (std::getline(in, line)) {
    const std::vector<std::string> fields = Split(line);
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i) row[header[i]] = fields[i];
    rows.push_back(std::move(row));
  }
  return rows;
}

std::size_t Count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class ExperimentThroughFakeNaoqiTest : public ServerFixture {
 protected:
  ExperimentThroughFakeNaoqiTest() : ServerFixture(Isolation::kDomain) {}

  void TearDown() override {
    if (server_) StopServer(*server_);
    std::filesystem::remove_all(out_);
  }

  // The fake NAO on `scenario` (60 fps, plus `extra` flags; output under OutputPrefix("nao"))
  // and naoxcs-server's naoqi-ros2 backend on it, on this test's domain.
  void StartRobot(const std::string& scenario, std::vector<std::string> extra = {}) {
    std::vector<std::string> argv{
        Binary("naoxcs-fake-naoqi"), "--scenario", scenario, "--domain", Domain(), "--fps", "60"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    nao_ = std::make_unique<ChildProcess>(std::move(argv), OutputPrefix("nao"));
    server_ = StartServer({"--backend", "naoqi-ros2", "--domain", Domain(), "--require-driver",
                           "--log-level", "warn"});
  }

  // naoxcs-client experiment over DDS on this domain: table2's consistent-paper, `runs` runs,
  // `extra` flags, into out_.
  std::vector<std::string> ExperimentArgs(const std::string& runs,
                                          std::vector<std::string> extra = {}) const {
    std::vector<std::string> argv{Binary("naoxcs-client"),
                                  "--domain",
                                  Domain(),
                                  "experiment",
                                  "--link",
                                  "dds",
                                  "--preset",
                                  "table2",
                                  "--condition",
                                  "consistent-paper",
                                  "--runs",
                                  runs,
                                  "--no-progress",
                                  "--connect-timeout-ms",
                                  "30000"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    argv.insert(argv.end(), {"--out", out_.string()});
    return argv;
  }

  std::string Domain() const { return std::to_string(domain()); }

  std::filesystem::path out_ = OutputPrefix("out");
  std::unique_ptr<ChildProcess> nao_;
  std::unique_ptr<ChildProcess> server_;
};

// table2's consistent-paper condition, two runs, the change made a scenario switch to three-right.
// The fake NAO starts on three-right, so the operator must set up two-left before run 1, switch to
// three-right at the change, and back to two-left before run 2.
TEST_F(ExperimentThroughFakeNaoqiTest, OperatorCommandMakesEveryChangeOfTwoRuns) {
  const std::string scene_file = OutputPrefix("scene");
  const std::string nao_prefix = OutputPrefix("nao");
  const std::string ops_log = OutputPrefix("operator.log");
  std::filesystem::remove(ops_log);
  StartRobot("three-right",
             {"--joint-state-hz", "250", "--scene-file", scene_file, "--log-level", "info"});

  // The operator: logs each request; sets up a scenario through the fake NAO and waits (10 s at
  // most) for it to say it switched. Any other change it confirms as done.
  const std::string script = OutputPrefix("operator.sh");
  WriteFileAtomically(
      script, "echo \"$NAOXCS_CHANGE_KIND $NAOXCS_CHANGE_SCENARIO\" >> '" + ops_log +
                  "'\n"
                  "[ \"$NAOXCS_CHANGE_KIND\" = scenario ] || exit 0\n"
                  "log='" +
                  nao_prefix +
                  ".err'\n"
                  "before=$(grep -c 'environment change' \"$log\")\n"
                  "echo \"$NAOXCS_CHANGE_SCENARIO\" > '" +
                  scene_file +
                  "'\n"
                  "kill -USR1 " +
                  std::to_string(nao_->pid()) +
                  " || exit 5\n"
                  "i=0\n"
                  "while [ \"$(grep -c 'environment change' \"$log\")\" -le \"$before\" ]; do\n"
                  "  i=$((i + 1)); [ $i -gt 100 ] && exit 3; sleep 0.1\n"
                  "done\n"
                  "grep 'environment change' \"$log\" | tail -n 1 | grep -q 'changed: switched' || "
                  "exit 4\n");
  ChildProcess experiment(ExperimentArgs("2", {"--change", "scenario:three-right", "--head-speed",
                                               "4", "--operator-command", "sh '" + script + "'"}),
                          OutputPrefix("experiment"));
  const auto code = experiment.WaitExit(kBound);
  ASSERT_TRUE(code.has_value()) << "experiment still running after the bound\n"
                                << Describe(experiment);
  ASSERT_EQ(*code, 0) << Describe(experiment) << "\nserver:\n" << Describe(*server_);

  // The operator was asked for the initial scene of each run and for each change, in order.
  EXPECT_EQ(ReadFile(ops_log),
            "scenario two-left\nscenario three-right\nscenario two-left\nscenario three-right\n");
  // ... and the fake NAO made each switch, back to two-left for run 2 included.
  const std::string nao_log = nao_->ReadStderr();
  EXPECT_EQ(Count(nao_log, "environment changed: switched to scenario two-left"), 2u) << nao_log;
  EXPECT_EQ(Count(nao_log, "environment changed: switched to scenario three-right"), 2u) << nao_log;
  EXPECT_EQ(Count(nao_log, "refused"), 0u) << nao_log;

  for (const char* run : {"run-01", "run-02"}) {
    const std::filesystem::path dir = out_ / "consistent-paper" / run;
    ASSERT_TRUE(std::filesystem::exists(dir / "run.json")) << run << " not complete";
    EXPECT_NE(ReadFile(dir / "run.json").find("\"speed_rad_per_s\": 4.0"), std::string::npos)
        << run << " does not record --head-speed";
    const auto trials = ReadTrials(dir / "trials.csv");
    // table2: at most 20 training trials in all, 2 test trials (Table II's 22 rows).
    ASSERT_EQ(trials.size(), 22u) << run;
    // The criterion of TwoLeftIsLearnedAcrossThreeProcesses (learning_through_fake_naoqi_test),
    // for each run: before the change an exploit trial reaches the goal in two-left's optimal 2
    // steps. The fake NAO starts on three-right, so this also shows the operator set up two-left
    // before the run; the run after the change is too short (20 trials in all) to ask for
    // relearning three-right, which table2 does not measure.
    bool learned = false;
    for (const auto& t : trials) {
      learned = learned || (t.at("trials_since_change") == "0" && t.at("kind") == "exploit" &&
                            t.at("outcome") == "goal" && t.at("steps") == "2");
    }
    EXPECT_TRUE(learned) << run << " did not learn two-left through the fake NAO";
  }
  EXPECT_NE(experiment.ReadStdout().find("report: "), std::string::npos);
}

// Without --operator-command and without a terminal, the first operator-must-act fails the run
// with a message naming the flag.
TEST_F(ExperimentThroughFakeNaoqiTest, WithoutAnOperatorTheRunFailsNamingTheFlag) {
  StartRobot("two-left");
  // stdin not a terminal, whoever runs the test: the command must not prompt.
  std::vector<std::string> argv{"/bin/sh", "-c", "exec \"$0\" \"$@\" < /dev/null"};
  for (std::string& arg : ExperimentArgs("1")) argv.push_back(std::move(arg));
  ChildProcess experiment(std::move(argv), OutputPrefix("experiment"));
  const auto code = experiment.WaitExit(kBound);
  ASSERT_TRUE(code.has_value()) << Describe(experiment);
  EXPECT_EQ(*code, 1) << Describe(experiment);
  EXPECT_NE(experiment.ReadStderr().find("operator-must-act"), std::string::npos)
      << Describe(experiment);
  EXPECT_NE(experiment.ReadStderr().find("--operator-command"), std::string::npos)
      << Describe(experiment);
}

// A failing operator command fails the run, naming the command and its exit code.
TEST_F(ExperimentThroughFakeNaoqiTest, AFailingOperatorCommandIsNamedWithItsExitCode) {
  StartRobot("two-left");
  ChildProcess experiment(ExperimentArgs("1", {"--operator-command", "exit 7"}),
                          OutputPrefix("experiment"));
  const auto code = experiment.WaitExit(kBound);
  ASSERT_TRUE(code.has_value()) << Describe(experiment);
  EXPECT_EQ(*code, 1) << Describe(experiment);
  EXPECT_NE(experiment.ReadStderr().find("--operator-command 'exit 7' exited with code 7"),
            std::string::npos)
      << Describe(experiment);
  EXPECT_FALSE(std::filesystem::exists(out_ / "consistent-paper" / "run-01" / "run.json"));
}

}  // namespace
}  // namespace naoxcs::testing
