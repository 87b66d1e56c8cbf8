#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace naoxcs::console {

/// The parts of an HTTP request the console's guard reads, as they arrived (empty when absent).
struct GuardedRequest {
  std::string method;        ///< "GET", "POST", ...
  std::string host;          ///< the Host header
  std::string origin;        ///< the Origin header
  std::string fetch_site;    ///< the Sec-Fetch-Site header browsers send
  std::string token_header;  ///< X-Naoxcs-Token
  std::string token_query;   ///< the `token` query parameter
  std::string cookie;        ///< the Cookie header
};

/// Who may talk to the console (docs/security.md, "The console"). The console moves a robot, so
/// a request is let in only when it comes from the console's own page or a tool the operator runs:
/// - the Host header names the address the console is bound to, or localhost, with its port
///   (a DNS-rebinding page names its own host there);
/// - an Origin header, when present, is this very origin, and Sec-Fetch-Site is not cross-site
///   or same-site (another site's page, even one on another port of this machine);
/// - a state-changing request carries the start's token in X-Naoxcs-Token: the page reads it
///   from itself, another origin's page cannot read the page, and a custom header cannot be sent
///   cross-origin without a CORS preflight, which the console never grants;
/// - when the console listens beyond loopback, every request carries the token (the header, the
///   `token` query parameter or the cookie the page gets when opened with it).
class RequestGuard {
 public:
  /// `bound_host` and `port` are where the server listens; `token` is this start's secret.
  RequestGuard(std::string bound_host, int port, std::string token);

  /// Throws CommandError (400 bad Host, 403 refused origin or token, 421 another host) when
  /// `request` may not be served. `changes_state` for commands (POST).
  void Check(const GuardedRequest& request, bool changes_state) const;

  /// The arguments of a command: the content type must be exactly `application/json`, with at
  /// most `; charset=utf-8`, and the body one JSON object (`{}` for none). Throws CommandError
  /// 415 for another type, 400 for an empty body, bad JSON or anything but an object.
  static nlohmann::json CommandArguments(std::string_view content_type, std::string_view body);

  /// True when the console listens on loopback only (127.0.0.0/8, ::1, localhost).
  static bool IsLoopback(std::string_view host);

  /// A fresh random token: 32 hex digits from std::random_device.
  static std::string NewToken();

  /// Whether every request needs the token (the console listens beyond loopback).
  bool token_for_reads() const { return token_for_reads_; }
  const std::string& token() const { return token_; }

 private:
  bool HostAllowed(std::string_view host) const;
  bool HasToken(const GuardedRequest& request, bool header_only) const;

  std::string bound_host_;
  int port_;
  std::string token_;
  bool token_for_reads_;
};

}  // namespace naoxcs::console
