#include "client/xcs/serialization.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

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
  } catch (const std::runtime_error& e) {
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
  // A save that cannot be written throws and leaves no file behind.
  EXPECT_THROW(a.Save(dir / "missing" / "pop.txt"), std::runtime_error);
  // A corrupt file is refused and stays as it was.
  { std::ofstream(path) << "naoxcs-xcs 1\ninput_length x\n"; }
  EXPECT_THROW(Xcs::Load(path), std::runtime_error);
  std::ifstream in(path);
  std::stringstream content;
  content << in.rdbuf();
  EXPECT_EQ(content.str(), "naoxcs-xcs 1\ninput_length x\n");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace naoxcs::xcs
