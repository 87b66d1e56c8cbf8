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

#include "bench/dds/lockstep_run.hpp"
#include "common/child_process.hpp"
#include "common/dds/security_config.hpp"
#include "common/log.hpp"

namespace {

using naoxcs::bench::Median;

struct Options {
  naoxcs::bench::LockstepOptions lockstep{.steps = 2000};
  int runs = 3;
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
  std::vector<std::string> security;
  if (keystore) security = {"--security", keystore->keystore.string(), "--identity", "server"};
  naoxcs::dds::SetDefaultSecurity(keystore);
  const auto figures =
      naoxcs::bench::RunLockstep(options.lockstep, domain, security,
                                 "/tmp/naoxcs-bench-secure-server-" + std::to_string(::getpid()));
  return Run{figures.steps_per_s, figures.round_trip.p50_ms, figures.round_trip.p99_ms};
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
  naoxcs::bench::AddLockstepOptions(app, options.lockstep);
  app.add_option("--runs", options.runs, "runs of each kind, alternating")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();

  return naoxcs::cli::Run(app, argc, argv, common, [&] {
    naoxcs::bench::UseOwnLoopbackDds("naoxcs-bench-secure-");
    const naoxcs::bench::LockstepOptions& shape = options.lockstep;
    const BenchKeystore keystore;
    const naoxcs::dds::SecurityConfig controller{keystore.dir(), "controller"};
    Series plain, secured;
    // Every run on a domain of its own: no server of an earlier run is ever discovered.
    std::uint32_t domain = static_cast<std::uint32_t>(common.domain);
    for (int run = 0; run < options.runs; ++run) {
      NAOXCS_LOG(kInfo, "run " << run + 1 << " of " << options.runs << ": " << shape.steps
                               << " steps unsecured, then secured");
      plain.Add(Lockstep(options, domain++, std::nullopt));
      secured.Add(Lockstep(options, domain++, controller));
    }
    const double ratio = Median(secured.rate) / Median(plain.rate);
    if (common.json) {
      naoxcs::cli::PrintJson({{"payload_bytes", shape.width * shape.height * 3},
                              {"runs", options.runs},
                              {"steps", shape.steps},
                              {"unsecured", plain.ToJson()},
                              {"secured", secured.ToJson()},
                              {"ratio", ratio}});
    } else {
      std::printf("payload %d bytes, %d runs of %d steps each (medians; min..max steps/s)\n",
                  shape.width * shape.height * 3, options.runs, shape.steps);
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
