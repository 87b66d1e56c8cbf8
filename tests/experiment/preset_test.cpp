#include "client/experiment/preset.hpp"

#include <gtest/gtest.h>

namespace naoxcs::experiment {
namespace {

TEST(PresetTest, Table2HasThePapersFiveConditionsAndNumbers) {
  const PresetSpec p = MakePreset("table2");
  EXPECT_NO_THROW(p.Validate());
  ASSERT_EQ(p.conditions.size(), 5u);
  EXPECT_EQ(p.initial_scenario, "two-left");
  EXPECT_EQ(p.training_trials, 20u);
  EXPECT_EQ(p.test_trials, 2u);
  const std::vector<std::string> names = {"uniform-wilson", "semi-uniform-wilson",
                                          "semi-uniform-paper", "consistent-wilson",
                                          "consistent-paper"};
  const std::vector<double> seconds = {34.2, 30.5, 24.4, 20.2, 19.5};
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(p.conditions[i].name, names[i]);
    ASSERT_TRUE(p.conditions[i].paper_seconds.has_value());
    EXPECT_DOUBLE_EQ(*p.conditions[i].paper_seconds, seconds[i]);
  }
}

TEST(PresetTest, RelearnComparesLearningRatesAfterTheChange) {
  const PresetSpec p = MakePreset("relearn");
  EXPECT_NO_THROW(p.Validate());
  EXPECT_EQ(p.initial_scenario, "two-up-two-left");
  EXPECT_EQ(p.change.kind, msg::EnvironmentChangeKind::kScenario);
  EXPECT_EQ(p.change.scenario, "three-right");
  ASSERT_GE(p.conditions.size(), 2u);
  EXPECT_EQ(p.conditions[0].controller.relearning_rates,
            (controller::LearningRates{0.2, 0.2, 0.2}));
  EXPECT_EQ(p.conditions[1].controller.relearning_rates,
            (controller::LearningRates{0.8, 0.2, 0.2}));
  for (const ConditionSpec& c : p.conditions) {
    EXPECT_EQ(c.controller.rates, (controller::LearningRates{0.2, 0.2, 0.2}));
    EXPECT_EQ(c.controller.framework, controller::FrameworkKind::kPaper);
  }
}

TEST(PresetTest, UnknownPresetListsTheKnownOnes) {
  try {
    MakePreset("table3");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("table2"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("relearn"), std::string::npos);
  }
}

TEST(PresetTest, ValidateNamesBadFields) {
  PresetSpec p = MakePreset("table2");
  p.conditions[1].name = p.conditions[0].name;
  p.conditions[2].controller.trial.max_steps = 0;
  try {
    p.Validate();
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("appears twice"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("max_steps"), std::string::npos) << e.what();
  }
}

TEST(PresetTest, ParseChangeReadsEveryKind) {
  const ChangeSpec scenario = ParseChange("scenario:three-right");
  EXPECT_EQ(scenario.change.kind, msg::EnvironmentChangeKind::kScenario);
  EXPECT_EQ(scenario.change.scenario, "three-right");
  const ChangeSpec rotate = ParseChange("rotate:-0.3");
  EXPECT_EQ(rotate.change.kind, msg::EnvironmentChangeKind::kRotateBody);
  EXPECT_DOUBLE_EQ(rotate.change.yaw_rad, -0.3);
  const ChangeSpec move = ParseChange("move:0.2,-0.1");
  EXPECT_EQ(move.change.kind, msg::EnvironmentChangeKind::kMoveTarget);
  EXPECT_DOUBLE_EQ(move.change.yaw_rad, 0.2);
  EXPECT_DOUBLE_EQ(move.change.pitch_rad, -0.1);
  EXPECT_NE(move.description.find("0.2"), std::string::npos);
}

TEST(PresetTest, ParseChangeRefusesWhatItCannotRead) {
  for (const char* text : {"", "rotate", "rotate:", "rotate:abc", "rotate:0.1x", "rotate:nan",
                           "rotate:9", "move:0.1", "move:0.1,2", "scenario:", "turn:0.1"}) {
    try {
      ParseChange(text);
      ADD_FAILURE() << "'" << text << "' was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("scenario:NAME"), std::string::npos) << e.what();
    }
  }
}

TEST(PresetTest, UseWorldReplacesTheScenarioAndTheChange) {
  PresetSpec p = MakePreset("relearn");
  UseWorld(p, "", std::nullopt);
  EXPECT_EQ(p.initial_scenario, "two-up-two-left");
  EXPECT_EQ(p.change.scenario, "three-right");
  UseWorld(p, "world-image", ParseChange("rotate:0.3"));
  EXPECT_EQ(p.initial_scenario, "world-image");
  EXPECT_NE(p.description.find("world image"), std::string::npos) << p.description;
  EXPECT_EQ(p.change.kind, msg::EnvironmentChangeKind::kRotateBody);
  EXPECT_EQ(p.change_description, ParseChange("rotate:0.3").description);
  EXPECT_NO_THROW(p.Validate());
}

}  // namespace
}  // namespace naoxcs::experiment
