// naoxcs-bench-network: the lockstep probe and a one-run experiment between two test hosts
// (network namespaces; root only) per link condition, frame_relay impairing the link. Prints
// the probe's step round trip (p50, p99, max) and the experiment's wall time per condition.
//
//   sudo build/bin/naoxcs-bench-network [--steps 500] [--untuned] [--condition NAME ...]
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/integration/network/host_session.hpp"
#include "tests/integration/server_fixture.hpp"

namespace {

using naoxcs::testing::HostSession;
using naoxcs::testing::TestHosts;

struct Condition {
  std::string name;
  bool relayed;
  HostSession::Impairment impairment;
};

std::vector<Condition> Conditions() {
  return {
      {"plain", false, {}},
      {"delay-20ms", true, {.delay_ms = 20}},
      {"loss-5%", true, {.loss = 0.05}},
      {"delay-20+-5ms-reorder-25%-loss-5%",
       true,
       {.delay_ms = 20, .jitter_ms = 5, .reorder = 0.25, .loss = 0.05}},
      {"loss-30%", true, {.loss = 0.30}},
  };
}

int Measure(const Condition& condition, int steps, bool tuned, bool experiment) {
  HostSession session(condition.relayed ? TestHosts::Layout::kRelayed : TestHosts::Layout::kDirect,
                      "naoxcs-bench-" + std::to_string(::getpid()));
  session.hosts().UseNetworkConfig(tuned);
  if (condition.relayed) session.StartRelay(condition.impairment);
  session.StartServer();
  auto probe = session.StartClient({"probe", "--steps", std::to_string(steps), "--json",
                                    "--connect-timeout-ms", "30000", "--timeout-ms", "30000"},
                                   0, "bench-probe");
  const auto code = probe->WaitExit(std::chrono::minutes(20));
  std::string figures = "probe failed: " + probe->ReadStderr();
  if (code == 0) {
    const auto j = nlohmann::json::parse(probe->ReadStdout());
    const auto& rt = j["round_trip"];
    char line[200];
    std::snprintf(line, sizeof line, "p50 %7.1f ms  p99 %7.1f ms  max %7.1f ms  (%d steps)",
                  rt["p50_ms"].get<double>(), rt["p99_ms"].get<double>(),
                  rt["max_ms"].get<double>(), rt["count"].get<int>());
    figures = line;
  }
  std::string run = "";
  if (experiment) {
    const auto out = naoxcs::testing::FreshFolder("bench-" + condition.name);
    const auto start = std::chrono::steady_clock::now();
    auto client = session.StartExperiment(out, 1);
    const auto exit = client->WaitExit(std::chrono::minutes(20));
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    char line[100];
    std::snprintf(line, sizeof line, "  experiment %s in %.1f s", exit == 0 ? "ok" : "FAILED",
                  seconds);
    run = line;
    if (exit != 0) run += "\n  experiment's stderr:\n" + client->ReadStderr();
  }
  std::cout << condition.name << ": " << figures << run << std::endl;
  return code == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  int steps = 500;
  bool untuned = false, experiment = false;
  std::vector<std::string> wanted;
  CLI::App app("naoxcs-bench-network: probe step latency between test hosts per link condition");
  app.add_option("--steps", steps, "probe steps per condition")->check(CLI::Range(1, 100000));
  app.add_flag("--untuned", untuned, "Cyclone's defaults instead of config/cyclonedds-network.xml");
  app.add_flag("--experiment", experiment, "also time a one-run table2 experiment");
  app.add_option("--condition", wanted, "only these conditions (repeatable)");
  CLI11_PARSE(app, argc, argv);
  if (const std::string why = TestHosts::WhyUnavailable(); !why.empty()) {
    std::cerr << "naoxcs-bench-network: " << why << "\n";
    return 2;
  }
  std::cout << "config: " << (untuned ? "Cyclone defaults" : "config/cyclonedds-network.xml")
            << "\n";
  int failures = 0;
  for (const Condition& c : Conditions()) {
    bool selected = wanted.empty();
    for (const auto& w : wanted) selected = selected || w == c.name;
    if (selected) failures += Measure(c, steps, !untuned, experiment);
  }
  return failures == 0 ? 0 : 1;
}
