// The paper's full evaluation (experiment presets table2 and relearn) over DDS, fanned out with
// `naoxcs-client experiment --robots all` over 1, 2, 4, ... simulated robots
// (`naoxcs-server --backend sim`, each a process of its own, named) on this machine; prints wall
// time, lockstep steps per second in all and per server, the speed-up and efficiency against the
// first server count measured in the same run, and whether every count wrote the same trials.csv.
// With --hosts each count is measured a second time with every server in a network namespace of
// its own (scripts/fleet.sh --hosts: veth pairs to a bridge of this host, root only), the client
// on this host reaching them over the bridge.
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/child_process.hpp"
#include "common/cli.hpp"
#include "common/dds/participant.hpp"
#include "common/dds/robot_directory.hpp"
#include "tests/integration/network/shell_export.hpp"

namespace {

using namespace naoxcs;
using naoxcs::testing::ExportedValue;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr std::chrono::seconds kServerBound{30};

struct Options {
  int runs = 10;
  std::vector<int> servers{1, 2, 4};
  std::vector<std::string> presets{"table2", "relearn"};
  std::string out;  // empty: a folder under the temporary directory
  bool hosts = false;
};

struct Measurement {
  int servers = 0;
  bool hosts = false;  // the servers in network namespaces (fleet.sh --hosts), else processes here
  std::map<std::string, double> preset_seconds;
  double seconds = 0.0;
  std::vector<std::uint64_t> server_steps;  // head commands each server executed
  std::uint64_t steps = 0;
  double server_cpu_s = 0.0;  // user + system, all servers
  double client_cpu_s = 0.0;  // user + system of the experiment commands (and their children)
  std::string load_before;
  std::string load_after;
  bool same_trials = true;
  double steps_per_s() const { return seconds > 0 ? static_cast<double>(steps) / seconds : 0.0; }
};

std::string LoadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  in >> one >> five >> fifteen;
  return one + " " + five + " " + fifteen;
}

// User + system CPU seconds of a running process, from /proc/<pid>/stat.
double CpuSecondsOf(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Fields after the command name (which may hold spaces) start at field 3; utime is field 14.
  std::istringstream fields(text.substr(text.rfind(')') + 2));
  std::string field;
  for (int i = 3; i < 14; ++i) fields >> field;
  double utime = 0.0, stime = 0.0;
  fields >> utime >> stime;
  return (utime + stime) / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

// User + system CPU seconds of the children this process has waited for.
double ChildrenCpuSeconds() {
  rusage usage{};
  ::getrusage(RUSAGE_CHILDREN, &usage);
  const auto seconds = [](const timeval& t) { return t.tv_sec + t.tv_usec * 1e-6; };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

fs::path BinDir() {
  return fs::read_symlink("/proc/self/exe").parent_path();
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Every run's trials.csv under `out`, by path relative to it.
std::map<std::string, std::string> TrialFiles(const fs::path& out) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    if (entry.path().filename() == "trials.csv") {
      files[fs::relative(entry.path(), out).string()] = ReadFile(entry.path());
    }
  }
  return files;
}

// The head commands a stopped server reports in its last log line ("stopped; N commands, ...").
std::uint64_t CommandsOf(const fs::path& log) {
  static const std::regex stopped(R"(stopped; (\d+) commands)");
  std::smatch m;
  const std::string text = ReadFile(log);
  if (!std::regex_search(text, m, stopped)) {
    throw std::runtime_error("no 'stopped; N commands' line in " + log.string());
  }
  return std::stoull(m[1].str());
}

// The value of `name='...'` in fleet.sh's export line.
// Starts `count` servers with scripts/fleet.sh --hosts and points this process's DDS settings
// (inherited by the experiment commands) at their bridge; their pids come from the pid files.
std::unique_ptr<ChildProcess> StartHostFleet(int count, const std::vector<std::string>& names,
                                             const fs::path& out, int domain,
                                             std::vector<pid_t>& pids) {
  const std::string tag = ::getenv("NAOXCS_DDS_TAG");
  const fs::path stdout_path = out / "fleet.out";
  ::setenv("NAOXCS_BIN", BinDir().c_str(), 1);
  auto fleet = std::make_unique<ChildProcess>(
      std::vector<std::string>{"/bin/bash", NAOXCS_SOURCE_DIR "/scripts/fleet.sh",
                               std::to_string(count), "--hosts", "--prefix", "bench-sim", "--tag",
                               tag, "--logs", out.string(), "--", "--domain",
                               std::to_string(domain)},
      ChildProcessOptions{.stdout_path = stdout_path.string(),
                          .stderr_path = (out / "fleet.err").string(),
                          .stop_signal = SIGTERM});
  const auto deadline = Clock::now() + kServerBound;
  std::string text;
  while ((text = ReadFile(stdout_path)).find("export CYCLONEDDS_URI=") == std::string::npos) {
    if (Clock::now() > deadline || fleet->WaitExit(std::chrono::milliseconds(100))) {
      throw std::runtime_error("scripts/fleet.sh --hosts did not start its servers:\n" +
                               fleet->ReadStderr());
    }
  }
  ::setenv("CYCLONEDDS_URI", ExportedValue(text, "CYCLONEDDS_URI").c_str(), 1);
  ::setenv("NAOXCS_DDS_INTERFACE", ExportedValue(text, "NAOXCS_DDS_INTERFACE").c_str(), 1);
  for (const std::string& name : names) {
    pids.push_back(static_cast<pid_t>(std::stol(ReadFile(out / (name + ".pid")))));
  }
  return fleet;
}

Measurement MeasureFleet(const Options& o, int count, bool hosts, const fs::path& out, int domain) {
  Measurement m;
  m.servers = count;
  m.hosts = hosts;
  // A discovery tag of this server count alone: the servers of the previous count are gone.
  ::setenv("NAOXCS_DDS_TAG",
           ("naoxcs-bench-fleet-" + std::to_string(::getpid()) + "-" + std::to_string(count) +
            (hosts ? "h" : ""))
               .c_str(),
           1);
  ::setenv("CYCLONEDDS_URI", (std::string("file://") + NAOXCS_CYCLONEDDS_CONFIG).c_str(), 1);
  ::unsetenv("NAOXCS_DDS_INTERFACE");
  fs::create_directories(out);
  std::vector<std::unique_ptr<ChildProcess>> servers;
  std::unique_ptr<ChildProcess> fleet;
  std::vector<pid_t> pids;
  std::vector<std::string> names;
  for (int k = 1; k <= count; ++k) names.push_back("bench-sim-" + std::to_string(k));
  if (hosts) {
    fleet = StartHostFleet(count, names, out, domain, pids);
  } else {
    for (const std::string& name : names) {
      const std::string log = (out / (name + ".log")).string();
      servers.push_back(std::make_unique<ChildProcess>(
          std::vector<std::string>{(BinDir() / "naoxcs-server").string(), "--backend", "sim",
                                   "--robot-name", name, "--domain", std::to_string(domain)},
          ChildProcessOptions{.stdout_path = log, .stderr_path = log, .stop_signal = SIGKILL}));
      pids.push_back(servers.back()->pid());
    }
  }
  {
    // Every server announced before the clock starts, so `--robots all` finds all of them.
    dds::Participant participant(static_cast<std::uint32_t>(domain));
    dds::RobotDirectory directory(participant);
    for (const std::string& name : names) {
      if (!directory.Find(name, kServerBound)) {
        throw std::runtime_error("server " + name + " did not announce itself within 30 s");
      }
    }
  }

  m.load_before = LoadAverage();
  const auto start = Clock::now();
  for (const std::string& preset : o.presets) {
    const fs::path preset_out = out / preset;
    const auto preset_start = Clock::now();
    const double children_before = ChildrenCpuSeconds();
    ChildProcess client({(BinDir() / "naoxcs-client").string(), "experiment", "--preset", preset,
                         "--runs", std::to_string(o.runs), "--link", "dds", "--robots", "all",
                         "--domain", std::to_string(domain), "--out", preset_out.string(),
                         "--no-progress", "--json", "--log-level", "warn"},
                        ChildProcessOptions{.stdout_path = (out / (preset + ".json")).string(),
                                            .stderr_path = (out / (preset + ".err")).string()});
    const int code = client.Wait();
    m.client_cpu_s += ChildrenCpuSeconds() - children_before;
    if (code != 0) {
      throw std::runtime_error("experiment --preset " + preset + " over " + std::to_string(count) +
                               " servers exited " + std::to_string(code) + ":\n" +
                               client.ReadStderr());
    }
    m.preset_seconds[preset] = std::chrono::duration<double>(Clock::now() - preset_start).count();
    const auto figures = nlohmann::json::parse(client.ReadStdout());
    if (figures.value("robots", nlohmann::json::array()).size() !=
        static_cast<std::size_t>(count)) {
      throw std::runtime_error("experiment --preset " + preset + " used " +
                               figures.value("robots", nlohmann::json::array()).dump() +
                               ", not all " + std::to_string(count) + " servers");
    }
  }
  m.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  m.load_after = LoadAverage();

  for (const pid_t pid : pids) m.server_cpu_s += CpuSecondsOf(pid);
  if (fleet) {
    // fleet.sh stops its servers with SIGTERM (they log their counts) and removes its hosts.
    fleet->Signal(SIGTERM);
    if (!fleet->WaitExit(kServerBound)) throw std::runtime_error("fleet.sh ignored SIGTERM");
  }
  for (std::size_t i = 0; i < servers.size(); ++i) {
    servers[i]->Signal(SIGTERM);
    if (!servers[i]->WaitExit(kServerBound)) {
      throw std::runtime_error("server " + names[i] + " ignored SIGTERM");
    }
  }
  for (const std::string& name : names) {
    m.server_steps.push_back(CommandsOf(out / (name + ".log")));
    m.steps += m.server_steps.back();
  }
  return m;
}

std::vector<int> ParseCounts(const std::string& text) {
  std::vector<int> counts;
  std::istringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    std::size_t used = 0;
    const int n = std::stoi(item, &used);
    if (used != item.size() || n < 1 || n > 16) {
      throw CLI::ValidationError("--servers", "'" + item + "' is not a count in 1..16");
    }
    counts.push_back(n);
  }
  if (counts.empty()) throw CLI::ValidationError("--servers", "no server count given");
  return counts;
}

nlohmann::json ToJson(const Measurement& m, const Measurement& base) {
  const double speedup = m.seconds > 0 ? base.seconds / m.seconds : 0.0;
  return {{"servers", m.servers},
          {"where", m.hosts ? "hosts" : "loopback"},
          {"seconds", m.seconds},
          {"preset_seconds", m.preset_seconds},
          {"steps", m.steps},
          {"steps_per_s", m.steps_per_s()},
          {"server_steps", m.server_steps},
          {"steps_per_s_per_server", m.steps_per_s() / m.servers},
          {"speedup", speedup},
          {"efficiency", speedup * base.servers / m.servers},
          {"server_cpu_s", m.server_cpu_s},
          {"client_cpu_s", m.client_cpu_s},
          {"same_trials_as_first", m.same_trials},
          {"load_before", m.load_before},
          {"load_after", m.load_after}};
}

void PrintTable(const Options& o, const std::vector<Measurement>& all) {
  const Measurement& base = all.front();
  std::cout << "presets";
  for (const auto& p : o.presets) std::cout << " " << p;
  std::cout << ", " << o.runs
            << " runs per condition, sim servers over DDS (loopback: processes of this host; "
               "hosts: each in a network namespace of its own, over a bridge)\n"
            << "servers  where     wall s  steps  steps/s  per server  speed-up  efficiency  CPU s "
               "servers "
               "client  same trials  load before -> after\n"
            << std::fixed;
  for (const Measurement& m : all) {
    const double speedup = base.seconds / m.seconds;
    std::cout << std::setw(7) << m.servers << "  " << std::left << std::setw(8)
              << (m.hosts ? "hosts" : "loopback") << std::right << std::setw(8)
              << std::setprecision(1) << m.seconds << std::setw(7) << m.steps << std::setw(9)
              << std::setprecision(0) << m.steps_per_s() << std::setw(12)
              << m.steps_per_s() / m.servers << std::setw(10) << std::setprecision(2) << speedup
              << std::setw(12) << speedup * base.servers / m.servers << std::setw(14)
              << std::setprecision(1) << m.server_cpu_s << std::setw(7) << m.client_cpu_s
              << std::setw(13) << (m.same_trials ? "yes" : "NO") << "  " << m.load_before << " -> "
              << m.load_after << "\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"the full evaluation over DDS on 1, 2, 4, ... simulated robots",
               "naoxcs-bench-fleet"};
  cli::CommonOptions common;
  cli::AddCommonOptions(app, common);
  Options o;
  std::string servers = "1,2,4";
  std::string presets = "table2,relearn";
  app.add_option("--runs", o.runs, "runs per condition")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--servers", servers, "server counts to measure, the first is the baseline")
      ->capture_default_str();
  app.add_option("--presets", presets, "experiment presets, run one after the other")
      ->capture_default_str();
  app.add_flag("--hosts", o.hosts,
               "also measure each count with the servers in network namespaces of their own "
               "(scripts/fleet.sh --hosts; root only)");
  app.add_option("--out", o.out, "folder for the runs and server logs (default: a temporary one)");
  return cli::Run(app, argc, argv, common, [&] {
    o.servers = ParseCounts(servers);
    o.presets.clear();
    std::istringstream in(presets);
    for (std::string p; std::getline(in, p, ',');) o.presets.push_back(p);
    // Loopback, or the namespaces' bridge with --hosts, and a discovery tag per server count
    // (both set in MeasureFleet).
    const fs::path out = o.out.empty() ? fs::temp_directory_path() /
                                             ("naoxcs-bench-fleet-" + std::to_string(::getpid()))
                                       : fs::path(o.out);
    std::vector<Measurement> all;
    std::map<std::string, std::string> first_trials;
    if (o.hosts && ::geteuid() != 0) {
      throw std::runtime_error("--hosts needs root (network namespaces)");
    }
    for (const bool hosts : {false, true}) {
      if (hosts && !o.hosts) break;
      for (const int count : o.servers) {
        const fs::path dir = out / ((hosts ? "hosts-" : "servers-") + std::to_string(count));
        fs::remove_all(dir);
        Measurement m = MeasureFleet(o, count, hosts, dir, common.domain);
        const auto trials = TrialFiles(dir);
        if (all.empty()) first_trials = trials;
        m.same_trials = !trials.empty() && trials == first_trials;
        all.push_back(std::move(m));
      }
    }
    if (common.json) {
      nlohmann::json rows = nlohmann::json::array();
      for (const Measurement& m : all) rows.push_back(ToJson(m, all.front()));
      cli::PrintJson(
          {{"runs", o.runs}, {"presets", o.presets}, {"out", out.string()}, {"fleets", rows}});
    } else {
      PrintTable(o, all);
      std::cout << "runs and server logs in " << out.string() << "\n";
    }
    return 0;
  });
}
