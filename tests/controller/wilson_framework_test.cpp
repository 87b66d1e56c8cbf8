#include "client/controller/wilson_framework.hpp"

#include <gtest/gtest.h>

namespace naoxcs::controller {
namespace {

TEST(WilsonFrameworkTest, AlternatesExploreAndExploitWhateverHappens) {
  WilsonFramework framework;
  std::vector<TrialKind> kinds;
  for (int i = 0; i < 6; ++i) {
    kinds.push_back(framework.NextTrial());
    const bool goal = i % 4 == 1;
    framework.OnTrialEnd({framework.NextTrial(), goal, goal ? "000010000" : "", 2});
  }
  EXPECT_EQ(kinds, (std::vector<TrialKind>{TrialKind::kExplore, TrialKind::kExploit,
                                           TrialKind::kExplore, TrialKind::kExploit,
                                           TrialKind::kExplore, TrialKind::kExploit}));
  EXPECT_EQ(framework.state(), FrameworkState::kLearning);
}

TEST(WilsonFrameworkTest, AsksForTheChangeOnceAfterTheFirstSuccessfulExploit) {
  WilsonFramework framework;
  EXPECT_FALSE(framework.OnTrialEnd({TrialKind::kExplore, true, "000010000", 2}).request_change);
  EXPECT_FALSE(framework.OnTrialEnd({TrialKind::kExploit, false, "", 5}).request_change);
  framework.OnTrialEnd({TrialKind::kExplore, false, "", 5});
  const FrameworkDecision d = framework.OnTrialEnd({TrialKind::kExploit, true, "000010000", 2});
  EXPECT_TRUE(d.request_change);
  EXPECT_FALSE(d.announce);
  framework.OnChangeRequested();
  framework.OnTrialEnd({TrialKind::kExplore, false, "", 5});
  EXPECT_FALSE(framework.OnTrialEnd({TrialKind::kExploit, true, "000010000", 2}).request_change);
  EXPECT_TRUE(framework.OnEnvironmentChanged().start_relearning);
}

}  // namespace
}  // namespace naoxcs::controller
