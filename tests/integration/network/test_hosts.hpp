#pragma once

#include <memory>
#include <string>
#include <vector>

namespace naoxcs::testing {

/// Test hosts: network namespaces of this machine, joined by veth pairs, so a server and a client
/// talk over a real (virtual) link instead of the loopback. Every name starts with
/// `nxt<pid>` (<= 15 characters), so concurrent test processes never meet and leftovers of a
/// crashed one are found by that prefix. Construction first removes the leftovers of test
/// processes that are no longer running; the destructor removes everything it created.
///
/// Three layouts, on one private subnet (10.77.0.1 the server host, 10.77.0.2 the client host):
/// - kDirect: `s` and `c` joined by one veth pair;
/// - kRelayed: `s` and `c` each joined to a third namespace `r`, where frame_relay (a test tool)
///   forwards frames between the two links and impairs them (delay, reordering, loss, outages);
/// - kBridged: three hosts, `s`, `c` and `w` (10.77.0.3, a second client host), each joined by a
///   veth pair to a Linux bridge in namespace `b`, like three machines on one switch.
class TestHosts {
 public:
  enum class Layout { kDirect, kRelayed, kBridged };

  /// Why test hosts cannot be made here (not root, no `ip netns`), or empty when they can.
  static std::string WhyUnavailable();

  /// Creates the namespaces and links; throws std::runtime_error with `ip`'s message when it
  /// cannot. `tag` is the DDS discovery tag written into each host's Cyclone config.
  TestHosts(Layout layout, std::string tag);
  ~TestHosts();
  TestHosts(const TestHosts&) = delete;
  TestHosts& operator=(const TestHosts&) = delete;

  static constexpr const char* kServerAddress = "10.77.0.1";
  static constexpr const char* kClientAddress = "10.77.0.2";
  static constexpr const char* kWatcherAddress = "10.77.0.3";  ///< host `w` (kBridged only)

  /// The namespaces: "s" (server), "c" (client), "r" (relay, kRelayed only), "w" (second client)
  /// and "b" (bridge, both kBridged only) become `nxt<pid>s` etc.
  std::string Namespace(char host) const;
  /// The address of host `host` ('s', 'c' or 'w').
  static const char* Address(char host);
  /// The interface the relay reads on its side of host `host`'s link (kRelayed only).
  std::string RelayInterface(char host) const;

  /// With `tuned` (the default) every host's Cyclone config starts from the shipped
  /// config/cyclonedds-network.xml; without, from Cyclone's defaults (to compare them).
  void UseNetworkConfig(bool tuned) { tuned_ = tuned; }

  /// `argv` run inside host `host` ('s', 'c', or 'w') with CYCLONEDDS_URI naming a config that
  /// uses only that host's veth interface and reaches the other hosts by unicast.
  /// `xmit_loss_permille` > 0 makes Cyclone drop that share of the datagrams it sends
  /// (Internal/Test/XmitLossiness).
  std::vector<std::string> InHost(char host, std::vector<std::string> argv,
                                  int xmit_loss_permille = 0) const;
  /// `argv` run inside namespace `host` as it is (for the relay).
  std::vector<std::string> InNamespace(char host, std::vector<std::string> argv) const;

  /// Removes namespaces and interfaces named `nxt<pid>...` whose pid no longer runs.
  static void RemoveStale();

 private:
  std::string Interface(char host) const;
  /// The hosts a server or client runs in: "sc", or "scw" for kBridged.
  std::string Hosts() const { return layout_ == Layout::kBridged ? "scw" : "sc"; }
  std::string WriteConfig(char host, int xmit_loss_permille) const;

  Layout layout_;
  bool tuned_ = true;
  std::string tag_;
  std::string prefix_;
  std::vector<std::string> namespaces_;
};

}  // namespace naoxcs::testing
