// Measures how fast the learning controller runs the paper's trials over the in-process link and
// over DDS (a naoxcs HeadServer on its own thread, loopback only), on the same runs with the same
// seeds, and prints steps per second of both and their ratio.
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <thread>

#include "client/experiment/experiment_runner.hpp"
#include "client/link/dds_robot_link.hpp"
#include "client/link/forwarding_robot_link.hpp"
#include "client/link/in_process_robot_link.hpp"
#include "common/cli.hpp"
#include "common/log.hpp"
#include "server/backend_registry.hpp"
#include "server/head_server.hpp"

namespace {

using namespace naoxcs;

struct Figures {
  std::uint64_t steps = 0;  ///< head commands (moves and resets)
  std::uint64_t trials = 0;
  double seconds = 0.0;
  double steps_per_s() const { return seconds > 0 ? static_cast<double>(steps) / seconds : 0.0; }
};

// A link that counts the commands it forwards.
class CountingLink final : public client::ForwardingRobotLink {
 public:
  CountingLink(client::RobotLink& link, std::uint64_t& count)
      : ForwardingRobotLink(link), count_(count) {}
  client::StepResult Execute(msg::HeadCommand command, std::chrono::milliseconds timeout) override {
    ++count_;
    return ForwardingRobotLink::Execute(std::move(command), timeout);
  }

 private:
  std::uint64_t& count_;
};

Figures Measure(client::RobotLink& link, const experiment::PresetSpec& preset, int runs) {
  Figures f;
  CountingLink counting(link, f.steps);
  const auto start = std::chrono::steady_clock::now();
  for (int r = 1; r <= runs; ++r) {
    const auto& condition = preset.conditions.front();
    const auto result = experiment::ExecuteRun(
        preset, condition, static_cast<std::uint32_t>(r),
        experiment::RunSeed(1, preset.name, condition.name, static_cast<std::uint32_t>(r)),
        counting, vision::GridConfig{}, {});
    f.trials += result.trials.size();
  }
  f.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"controller steps per second over the in-process link and over DDS",
               "naoxcs-bench-controller"};
  cli::CommonOptions common;
  cli::AddCommonOptions(app, common);
  std::string backend = "sim";
  std::string condition = "consistent-paper";
  int runs = 3;
  app.add_option("--backend", backend, "robot backend")->capture_default_str();
  app.add_option("--condition", condition, "table2 condition to run")->capture_default_str();
  app.add_option("--runs", runs, "runs of 22 trials on each link")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  return cli::Run(app, argc, argv, common, [&] {
    // Loopback only, and a discovery tag of our own unless the caller chose one.
    setenv("CYCLONEDDS_URI", (std::string("file://") + NAOXCS_CYCLONEDDS_CONFIG).c_str(), 0);
    setenv("NAOXCS_DDS_TAG", ("naoxcs-bench-" + std::to_string(::getpid())).c_str(), 0);
    experiment::PresetSpec preset = experiment::MakePreset("table2");
    std::erase_if(preset.conditions, [&](const auto& c) { return c.name != condition; });
    if (preset.conditions.empty()) throw std::invalid_argument("unknown condition " + condition);

    // Both links are built here by hand, not through client::OpenLink: the bench measures the two
    // side by side in one process (with its own HeadServer for the DDS one), while OpenLink opens
    // the one link a naoxcs-client command's flags choose, inside that command's context.
    server::BackendOptions options;
    client::InProcessRobotLink in_process(server::MakeBackend(backend, options));
    Measure(in_process, preset, 1);  // warm-up: the backend builds its render caches
    const Figures local = Measure(in_process, preset, runs);

    server::HeadServerOptions server_options;
    server_options.domain_id = static_cast<std::uint32_t>(common.domain);
    server::HeadServer server(server::MakeBackend(backend, options), server_options);
    std::thread serving([&server] { server.Run(); });
    Figures remote;
    try {
      client::DdsLinkOptions link_options;
      link_options.domain_id = static_cast<std::uint32_t>(common.domain);
      client::DdsRobotLink dds(link_options);
      Measure(dds, preset, 1);  // warm-up, as for the in-process link
      remote = Measure(dds, preset, runs);
    } catch (...) {
      server.RequestStop();
      serving.join();
      throw;
    }
    server.RequestStop();
    serving.join();

    const double ratio = local.steps_per_s() > 0 ? remote.steps_per_s() / local.steps_per_s() : 0;
    if (common.json) {
      cli::PrintJson({{"backend", backend},
                      {"condition", condition},
                      {"runs", runs},
                      {"in_process",
                       {{"steps", local.steps},
                        {"trials", local.trials},
                        {"seconds", local.seconds},
                        {"steps_per_s", local.steps_per_s()}}},
                      {"dds",
                       {{"steps", remote.steps},
                        {"trials", remote.trials},
                        {"seconds", remote.seconds},
                        {"steps_per_s", remote.steps_per_s()}}},
                      {"dds_over_in_process", ratio}});
    } else {
      std::cout << "backend " << backend << ", " << condition << ", " << runs << " runs\n"
                << "in-process: " << local.steps << " steps in " << local.seconds
                << " s = " << local.steps_per_s() << " steps/s\n"
                << "DDS:        " << remote.steps << " steps in " << remote.seconds
                << " s = " << remote.steps_per_s() << " steps/s\n"
                << "DDS / in-process: " << ratio << "\n";
    }
    return 0;
  });
}
