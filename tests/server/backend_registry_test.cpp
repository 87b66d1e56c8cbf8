#include "server/backend_registry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

namespace naoxcs::server {
namespace {

TEST(BackendRegistryTest, MakesEveryRegisteredBackendUnderItsName) {
  const auto backends = RegisteredBackends();
  ASSERT_FALSE(backends.empty());
  for (const BackendInfo& info : backends) {
    EXPECT_FALSE(info.description.empty()) << info.name;
    const auto backend = MakeBackend(info.name, BackendOptions{});
    ASSERT_NE(backend, nullptr) << info.name;
    EXPECT_EQ(backend->name(), info.name);
  }
}

TEST(BackendRegistryTest, DefaultBackendIsRegistered) {
  const auto backends = RegisteredBackends();
  EXPECT_TRUE(std::any_of(backends.begin(), backends.end(),
                          [](const BackendInfo& info) { return info.name == kDefaultBackend; }));
}

TEST(BackendRegistryTest, UnknownNameListsTheKnownOnes) {
  try {
    MakeBackend("no-such-robot", BackendOptions{});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("no-such-robot"), std::string::npos) << what;
    EXPECT_NE(what.find("mock"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace naoxcs::server
