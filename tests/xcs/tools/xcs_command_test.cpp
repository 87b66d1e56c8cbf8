// Runs the naoxcs-xcs executable as a user would: exit codes, files written, errors named.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace {

const std::string kTool = std::string(NAOXCS_BINARY_DIR) + "/bin/naoxcs-xcs";

struct Result {
  int code;
  std::string output;
};

Result RunTool(const std::string& arguments) {
  const std::string command = kTool + " " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  char buffer[4096];
  while (pipe != nullptr && fgets(buffer, sizeof buffer, pipe) != nullptr) {
    output += buffer;
  }
  const int status = pipe != nullptr ? pclose(pipe) : -1;
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

std::string Slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class XcsCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("naoxcs_xcs_command_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(XcsCommandTest, BadFlagExitsTwo) {
  const Result r = RunTool("mux --no-such-flag");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--no-such-flag"), std::string::npos) << r.output;
}

TEST_F(XcsCommandTest, MultiplexerRunWritesCurveSummaryAndPopulation) {
  const auto csv = dir_ / "curve.csv";
  const auto json = dir_ / "summary.json";
  const auto pop = dir_ / "pop.txt";
  const Result r =
      RunTool("mux --bits 6 --problems 500 --seed 3 --csv " + csv.string() + " --summary-json " +
              json.string() + " --save " + pop.string() + " --set beta_p=0.3 --json");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string curve = Slurp(csv);
  EXPECT_EQ(
      curve.rfind("explore_problems,performance,system_error,macro_size,micro_size,optimal\n", 0),
      0U);
  EXPECT_NE(curve.find("\n500,"), std::string::npos) << curve;
  EXPECT_NE(Slurp(json).find("\"problems_per_second\""), std::string::npos);
  EXPECT_NE(r.output.find("\"beta_p\":\"0.29999999999999999\""), std::string::npos) << r.output;
  const Result printed = RunTool("print " + pop.string() + " --sort numerosity --limit 3");
  ASSERT_EQ(printed.code, 0) << printed.output;
  EXPECT_EQ(printed.output.rfind("Condition", 0), 0U) << printed.output;
  // Continuing from the saved population works too.
  EXPECT_EQ(RunTool("mux --bits 6 --problems 50 --load " + pop.string()).code, 0);
}

TEST_F(XcsCommandTest, MazeRunAndBadMapError) {
  const std::string maps = std::string(NAOXCS_SOURCE_DIR) + "/tests/data/mazes/";
  EXPECT_EQ(RunTool("maze --map " + maps + "woods1.txt --problems 20 --json").code, 0);
  const auto bad = dir_ / "bad.txt";
  std::ofstream(bad) << "OOO\nO*X\nOOF\n";
  const Result r = RunTool("maze --map " + bad.string() + " --problems 5");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find(":2:3: unknown map character 'X'"), std::string::npos) << r.output;
}

TEST_F(XcsCommandTest, BadParametersAreNamed) {
  const Result r = RunTool("mux --bits 6 --set gamma=3 --set beta_p=0");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.output.find("gamma = 3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("beta_p = 0"), std::string::npos) << r.output;
}

}  // namespace
