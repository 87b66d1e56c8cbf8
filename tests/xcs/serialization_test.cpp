#include "client/xcs/serialization.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <streambuf>

#include <unistd.h>

#include "client/xcs/multiplexer.hpp"

namespace naoxcs::xcs {
namespace {

Xcs Trained() {
  Parameters p = Preset("nao-paper");
  p.population_size = 400;
  p.selection = ParentSelection::kTournament;
  Xcs xcs(p, 6, 2, 11);
  const Multiplexer mux(6);
  Random inputs(5);
  for (int i = 0; i < 1500; ++i) {
    const BitString input = mux.RandomInput(inputs);
    xcs.FormMatchSet(input);
    const int action = xcs.SelectAction(RandomActionSelector());
    xcs.FormActionSet(action);
    xcs.Reward(mux.Reward(input, action), true);
  }
  return xcs;
}

std::string Text(const Xcs& xcs) {
  std::ostringstream out;
  xcs.Save(out);
  return out.str();
}

std::string LoadError(const std::string& text) {
  std::istringstream in(text);
  try {
    Xcs::Load(in, "pop.txt");
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

// Replaces the first line starting with `prefix`.
std::string ReplaceLine(const std::string& text, const std::string& prefix,
                        const std::string& line) {
  const auto at = text.find("\n" + prefix) + 1;
  const auto end = text.find('\n', at);
  return text.substr(0, at) + line + text.substr(end);
}

TEST(SerializationTest, SaveLoadGivesAnEqualSystem) {
  const Xcs a = Trained();
  const std::string text = Text(a);
  std::istringstream in(text);
  Xcs b = Xcs::Load(in);
  EXPECT_EQ(Text(b), text);
  EXPECT_EQ(b.parameters(), a.parameters());
  EXPECT_EQ(b.time_step(), a.time_step());
  ASSERT_EQ(b.macro_size(), a.macro_size());
  for (std::size_t i = 0; i < a.macro_size(); ++i) {
    EXPECT_EQ(b.population()[i], a.population()[i]);
  }
}

TEST(SerializationTest, LoadedSystemContinuesExactlyLikeTheOriginal) {
  Xcs a = Trained();
  std::istringstream in(Text(a));
  Xcs b = Xcs::Load(in);
  const Multiplexer mux(6);
  for (Xcs* x : {&a, &b}) {
    Random inputs(8);
    for (int i = 0; i < 500; ++i) {
      const BitString input = mux.RandomInput(inputs);
      x->FormMatchSet(input);
      const int action = x->SelectAction(RandomActionSelector());
      x->FormActionSet(action);
      x->Reward(mux.Reward(input, action), true);
    }
  }
  EXPECT_EQ(Text(a), Text(b));
}

TEST(SerializationTest, RefusesUnknownVersionNamingTheLine) {
  const std::string text = ReplaceLine(Text(Trained()), "naoxcs-xcs", "naoxcs-xcs 3");
  EXPECT_NE(LoadError(text).find("pop.txt:2: unsupported format version 3"), std::string::npos)
      << LoadError(text);
}

// A version 1 file (before update_order, offspring_fitness and GA_subsumption_fallback existed)
// loads with the behaviour it was learned with, whatever today's defaults are.
TEST(SerializationTest, ReadsVersionOneWithItsBehaviour) {
  Xcs a = Trained();
  Parameters p = a.parameters();
  p.update_order = UpdateOrder::kErrorFirst;
  p.offspring_fitness = OffspringFitness::kPerMicro;
  p.ga_subsumption_fallback = true;
  a.set_parameters(p);
  std::string text = ReplaceLine(Text(a), "naoxcs-xcs", "naoxcs-xcs 1");
  for (const std::string key : {"offspring_fitness", "update_order", "GA_subsumption_fallback"}) {
    const auto at = text.find("\nparameter " + key + " ") + 1;
    text.erase(at, text.find('\n', at) + 1 - at);
  }
  const std::string body = text.substr(0, text.find("checksum "));
  std::uint64_t hash = 0xcbf29ce484222325ULL;  // FNV-1a, as serialization.hpp specifies
  for (const unsigned char c : body) {
    hash = (hash ^ c) * 0x100000001b3ULL;
  }
  char checksum[32];
  std::snprintf(checksum, sizeof checksum, "checksum %016llx\n",
                static_cast<unsigned long long>(hash));
  std::istringstream in(body + checksum);
  const Xcs b = Xcs::Load(in, "v1.txt");
  EXPECT_EQ(b.parameters().update_order, UpdateOrder::kPredictionFirst);
  EXPECT_EQ(b.parameters().offspring_fitness, OffspringFitness::kWhole);
  EXPECT_FALSE(b.parameters().ga_subsumption_fallback);
  EXPECT_EQ(b.parameters().beta_p, a.parameters().beta_p);
  EXPECT_EQ(b.macro_size(), a.macro_size());
}

TEST(SerializationTest, RefusesCorruptLinesNamingThem) {
  const std::string good = Text(Trained());
  EXPECT_NE(LoadError(ReplaceLine(good, "parameter gamma", "parameter gamma x"))
                .find(":" + std::to_string(7 + 10) + ":"),
            std::string::npos)
      << LoadError(ReplaceLine(good, "parameter gamma", "parameter gamma x"));
  EXPECT_NE(LoadError(ReplaceLine(good, "parameter gamma", "parameter gamma 3")).find("gamma"),
            std::string::npos);
  // A damaged classifier value that still parses is caught by the checksum.
  const auto at = good.find("\nclassifiers ");
  const auto line = good.find('\n', at + 1) + 1;
  std::string damaged = good;
  damaged[line] = damaged[line] == '#' ? '0' : '#';
  EXPECT_NE(LoadError(damaged).find("checksum mismatch"), std::string::npos) << LoadError(damaged);
  // A malformed classifier line is named by its number.
  std::string malformed = good;
  malformed.insert(line, "zz ");
  EXPECT_NE(LoadError(malformed).find("9 fields"), std::string::npos) << LoadError(malformed);
}

TEST(SerializationTest, RefusesTruncatedAndForeignFiles) {
  const std::string good = Text(Trained());
  EXPECT_NE(LoadError(good.substr(0, good.size() / 2)).find("pop.txt:"), std::string::npos);
  EXPECT_NE(LoadError(good.substr(0, good.rfind("checksum"))).find("truncated"), std::string::npos);
  EXPECT_NE(LoadError("hello\n").find("not a naoxcs XCS population file"), std::string::npos);
  EXPECT_NE(LoadError(good + "extra\n").find("unexpected text"), std::string::npos);
}

TEST(SerializationTest, FileSaveIsAtomicAndFailedLoadLeavesFileAlone) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) /
                                    ("naoxcs_serialization_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / "pop.txt";
  const Xcs a = Trained();
  a.Save(path);
  EXPECT_FALSE(std::filesystem::exists(dir / "pop.txt.tmp"));
  EXPECT_EQ(Text(Xcs::Load(path)), Text(a));
  // A save that cannot be written (its folder would have to be made inside a plain file) throws
  // and leaves no file behind.
  EXPECT_THROW(a.Save(path / "pop.txt"), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(dir / "pop.txt.tmp"));
  // A corrupt file is refused and stays as it was.
  { std::ofstream(path) << "naoxcs-xcs 1\ninput_length x\n"; }
  EXPECT_THROW(Xcs::Load(path), std::runtime_error);
  std::ifstream in(path);
  std::stringstream content;
  content << in.rdbuf();
  EXPECT_EQ(content.str(), "naoxcs-xcs 1\ninput_length x\n");
  std::filesystem::remove_all(dir);
}

// Crafted population files: what an attacker who read serialization.hpp writes.

// The file with the line starting `prefix` replaced and a correct checksum: what an attacker who
// read serialization.hpp writes.
std::string Crafted(const std::string& saved, const std::string& prefix, const std::string& line) {
  const auto at = saved.find("\n" + prefix) + 1;
  const auto end = saved.find('\n', at);
  std::string body = saved.substr(0, at) + line + saved.substr(end, saved.rfind("checksum ") - end);
  return body + ChecksumLine(body);
}

// The first classifier line of `saved`, with field `index` (0 = condition) set to `value`.
std::string WithField(const std::string& saved, int index, const std::string& value) {
  const auto at = saved.find('\n', saved.find("\nclassifiers ") + 1) + 1;
  std::istringstream fields(saved.substr(at, saved.find('\n', at) - at));
  std::string line;
  std::string field;
  for (int i = 0; fields >> field; ++i) line += (i == 0 ? "" : " ") + (i == index ? value : field);
  return Crafted(saved, saved.substr(at, saved.find('\n', at) - at), line);
}

int LineOf(const std::string& text, const std::string& prefix) {
  const auto at = text.find("\n" + prefix);
  return 2 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

TEST(SerializationTest, CraftedFilesWithAGoodChecksumStillLoadWhenInRange) {
  const std::string saved = Text(Trained());
  EXPECT_EQ(LoadError(Crafted(saved, "ga_count", "ga_count 7")), "no error");
  EXPECT_EQ(LoadError(WithField(saved, 2, "500")), "no error");
}

TEST(SerializationTest, NonFiniteStatisticsAreRefusedNamingTheLine) {
  const std::string saved = Text(Trained());
  const std::string line = ":" + std::to_string(LineOf(saved, "classifiers ") + 1) + ": ";
  for (const auto& [index, name] : {std::pair{2, "prediction"}, std::pair{3, "error"},
                                    std::pair{4, "fitness"}, std::pair{7, "action-set size"}}) {
    for (const char* value : {"nan", "inf", "-inf", "1e308"}) {
      const std::string error = LoadError(WithField(saved, index, value));
      EXPECT_NE(error.find("pop.txt" + line + name), std::string::npos)
          << name << " = " << value << ": " << error;
    }
  }
}

TEST(SerializationTest, EveryClassifierFieldIsRangeChecked) {
  const std::string saved = Text(Trained());
  const auto refused = [&](int index, const std::string& value, const std::string& what) {
    const std::string error = LoadError(WithField(saved, index, value));
    EXPECT_NE(error.find(what), std::string::npos) << index << " = " << value << ": " << error;
  };
  refused(1, "2", "action \"2\" is outside [0, 1]");
  refused(1, "-1", "action");
  refused(3, "-0.5", "error");
  refused(4, "-1", "fitness");
  refused(4, "1000", "fitness");  // more than numerosity micro-classifiers of fitness <= 1
  refused(5, "-3", "experience");
  refused(6, "-1", "time stamp");
  refused(6, "99999999", "time stamp");  // after the population's own time step
  refused(7, "-1", "action-set size");
  refused(8, "0", "numerosity");
  refused(8, "2147483647", "numerosity");
}

TEST(SerializationTest, HugeCountsAreRefusedBeforeAllocating) {
  const std::string saved = Text(Trained());
  const auto error = [&](const std::string& prefix, const std::string& line) {
    return LoadError(Crafted(saved, prefix, line));
  };
  const std::string actions = error("actions", "actions 2147483647");
  EXPECT_NE(actions.find("pop.txt:" + std::to_string(LineOf(saved, "actions")) +
                         ": actions \"2147483647\" is outside [1, 65536]"),
            std::string::npos)
      << actions;
  EXPECT_NE(error("input_length", "input_length 18446744073709551615").find("input_length"),
            std::string::npos);
  EXPECT_NE(error("classifiers", "classifiers 18446744073709551615").find("classifiers"),
            std::string::npos);
  EXPECT_NE(error("time_step", "time_step -5").find("time_step"), std::string::npos);
  EXPECT_NE(error("covering_count", "covering_count -1").find("covering_count"), std::string::npos);
  // A field of megabytes is not quoted whole.
  EXPECT_LT(error("ga_count", "ga_count " + std::string(1 << 20, '9')).size(), 300u);
}

TEST(SerializationTest, AStreamBeyondTheSizeLimitIsRefusedUnread) {
  // Like /dev/zero: a stream that never ends and has no newline.
  class Zeros : public std::streambuf {
   protected:
    int_type underflow() override {
      std::fill(std::begin(block_), std::end(block_), '\0');
      setg(block_, block_, block_ + sizeof block_);
      return traits_type::to_int_type(block_[0]);
    }

   private:
    char block_[4096];
  } zeros;
  std::istream endless(&zeros);
  std::string error;
  try {
    Xcs::Load(endless, "pop.txt");
  } catch (const std::runtime_error& e) {
    error = e.what();
  }
  EXPECT_NE(error.find("pop.txt: larger than the limit"), std::string::npos) << error;
}

TEST(SerializationTest, ARefusedFileLeavesTheCallersSystemAlone) {
  const std::string saved = Text(Trained());
  std::istringstream good(saved);
  Xcs held = Xcs::Load(good, "good.pop");
  std::ostringstream before;
  held.Save(before);
  std::istringstream bad(WithField(saved, 2, "nan"));
  try {
    held = Xcs::Load(bad, "bad.pop");
    FAIL() << "a NaN prediction was loaded";
  } catch (const std::runtime_error&) {
  }
  std::ostringstream after;
  held.Save(after);
  EXPECT_EQ(after.str(), before.str());
}

}  // namespace
}  // namespace naoxcs::xcs
