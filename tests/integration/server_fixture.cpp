#include "tests/integration/server_fixture.hpp"

#include <signal.h>
#include <unistd.h>

#include <utility>

#include "tests/dds/dds_test_environment.hpp"

namespace naoxcs::testing {

std::string Binary(const char* name) {
  return std::string(NAOXCS_BINARY_DIR) + "/bin/" + name;
}

std::string OutputPrefix(const std::string& what) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string test = info != nullptr ? info->name() : "suite";
  return std::string(NAOXCS_BINARY_DIR) + "/tests/integration/" + test + "-" + what + "-" +
         std::to_string(::getpid());
}

std::string Describe(const ChildProcess& process) {
  return "stdout:\n" + process.ReadStdout() + "\nstderr:\n" + process.ReadStderr();
}

ServerFixture::ServerFixture(Isolation isolation) {
  if (isolation == Isolation::kDomain) {
    domain_ = IsolateDdsByDomain();
  } else {
    IsolateDds();
  }
}

std::unique_ptr<ChildProcess> ServerFixture::StartServer(std::vector<std::string> args) {
  std::vector<std::string> argv{Binary("naoxcs-server")};
  for (std::string& arg : args) argv.push_back(std::move(arg));
  return std::make_unique<ChildProcess>(std::move(argv), OutputPrefix("server"));
}

void ServerFixture::StopServer(ChildProcess& server) {
  server.Signal(SIGTERM);
  const auto code = server.WaitExit(kStopBound);
  ASSERT_TRUE(code.has_value()) << "server ignored SIGTERM\n" << Describe(server);
  EXPECT_EQ(*code, 0) << Describe(server);
}

}  // namespace naoxcs::testing
