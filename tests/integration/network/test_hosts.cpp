#include "tests/integration/network/test_hosts.hpp"

#include <signal.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <chrono>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "tests/integration/child_process.hpp"
#include "tests/integration/server_fixture.hpp"

namespace naoxcs::testing {
namespace {

using namespace std::chrono_literals;

constexpr const char* kPrefix = "nxt";

const char* IpProgram() {
  for (const char* candidate : {"/usr/sbin/ip", "/sbin/ip", "/usr/bin/ip", "/bin/ip"}) {
    if (::access(candidate, X_OK) == 0) return candidate;
  }
  return nullptr;
}

struct IpResult {
  int code = -1;
  std::string output;
};

// Runs `ip args...`, bounded: `ip` answers in milliseconds, 20 s allows for a loaded machine.
IpResult Ip(std::vector<std::string> args) {
  const char* program = IpProgram();
  if (program == nullptr) return {127, "no ip program"};
  args.insert(args.begin(), program);
  ChildProcess ip(std::move(args), OutputPrefix("ip"));
  const auto code = ip.WaitExit(20s);
  return {code.value_or(-1), ip.ReadStdout() + ip.ReadStderr()};
}

void IpOrThrow(std::vector<std::string> args) {
  std::string line = "ip";
  for (const auto& a : args) line += " " + a;
  const IpResult result = Ip(std::move(args));
  if (result.code != 0) throw std::runtime_error("`" + line + "` failed: " + result.output);
}

bool Running(long pid) {
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

}  // namespace

std::string TestHosts::WhyUnavailable() {
  if (::geteuid() != 0) return "test hosts need root (ip netns add); run the tests as root";
  if (IpProgram() == nullptr) return "no `ip` program (Debian package iproute2)";
  const IpResult list = Ip({"netns", "list"});
  if (list.code != 0) return "`ip netns list` failed: " + list.output;
  return {};
}

namespace {

// The pid in a name this fixture makes: kPrefix, the pid, a host letter, an optional digit, and
// for a veth shown by `ip link` an optional "@peer". Any other name: nullopt (never touched).
std::optional<long> PidOf(const std::string& name) {
  const std::string prefix = kPrefix;
  if (name.compare(0, prefix.size(), prefix) != 0) return std::nullopt;
  std::size_t i = prefix.size();
  const std::size_t digits = i;
  while (i < name.size() && std::isdigit(static_cast<unsigned char>(name[i]))) ++i;
  if (i == digits || i - digits > 9) return std::nullopt;
  const long pid = std::stol(name.substr(digits, i - digits));
  if (i >= name.size() || name[i] < 'a' || name[i] > 'z') return std::nullopt;
  ++i;
  if (i < name.size() && std::isdigit(static_cast<unsigned char>(name[i]))) ++i;
  if (i == name.size()) return pid;
  if (name[i] != '@' || i + 1 == name.size()) return std::nullopt;
  for (std::size_t j = i + 1; j < name.size(); ++j) {
    if (std::isspace(static_cast<unsigned char>(name[j]))) return std::nullopt;
  }
  return pid;
}

}  // namespace

void TestHosts::RemoveStale() {
  std::istringstream namespaces(Ip({"netns", "list"}).output);
  for (std::string line; std::getline(namespaces, line);) {
    const std::string name = line.substr(0, line.find(' '));
    const std::optional<long> pid = PidOf(name);
    if (pid && !Running(*pid)) {
      Ip({"netns", "delete", name});
    }
  }
  // A veth pair half made before its move into a namespace stays in this one.
  std::istringstream links(Ip({"-o", "link", "show"}).output);
  for (std::string line; std::getline(links, line);) {
    std::istringstream fields(line);
    std::string index, name;
    fields >> index >> name;
    if (!name.empty() && name.back() == ':') name.pop_back();
    const std::optional<long> pid = PidOf(name);
    if (pid && !Running(*pid)) {
      Ip({"link", "delete", name.substr(0, name.find('@'))});
    }
  }
}

TestHosts::TestHosts(Layout layout, std::string tag)
    : layout_(layout), tag_(std::move(tag)), prefix_(kPrefix + std::to_string(::getpid())) {
  RemoveStale();
  std::string namespaces = Hosts();
  if (layout_ == Layout::kRelayed) namespaces += 'r';
  if (layout_ == Layout::kBridged) namespaces += 'b';
  for (const char host : namespaces) {
    IpOrThrow({"netns", "add", Namespace(host)});
    namespaces_.push_back(Namespace(host));
    IpOrThrow({"-n", Namespace(host), "link", "set", "lo", "up"});
  }
  if (layout_ == Layout::kDirect) {
    IpOrThrow({"link", "add", Interface('s'), "netns", Namespace('s'), "type", "veth", "peer",
               "name", Interface('c'), "netns", Namespace('c')});
  } else if (layout_ == Layout::kRelayed) {
    for (const char host : {'s', 'c'}) {
      IpOrThrow({"link", "add", Interface(host), "netns", Namespace(host), "type", "veth", "peer",
                 "name", RelayInterface(host), "netns", Namespace('r')});
      // The relay sees every frame of its links, whatever address it is for.
      IpOrThrow({"-n", Namespace('r'), "link", "set", RelayInterface(host), "promisc", "on", "up"});
    }
  } else {
    const std::string bridge = prefix_ + "b3";
    IpOrThrow({"-n", Namespace('b'), "link", "add", bridge, "type", "bridge"});
    IpOrThrow({"-n", Namespace('b'), "link", "set", bridge, "up"});
    int port = 0;
    for (const char host : Hosts()) {
      const std::string end = prefix_ + "b" + std::to_string(port++);
      IpOrThrow({"link", "add", Interface(host), "netns", Namespace(host), "type", "veth", "peer",
                 "name", end, "netns", Namespace('b')});
      IpOrThrow({"-n", Namespace('b'), "link", "set", end, "master", bridge, "up"});
    }
  }
  // Three hosts need more than a /30 (whose .3 is the broadcast address).
  const std::string subnet = layout_ == Layout::kBridged ? "/29" : "/30";
  for (const char host : Hosts()) {
    IpOrThrow({"-n", Namespace(host), "addr", "add", std::string(Address(host)) + subnet, "dev",
               Interface(host)});
    IpOrThrow({"-n", Namespace(host), "link", "set", Interface(host), "up"});
  }
}

const char* TestHosts::Address(char host) {
  switch (host) {
    case 's':
      return kServerAddress;
    case 'c':
      return kClientAddress;
    case 'w':
      return kWatcherAddress;
    default:
      throw std::invalid_argument(std::string("no test host '") + host + "'");
  }
}

TestHosts::~TestHosts() {
  // Deleting a namespace deletes the interfaces in it, and a veth pair goes with either end.
  for (const auto& name : namespaces_) Ip({"netns", "delete", name});
}

std::string TestHosts::Namespace(char host) const {
  return prefix_ + host;
}

std::string TestHosts::Interface(char host) const {
  return prefix_ + host + "0";
}

std::string TestHosts::RelayInterface(char host) const {
  return prefix_ + "r" + (host == 's' ? "0" : "1");
}

std::string TestHosts::WriteConfig(char host, int xmit_loss_permille) const {
  const std::string path = OutputPrefix(std::string("cyclone-") + host) + ".xml";
  std::ofstream xml(path);
  xml << "<CycloneDDS xmlns=\"https://cdds.io/config\"><Domain id=\"any\"><General>";
  // The shipped network config names its interface through NAOXCS_DDS_INTERFACE (InHost sets
  // it); Cyclone's defaults need the element.
  if (!tuned_) {
    xml << "<Interfaces><NetworkInterface name=\"" << Interface(host) << "\"/></Interfaces>";
  }
  xml << "<AllowMulticast>false</AllowMulticast></General><Discovery>"
      << "<ParticipantIndex>auto</ParticipantIndex>"
      << "<MaxAutoParticipantIndex>20</MaxAutoParticipantIndex><Peers>";
  for (const char peer : Hosts()) xml << "<Peer address=\"" << Address(peer) << "\"/>";
  xml << "</Peers><Tag>" << tag_ << "</Tag></Discovery>";
  if (xmit_loss_permille > 0) {
    xml << "<Internal><Test><XmitLossiness>" << xmit_loss_permille
        << "</XmitLossiness></Test></Internal>";
  }
  xml << "</Domain></CycloneDDS>\n";
  if (!xml.flush()) throw std::runtime_error("cannot write " + path);
  return path;
}

std::vector<std::string> TestHosts::InNamespace(char host, std::vector<std::string> argv) const {
  std::vector<std::string> full{IpProgram(), "netns", "exec", Namespace(host)};
  for (auto& arg : argv) full.push_back(std::move(arg));
  return full;
}

std::vector<std::string> TestHosts::InHost(char host, std::vector<std::string> argv,
                                           int xmit_loss_permille) const {
  std::string uri = "file://" + WriteConfig(host, xmit_loss_permille);
  if (tuned_) uri = "file://" NAOXCS_SOURCE_DIR "/config/cyclonedds-network.xml," + uri;
  std::vector<std::string> full{"/usr/bin/env", "CYCLONEDDS_URI=" + uri,
                                "NAOXCS_DDS_INTERFACE=" + Interface(host)};
  for (auto& arg : argv) full.push_back(std::move(arg));
  return InNamespace(host, std::move(full));
}

}  // namespace naoxcs::testing
