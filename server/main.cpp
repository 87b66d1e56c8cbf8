#include <cstdlib>
#include <iostream>
#include <mutex>
#include <string>

#include "common/cli.hpp"
#include "common/cli_checks.hpp"
#include "common/dds/security_config.hpp"
#include "common/log.hpp"
#include "common/shutdown_signal.hpp"
#include "common/world_image_scenario.hpp"
#include "server/backend_registry.hpp"
#include "server/backends/naoqi_doctor.hpp"
#include "server/head_server.hpp"
#include "server/robot_name_claim.hpp"
#include "sim/scenario_file.hpp"

namespace {

std::string BackendHelp() {
  std::string help = "robot backend, one of:";
  for (const auto& info : naoxcs::server::RegisteredBackends()) {
    help += "\n    " + info.name + ": " + info.description;
  }
  return help;
}

}  // namespace

int main(int argc, char** argv) {
  naoxcs::ShutdownSignal shutdown;
  CLI::App app{"naoxcs robot server: drives a robot head (or a simulation of one) over DDS",
               "naoxcs-server"};
  naoxcs::cli::CommonOptions common;
  naoxcs::cli::AddCommonOptions(app, common);
  naoxcs::cli::AddSecurityOptions(app, "server");
  std::string backend_name(naoxcs::server::kDefaultBackend);
  naoxcs::server::BackendOptions backend;
  std::vector<std::string> names;
  for (const auto& info : naoxcs::server::RegisteredBackends()) names.push_back(info.name);
  app.add_option("--backend", backend_name, BackendHelp())
      ->check(CLI::IsMember(names))
      ->capture_default_str();
  app.add_option("--seed", backend.sim.seed, "seed of every random choice of a simulated world")
      ->capture_default_str();
  app.add_option("--scenario", backend.sim.scenario, "scenario name or file (sim)");
  app.add_option("--world-image", backend.sim.world_image,
                 "photograph wrapped around the robot (sim)")
      ->check(naoxcs::cli::RegularFile());
  app.add_option("--realtime", backend.sim.realtime_factor,
                 "pace the simulated clock: 0 = as fast as possible, 1 = like the robot")
      ->check(CLI::Range(0.0, 1000.0))
      ->capture_default_str();
  int naoqi_domain = -1;
  app.add_option("--naoqi-domain", naoqi_domain,
                 "naoqi-ros2: DDS domain of naoqi_driver (its ROS_DOMAIN_ID; default --domain). "
                 "Under --security it must differ from --domain")
      ->check(CLI::Range(0, 232));
  app.add_option("--naoqi-namespace", backend.naoqi.ros_namespace,
                 "ROS 2 namespace of naoqi_driver's topics (naoqi-ros2)");
  std::string robot_name;
  app.add_option("--robot-name", robot_name,
                 "this robot's name on the domain (default: host name and backend, with -PID "
                 "added when another server on the domain has it)");
  int name_check_ms = 600;
  app.add_option("--name-check-ms", name_check_ms,
                 "how long to look for other servers (and their names) before serving")
      ->check(CLI::Range(0, 60000))
      ->capture_default_str();
  bool check = false;
  app.add_flag("--check", check,
               "naoqi-ros2: compare what naoqi_driver offers with what the backend needs, print "
               "a checklist with the fix for each miss, exit 0 when all pass, 1 otherwise");
  app.add_flag("--require-driver", backend.naoqi.require_driver,
               "naoqi-ros2: exit 1 unless naoqi_driver's topics are found at start");
  bool best_effort_images = false;
  app.add_flag("--best-effort-images", best_effort_images,
               "naoqi-ros2: subscribe to the camera best effort (driver next to the server)");
  app.add_option("--width", backend.camera.width, "camera image width")
      ->check(CLI::Range(16, 4096))
      ->capture_default_str();
  app.add_option("--height", backend.camera.height, "camera image height")
      ->check(CLI::Range(16, 4096))
      ->capture_default_str();

  return naoxcs::cli::Run(app, argc, argv, common, [&] {
    naoxcs::server::HeadServerOptions options;
    options.domain_id = static_cast<std::uint32_t>(common.domain);
    backend.naoqi.domain =
        naoqi_domain >= 0 ? static_cast<std::uint32_t>(naoqi_domain) : options.domain_id;
    backend.naoqi.reliable_images = !best_effort_images;
    if (check) return naoxcs::server::RunBackendCheck(backend_name, backend, std::cout);
    // Cyclone DDS 0.10 loads the security plugins per domain: an unsecured participant (the
    // bridge to naoqi_driver, which speaks plain ROS 2) is refused in a domain that has a
    // secured one in the same process.
    if (backend_name == "naoqi-ros2" && naoxcs::dds::DefaultSecurity() &&
        backend.naoqi.domain == options.domain_id) {
      std::cerr << "naoxcs-server: --security with --backend naoqi-ros2 needs naoqi_driver on "
                   "another DDS domain: give --naoqi-domain N (the driver's ROS_DOMAIN_ID) "
                   "different from --domain "
                << options.domain_id << "\n";
      return 2;
    }
    options.executor.realtime_factor = backend.sim.realtime_factor;
    options.robot_name = naoxcs::server::ClaimRobotName(options.domain_id, robot_name, backend_name,
                                                        std::chrono::milliseconds(name_check_ms));
    if (backend_name == "sim") {
      // A photograph world reports itself as "world-image:FILE" (the console shows the file).
      options.scenario =
          !backend.sim.world_image.empty()
              ? naoxcs::msg::WorldImageScenarioName(backend.sim.world_image)
              : (backend.sim.scenario.empty() ? std::string(naoxcs::sim::kDefaultScenario)
                                              : backend.sim.scenario);
    }
    naoxcs::server::HeadServer server(naoxcs::server::MakeBackend(backend_name, backend), options);

    // Declared after `server`, so the callback is unregistered before the server goes.
    const auto stop = shutdown.OnShutdown([&server] { server.RequestStop(); });
    server.Run();
    if (common.json) {
      const auto status = server.status();
      naoxcs::cli::PrintJson({{"robot_name", status.robot_name},
                              {"backend", status.backend},
                              {"frames_published", status.frames_published},
                              {"commands_received", status.commands_received},
                              {"commands_rejected", status.commands_rejected},
                              {"commands_clamped", status.commands_clamped},
                              {"malformed_messages", status.malformed_messages},
                              {"commands_unleased", status.commands_unleased},
                              {"commands_out_of_order", status.commands_out_of_order},
                              {"commands_rate_limited", status.commands_rate_limited},
                              {"texts_too_long", status.texts_too_long},
                              {"samples_rejected", status.samples_rejected},
                              {"samples_lost", status.samples_lost},
                              {"robot_time_s", static_cast<double>(status.robot_time_ns) * 1e-9}});
    }
    return 0;
  });
}
