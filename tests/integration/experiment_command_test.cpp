// `naoxcs-client experiment` as a user meets it, in-process: the report line, the world flags, and
// an --out folder of another experiment refused; `naoxcs-client compare` on two of its folders.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/atomic_file.hpp"
#include "tests/integration/server_fixture.hpp"

namespace naoxcs::testing {
namespace {

using namespace std::chrono_literals;

// One in-process run of one condition takes well under a second in a release build; the bound
// is for a sanitizer build on a busy 2-core machine.
constexpr auto kBound = 120s;

class ExperimentCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    out_ = std::filesystem::temp_directory_path() /
           ("naoxcs-experiment-command-" + std::to_string(::getpid()));
    std::filesystem::remove_all(out_);
  }
  void TearDown() override { std::filesystem::remove_all(out_); }

  // Runs the experiment command with `args` and the link and output flags; its exit code.
  int Experiment(std::vector<std::string> args, const std::string& out, std::string* stdout_text,
                 std::string* stderr_text) {
    std::vector<std::string> argv = {Binary("naoxcs-client"),
                                     "experiment",
                                     "--link",
                                     "inprocess",
                                     "--no-progress",
                                     "--out",
                                     out,
                                     "--runs",
                                     "1"};
    argv.insert(argv.end(), args.begin(), args.end());
    ChildProcess process(argv, OutputPrefix("experiment"));
    const auto code = process.WaitExit(kBound);
    EXPECT_TRUE(code.has_value()) << "experiment still running after the bound";
    if (stdout_text) *stdout_text = process.ReadStdout();
    if (stderr_text) *stderr_text = process.ReadStderr();
    return code.value_or(-1);
  }

  // Runs `naoxcs-client compare` with `args`; its exit code.
  int Compare(std::vector<std::string> args, std::string* stdout_text, std::string* stderr_text) {
    std::vector<std::string> argv = {Binary("naoxcs-client"), "compare"};
    argv.insert(argv.end(), args.begin(), args.end());
    ChildProcess process(argv, OutputPrefix("compare"));
    const auto code = process.WaitExit(kBound);
    EXPECT_TRUE(code.has_value()) << "compare still running after the bound";
    *stdout_text = process.ReadStdout();
    *stderr_text = process.ReadStderr();
    return code.value_or(-1);
  }

  std::filesystem::path out_;
};

TEST_F(ExperimentCommandTest, ReportLineOnStdoutAndAnotherPresetRefused) {
  std::string out_text, err_text;
  ASSERT_EQ(Experiment({"--preset", "relearn", "--condition", "beta-0.2-0.2-0.2"}, out_.string(),
                       &out_text, &err_text),
            0)
      << err_text;
  const std::filesystem::path report = out_ / "report.md";
  EXPECT_NE(out_text.find("report: " + report.string()), std::string::npos) << out_text;
  const nlohmann::json run =
      nlohmann::json::parse(ReadFile(out_ / "beta-0.2-0.2-0.2" / "run-01" / "run.json"));
  EXPECT_EQ(run["controller"]["learned_rule"], "one-exploit");
  EXPECT_EQ(run["controller"]["learn_at_step_limit"], true);
  const std::string before = ReadFile(report);

  ASSERT_EQ(Experiment({"--preset", "table2", "--condition", "consistent-paper"}, out_.string(),
                       nullptr, &err_text),
            1);
  EXPECT_NE(err_text.find("holds runs of the relearn experiment"), std::string::npos) << err_text;
  EXPECT_EQ(ReadFile(report), before) << "the relearn report was replaced";
}

TEST_F(ExperimentCommandTest, RunsOnAPhotographWithTheChangeGiven) {
  std::string err_text;
  ASSERT_EQ(Experiment({"--preset", "table2", "--condition", "consistent-paper", "--world-image",
                        std::string(NAOXCS_SOURCE_DIR) + "/tests/data/images/coffee.png",
                        "--change", "rotate:0.2", "--learned-rule", "repeated-exploit"},
                       out_.string(), nullptr, &err_text),
            0)
      << err_text;
  const nlohmann::json run =
      nlohmann::json::parse(ReadFile(out_ / "consistent-paper" / "run-01" / "run.json"));
  EXPECT_EQ(run["initial_scenario"], "world-image");
  EXPECT_EQ(run["change"]["kind"], "rotate-body");
  EXPECT_DOUBLE_EQ(run["change"]["yaw_rad"].get<double>(), 0.2);
  EXPECT_EQ(run["controller"]["learned_rule"], "repeated-exploit");
  // Every trial ran in the photograph: the report names it.
  EXPECT_NE(ReadFile(out_ / "report.md").find("world image"), std::string::npos);
}

// --explore-start fresh reaches the consistent-action conditions only, is recorded in run.json and
// shows in the steps' choices; a run made under the other start is run again, not reused.
TEST_F(ExperimentCommandTest, ExploreStartIsRecordedAndARunUnderTheOtherIsNotReused) {
  const auto run_json = [this](const char* condition) {
    return nlohmann::json::parse(ReadFile(out_ / condition / "run-01" / "run.json"));
  };
  const auto first_choice = [this]() {
    const std::string steps = ReadFile(out_ / "consistent-paper" / "run-01" / "steps.csv");
    // The second line is trial 1's first step: ...,action,choice,...
    const std::size_t line = steps.find('\n') + 1;
    std::size_t field = line;
    for (int i = 0; i < 5; ++i) field = steps.find(',', field) + 1;
    return steps.substr(field, steps.find(',', field) - field);
  };
  std::string err_text;
  const std::vector<std::string> conditions = {
      "--preset", "table2", "--condition", "consistent-paper", "--condition", "semi-uniform-paper"};
  std::vector<std::string> fresh = conditions;
  fresh.insert(fresh.end(), {"--explore-start", "fresh"});
  ASSERT_EQ(Experiment(fresh, out_.string(), nullptr, &err_text), 0) << err_text;
  EXPECT_EQ(run_json("consistent-paper")["controller"]["explore_start"], "fresh");
  EXPECT_EQ(run_json("semi-uniform-paper")["controller"]["explore_start"], "uniform");
  EXPECT_EQ(first_choice(), "fresh");

  ASSERT_EQ(Experiment(conditions, out_.string(), nullptr, &err_text), 0) << err_text;
  EXPECT_EQ(run_json("consistent-paper")["controller"]["explore_start"], "uniform");
  EXPECT_EQ(first_choice(), "random");

  std::vector<std::string> bad = conditions;
  bad.insert(bad.end(), {"--explore-start", "sideways"});
  EXPECT_NE(Experiment(bad, out_.string(), nullptr, &err_text), 0);
  EXPECT_NE(err_text.find("--explore-start"), std::string::npos) << err_text;
}

TEST_F(ExperimentCommandTest, CompareTestsTwoLearnedRulesRunAgainstRun) {
  const std::string one = (out_ / "one").string();
  const std::string repeated = (out_ / "repeated").string();
  const std::string relearn = (out_ / "relearn").string();
  std::string out_text, err_text;
  for (const auto& [rule, out] : {std::pair{"one-exploit", one}, {"repeated-exploit", repeated}}) {
    ASSERT_EQ(Experiment({"--preset", "table2", "--condition", "consistent-paper", "--seed", "4",
                          "--learned-rule", rule},
                         out, nullptr, &err_text),
              0)
        << err_text;
  }
  const std::string table = (out_ / "compare.md").string();
  ASSERT_EQ(Compare({one, repeated, "--out", table}, &out_text, &err_text), 0) << err_text;
  EXPECT_NE(out_text.find("## table2, run against run"), std::string::npos) << out_text;
  EXPECT_NE(out_text.find("(`consistent-paper`) | steps per trial (all trials) | 1 |"),
            std::string::npos)
      << out_text;
  EXPECT_EQ(ReadFile(table), out_text);

  // Folders whose runs are not pairs, or no experiment at all, are refused with the reason.
  ASSERT_EQ(Experiment({"--preset", "relearn", "--condition", "beta-0.2-0.2-0.2", "--seed", "4"},
                       relearn, nullptr, &err_text),
            0)
      << err_text;
  EXPECT_EQ(Compare({one, relearn}, &out_text, &err_text), 1);
  EXPECT_NE(err_text.find("different presets ('table2' and 'relearn')"), std::string::npos)
      << err_text;
  EXPECT_EQ(Compare({one, out_.string()}, &out_text, &err_text), 1);
  EXPECT_NE(err_text.find("holds no finished experiment"), std::string::npos) << err_text;
}

}  // namespace
}  // namespace naoxcs::testing
