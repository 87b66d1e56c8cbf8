// Lockstep over DDS against naoxcs-server (mock backend), unsecured and under DDS Security
// (scripts/make-keystore.sh's governance: frames and commands encrypted, state signed), in
// alternating runs of one process so both see the same machine load.
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "client/link/dds_robot_link.hpp"
#include "client/link/latency_summary.hpp"
#include "common/child_process.hpp"
#include "common/cli.hpp"
#include "common/dds/security_config.hpp"
#include "common/log.hpp"

namespace {

using namespace std::chrono_literals;

struct Options {
  int steps = 2000;
  int warmup = 100;
  int runs = 3;
  int width = 320;
  int height = 240;
  std::string server = NAOXCS_SERVER_PATH;
};

// A keystore made by scripts/make-keystore.sh in a fresh temporary folder, removed at the end.
class BenchKeystore {
 public:
  BenchKeystore() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "naoxcs-bench-keystore-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    root_ = pattern;
    naoxcs::ChildProcess script(
        {std::string(NAOXCS_SOURCE_DIR) + "/scripts/make-keystore.sh", dir().string()},
        {.stdout_path = (root_ / "make-keystore.log").string(),
         .stderr_path = (root_ / "make-keystore.err").string()});
    if (script.Wait() != 0) {
      throw std::runtime_error("scripts/make-keystore.sh failed: " + script.ReadStderr());
    }
  }
  ~BenchKeystore() {
    std::error_code ignored;
    std::filesystem::remove_all(root_, ignored);
  }
  BenchKeystore(const BenchKeystore&) = delete;
  BenchKeystore& operator=(const BenchKeystore&) = delete;
  std::filesystem::path dir() const { return root_ / "keystore"; }

 private:
  std::filesystem::path root_;
};

struct Run {
  double steps_per_s = 0.0;
  double p50_ms = 0.0;
  double p99_ms = 0.0;
};

Run Lockstep(const Options& options, std::uint32_t domain,
             const std::optional<naoxcs::dds::SecurityConfig>& keystore) {
  std::vector<std::string> argv{options.server,
                                "--backend",
                                "mock",
                                "--domain",
                                std::to_string(domain),
                                "--width",
                                std::to_string(options.width),
                                "--height",
                                std::to_string(options.height),
                                "--log-level",
                                "warn"};
  if (keystore) {
    argv.insert(argv.end(), {"--security", keystore->keystore.string(), "--identity", "server"});
  }
  const std::string log = "/tmp/naoxcs-bench-secure-server-" + std::to_string(::getpid());
  naoxcs::ChildProcess server(argv, {.stdout_path = log + ".out", .stderr_path = log + ".err"});
  naoxcs::dds::SetDefaultSecurity(keystore);
  naoxcs::client::DdsRobotLink link(naoxcs::client::DdsLinkOptions{domain, 60s, {}});
  naoxcs::msg::HeadCommand command;
  command.kind = naoxcs::msg::HeadCommandKind::kStep;
  std::vector<double> round_trips_ms;
  const int total = options.warmup + options.steps;
  auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < total; ++i) {
    if (i == options.warmup) start = std::chrono::steady_clock::now();
    command.direction = i % 2 == 0 ? naoxcs::msg::Direction::kLeft : naoxcs::msg::Direction::kRight;
    const auto sent = std::chrono::steady_clock::now();
    link.Execute(command, 10s);
    if (i >= options.warmup) {
      round_trips_ms.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - sent)
              .count());
    }
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  server.Signal(SIGTERM);
  server.WaitExit(10s);
  const auto summary = naoxcs::client::Summarize(round_trips_ms);
  return Run{options.steps / seconds, summary.p50_ms, summary.p99_ms};
}

double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values.empty() ? 0.0 : values[values.size() / 2];
}

struct Series {
  std::vector<double> rate, p50, p99;
  void Add(const Run& run) {
    rate.push_back(run.steps_per_s);
    p50.push_back(run.p50_ms);
    p99.push_back(run.p99_ms);
  }
  nlohmann::json ToJson() const {
    return {{"steps_per_s", Median(rate)},
            {"steps_per_s_min", *std::min_element(rate.begin(), rate.end())},
            {"steps_per_s_max", *std::max_element(rate.begin(), rate.end())},
            {"p50_ms", Median(p50)},
            {"p99_ms", Median(p99)}};
  }
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"naoxcs DDS Security benchmark: lockstep steps/s with and without security",
               "naoxcs-bench-dds-security"};
  naoxcs::cli::CommonOptions common;
  naoxcs::cli::AddCommonOptions(app, common);
  Options options;
  app.add_option("--steps", options.steps, "timed lockstep steps per run")
      ->check(CLI::Range(10, 10000000))
      ->capture_default_str();
  app.add_option("--warmup", options.warmup, "untimed steps first in each run")
      ->check(CLI::Range(0, 1000000))
      ->capture_default_str();
  app.add_option("--runs", options.runs, "runs of each kind, alternating")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  app.add_option("--width", options.width, "frame width")
      ->check(CLI::Range(16, 4096))
      ->capture_default_str();
  app.add_option("--height", options.height, "frame height")
      ->check(CLI::Range(16, 4096))
      ->capture_default_str();
  app.add_option("--server", options.server, "naoxcs-server executable")->capture_default_str();

  return naoxcs::cli::Run(app, argc, argv, common, [&] {
    const std::string uri =
        std::string("file://") + NAOXCS_SOURCE_DIR + "/config/cyclonedds-loopback.xml";
    const std::string tag = "naoxcs-bench-secure-" + std::to_string(::getpid());
    ::setenv("CYCLONEDDS_URI", uri.c_str(), 1);
    ::setenv("NAOXCS_DDS_TAG", tag.c_str(), 1);
    const BenchKeystore keystore;
    const naoxcs::dds::SecurityConfig controller{keystore.dir(), "controller"};
    Series plain, secured;
    // Every run on a domain of its own: no server of an earlier run is ever discovered.
    std::uint32_t domain = static_cast<std::uint32_t>(common.domain);
    for (int run = 0; run < options.runs; ++run) {
      NAOXCS_LOG(kInfo, "run " << run + 1 << " of " << options.runs << ": " << options.steps
                               << " steps unsecured, then secured");
      plain.Add(Lockstep(options, domain++, std::nullopt));
      secured.Add(Lockstep(options, domain++, controller));
    }
    const double ratio = Median(secured.rate) / Median(plain.rate);
    if (common.json) {
      naoxcs::cli::PrintJson({{"payload_bytes", options.width * options.height * 3},
                              {"runs", options.runs},
                              {"steps", options.steps},
                              {"unsecured", plain.ToJson()},
                              {"secured", secured.ToJson()},
                              {"ratio", ratio}});
    } else {
      std::printf("payload %d bytes, %d runs of %d steps each (medians; min..max steps/s)\n",
                  options.width * options.height * 3, options.runs, options.steps);
      for (const auto& [name, series] :
           {std::pair{"unsecured", &plain}, std::pair{"secured", &secured}}) {
        std::printf("%-10s %8.0f steps/s (%.0f..%.0f)  p50 %.3f ms  p99 %.3f ms\n", name,
                    Median(series->rate),
                    *std::min_element(series->rate.begin(), series->rate.end()),
                    *std::max_element(series->rate.begin(), series->rate.end()),
                    Median(series->p50), Median(series->p99));
      }
      std::printf("secured / unsecured: %.2fx the steps per second\n", ratio);
    }
    return 0;
  });
}
