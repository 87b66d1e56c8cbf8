#include "client/xcs/parameters.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace naoxcs::xcs {
namespace {

TEST(ParametersTest, DefaultsAreValid) {
  EXPECT_TRUE(Parameters{}.Problems().empty());
  EXPECT_NO_THROW(Parameters{}.Validate());
}

TEST(ParametersTest, ValidateNamesEveryBadField) {
  Parameters p;
  p.population_size = 0;
  p.beta_p = 0;
  p.beta_eps = 1.5;
  p.beta_f = -1;
  p.gamma = 2;
  p.p_hash = -0.1;
  const auto problems = p.Problems();
  EXPECT_EQ(problems.size(), 6U);
  try {
    p.Validate();
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    for (const char* name :
         {"N = 0", "beta_p = 0", "beta_eps = 1.5", "beta_F = -1", "gamma = 2", "P_hash = -0.1"}) {
      EXPECT_NE(message.find(name), std::string::npos) << name << " missing in " << message;
    }
  }
}

TEST(ParametersTest, NaoPaperPresetIsTableOne) {
  const Parameters p = Preset("nao-paper");
  EXPECT_EQ(p.population_size, 100);
  EXPECT_DOUBLE_EQ(p.gamma, 0.7);
  EXPECT_DOUBLE_EQ(p.beta_p, 0.2);
  EXPECT_DOUBLE_EQ(p.beta_eps, 0.2);
  EXPECT_DOUBLE_EQ(p.beta_f, 0.2);
  EXPECT_DOUBLE_EQ(p.chi, 0.8);
  EXPECT_DOUBLE_EQ(p.mu, 0.04);
  EXPECT_DOUBLE_EQ(p.epsilon_0, 10);
  EXPECT_DOUBLE_EQ(p.alpha, 0.1);
  EXPECT_DOUBLE_EQ(p.nu, 5);
  EXPECT_DOUBLE_EQ(p.prediction_initial, 10);
  EXPECT_DOUBLE_EQ(p.error_initial, 0);
  EXPECT_DOUBLE_EQ(p.fitness_initial, 0.01);
  EXPECT_DOUBLE_EQ(p.p_hash, 0.6);
  EXPECT_DOUBLE_EQ(p.theta_ga, 5);
  EXPECT_DOUBLE_EQ(p.theta_del, 20);
  // Section III-F: GA subsumption; action set subsumption is not in the paper.
  EXPECT_TRUE(p.do_ga_subsumption);
  EXPECT_FALSE(p.do_action_set_subsumption);
  EXPECT_TRUE(p.Problems().empty());
}

// mux20 is butz-wilson with exactly the five values docs/xcs-validation.md measured changed.
TEST(ParametersTest, Mux20PresetChangesFiveButzWilsonValues) {
  Parameters expected = Preset("butz-wilson");
  expected.population_size = 2000;
  expected.p_hash = 0.5;
  expected.crossover = CrossoverKind::kUniform;
  expected.theta_ga = 12;
  expected.mu = 0.02;
  EXPECT_EQ(Preset("mux20"), expected);
}

TEST(ParametersTest, EveryPresetIsValidAndUnknownIsRefused) {
  for (const auto& name : PresetNames()) {
    EXPECT_TRUE(Preset(name).Problems().empty()) << name;
  }
  EXPECT_EQ(Preset("wilson-woods2").population_size, 800);
  EXPECT_THROW(Preset("nope"), std::invalid_argument);
}

TEST(ParametersTest, SetParameterReadsBackEveryValue) {
  Parameters p = Preset("nao-paper");
  p.selection = ParentSelection::kTournament;
  p.crossover = CrossoverKind::kUniform;
  p.beta_p = 0.123456789012345678;
  Parameters q;
  for (const auto& [key, value] : ParameterValues(p)) {
    SetParameter(q, key, value);
  }
  EXPECT_EQ(p, q);
}

TEST(ParametersTest, SetParameterNamesBadKeysAndValues) {
  Parameters p;
  SetParameter(p, "beta", "0.5");
  EXPECT_DOUBLE_EQ(p.beta_p, 0.5);
  EXPECT_DOUBLE_EQ(p.beta_f, 0.5);
  EXPECT_THROW(SetParameter(p, "beta_q", "0.1"), std::invalid_argument);
  try {
    SetParameter(p, "N", "many");
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("parameter N"), std::string::npos) << e.what();
  }
  EXPECT_THROW(SetParameter(p, "selection", "best"), std::invalid_argument);
}

}  // namespace
}  // namespace naoxcs::xcs
