#include "common/cli_checks.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace naoxcs::cli {
namespace {

// Parses `args` into an app with a float, an unsigned and a signed flag, a subcommand with a
// float flag and a non-empty text flag; the error message, empty when parsing succeeded.
std::string Parse(std::vector<std::string> args) {
  CLI::App app{"test", "test"};
  double ratio = 0.0;
  std::uint64_t seed = 0;
  int offset = 0;
  app.add_option("--ratio", ratio)->check(CLI::Range(0.0, 10.0));
  app.add_option("--seed", seed);
  app.add_option("--offset", offset);
  CLI::App* sub = app.add_subcommand("probe");
  double step = 0.1;
  std::string out = "x";
  sub->add_option("--step-rad", step)->check(CLI::Range(0.001, 1.0));
  sub->add_option("--out", out)->check(NonEmpty());
  AddTypeChecks(app);
  args.insert(args.begin(), "test");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError& e) {
    return e.what();
  }
  return {};
}

TEST(CliChecksTest, RefusesNonFiniteNumbersThatARangeLetsThrough) {
  EXPECT_EQ(Parse({"--ratio", "2.5"}), "");
  for (const char* bad : {"nan", "NaN", "-nan"}) {
    const std::string error = Parse({"--ratio", bad});
    EXPECT_NE(error.find("is not a finite number"), std::string::npos) << bad << ": " << error;
  }
  // The range refuses infinities itself; without one, the finite check does.
  for (const char* bad : {"inf", "-inf", "1e999"}) {
    EXPECT_NE(Parse({"--ratio", bad}), "") << bad;
    EXPECT_NE(Parse({"--offset", "1", "probe", "--step-rad", bad}), "") << bad;
  }
  const std::string error = Parse({"probe", "--step-rad", "nan"});
  EXPECT_NE(error.find("--step-rad"), std::string::npos) << error;
  EXPECT_NE(error.find("is not a finite number"), std::string::npos) << error;
}

TEST(CliChecksTest, RefusesANegativeUnsignedValueInsteadOfWrappingIt) {
  EXPECT_EQ(Parse({"--seed", "7"}), "");
  for (const char* bad : {"-1", " -5", "-0"}) {
    const std::string error = Parse({"--seed", bad});
    EXPECT_NE(error.find("is negative"), std::string::npos) << bad << ": " << error;
  }
  EXPECT_EQ(Parse({"--offset", "-3"}), "") << "a signed flag keeps its negative values";
}

TEST(CliChecksTest, RefusesAnEmptyValueWhereOneIsNeeded) {
  EXPECT_EQ(Parse({"probe", "--out", "folder"}), "");
  const std::string error = Parse({"probe", "--out", ""});
  EXPECT_NE(error.find("must not be empty"), std::string::npos) << error;
}

TEST(CliChecksTest, RegularFileRefusesDevicesDirectoriesAndMissingFiles) {
  CLI::Validator check = RegularFile();
  std::string device = "/dev/zero";
  EXPECT_NE(check(device).find("not a regular file"), std::string::npos);
  std::string folder = std::filesystem::temp_directory_path().string();
  EXPECT_NE(check(folder).find("not a regular file"), std::string::npos);
  std::string missing = "/nonexistent/naoxcs-file";
  EXPECT_NE(check(missing).find("no such file"), std::string::npos);
  std::string file = std::string(NAOXCS_SOURCE_DIR) + "/CMakeLists.txt";
  EXPECT_EQ(check(file), "");
}

// naoxcs-client's shape: common flags, subcommands with their own flags (fallthrough).
struct SuggestApp {
  SuggestApp() {
    app.fallthrough();
    app.add_option("--log-level", text);
    app.add_flag("--json", flag);
    for (const char* name : {"probe", "observe", "experiment", "console"}) {
      CLI::App* sub = app.add_subcommand(name);
      sub->add_option("--seed", number);
      sub->add_flag("--no-progress", flag);
    }
  }
  std::string For(std::vector<std::string> args) const { return SuggestionFor(app, args); }
  CLI::App app{"test", "naoxcs-test"};
  std::string text;
  int number = 0;
  bool flag = false;
};

TEST(CliChecksTest, SuggestsTheCommandMeant) {
  const SuggestApp s;
  EXPECT_EQ(s.For({"consol"}),
            "unknown command 'consol'; did you mean 'console'? (commands: probe, observe, "
            "experiment, console)");
  EXPECT_EQ(s.For({"--log-level", "debug", "experimnt", "--seed", "3"})
                .rfind("unknown command 'experimnt'; did you mean 'experiment'?", 0),
            0u);
  // Nothing near: the list only.
  EXPECT_EQ(s.For({"xyz"}),
            "unknown command 'xyz' (commands: probe, observe, experiment, console)");
}

TEST(CliChecksTest, SuggestsTheFlagMeant) {
  const SuggestApp s;
  EXPECT_EQ(s.For({"experiment", "--seeed", "3"}),
            "unknown flag '--seeed' for experiment; did you mean '--seed'?");
  // Flags of the program are valid after the command; values are skipped, '=' values too.
  EXPECT_EQ(s.For({"experiment", "--json", "--seed", "-3", "--log-level=info", "--no-progres"}),
            "unknown flag '--no-progres' for experiment; did you mean '--no-progress'?");
  EXPECT_EQ(s.For({"--jsn"}), "unknown flag '--jsn' for naoxcs-test; did you mean '--json'?");
  EXPECT_EQ(s.For({"probe", "--zzzzzz"}), "unknown flag '--zzzzzz' for probe");
}

TEST(CliChecksTest, NoSuggestionWhenEveryWordIsKnown) {
  const SuggestApp s;
  EXPECT_EQ(s.For({"experiment", "--seed", "4", "--json"}), "");
  EXPECT_EQ(s.For({}), "");
}

}  // namespace
}  // namespace naoxcs::cli
