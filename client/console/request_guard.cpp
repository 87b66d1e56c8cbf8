#include "client/console/request_guard.hpp"

#include <arpa/inet.h>

#include <algorithm>
#include <cctype>
#include <random>
#include <utility>
#include <vector>

#include "client/console/command_error.hpp"

namespace naoxcs::console {

using nlohmann::json;

namespace {

constexpr int kMaxArgumentDepth = 16;  // a command's arguments are a flat object

std::string Lower(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::string_view Trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  return text;
}

// Compares without leaving the length of the common prefix in the time taken.
bool SameSecret(std::string_view a, std::string_view b) {
  if (a.size() != b.size() || a.empty()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  }
  return diff == 0;
}

// "name:port", "[v6]:port" or "name"; the name lower-cased, brackets kept; port -1 if bad.
std::pair<std::string, int> SplitHost(std::string_view host) {
  std::string_view name = host;
  std::string_view port;
  if (!host.empty() && host.front() == '[') {
    const std::size_t close = host.find(']');
    if (close == std::string_view::npos) return {"", -1};
    name = host.substr(0, close + 1);
    std::string_view rest = host.substr(close + 1);
    if (!rest.empty()) {
      if (rest.front() != ':') return {"", -1};
      port = rest.substr(1);
      if (port.empty()) return {"", -1};
    }
  } else if (const std::size_t colon = host.rfind(':'); colon != std::string_view::npos) {
    name = host.substr(0, colon);
    port = host.substr(colon + 1);
    if (port.empty()) return {"", -1};
  }
  int number = 80;
  if (!port.empty()) {
    if (port.size() > 5 ||
        !std::all_of(port.begin(), port.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      return {"", -1};
    }
    number = std::stoi(std::string(port));
  }
  return {Lower(name), number};
}

bool IsWildcard(std::string_view host) {
  return host.empty() || host == "0.0.0.0" || host == "::" || host == "[::]";
}

std::string CookieValue(std::string_view cookies, std::string_view name) {
  while (!cookies.empty()) {
    const std::size_t end = std::min(cookies.find(';'), cookies.size());
    const std::string_view pair = Trim(cookies.substr(0, end));
    if (pair.size() > name.size() && pair.substr(0, name.size()) == name &&
        pair[name.size()] == '=') {
      return std::string(pair.substr(name.size() + 1));
    }
    cookies.remove_prefix(std::min(end + 1, cookies.size()));
  }
  return {};
}

}  // namespace

RequestGuard::RequestGuard(std::string bound_host, int port, std::string token)
    : bound_host_(Lower(bound_host)),
      port_(port),
      token_(std::move(token)),
      token_for_reads_(!IsLoopback(bound_host_)) {}

bool RequestGuard::IsLoopback(std::string_view host) {
  const std::string h = Lower(host);
  if (h == "localhost" || h == "::1" || h == "[::1]") return true;
  in_addr v4{};
  if (inet_pton(AF_INET, h.c_str(), &v4) == 1) return (ntohl(v4.s_addr) >> 24) == 127;
  return false;
}

std::string RequestGuard::NewToken() {
  std::random_device random;
  constexpr char kHex[] = "0123456789abcdef";
  std::string token;
  for (int i = 0; i < 4; ++i) {
    std::uint32_t word = random();
    for (int k = 0; k < 8; ++k, word >>= 4) token.push_back(kHex[word & 0xf]);
  }
  return token;
}

bool RequestGuard::HostAllowed(std::string_view host) const {
  const auto [name, port] = SplitHost(host);
  if (name.empty() || port != port_) return false;
  if (IsWildcard(bound_host_)) return true;  // every request then carries the token
  const bool v6 = bound_host_.find(':') != std::string::npos && bound_host_.front() != '[';
  return name == "localhost" || name == "127.0.0.1" || name == "[::1]" || name == bound_host_ ||
         (v6 && name == "[" + bound_host_ + "]");
}

bool RequestGuard::HasToken(const GuardedRequest& request, bool header_only) const {
  if (SameSecret(request.token_header, token_)) return true;
  if (header_only) return false;
  return SameSecret(request.token_query, token_) ||
         SameSecret(CookieValue(request.cookie, "naoxcs_token"), token_);
}

void RequestGuard::Check(const GuardedRequest& request, bool changes_state) const {
  if (request.host.empty()) throw CommandError(400, "the request has no Host header");
  if (!HostAllowed(request.host)) {
    throw CommandError(403,
                       "refused: the console answers only requests to its own address (Host '" +
                           request.host.substr(0, 100) + "' is not it)");
  }
  if (!request.origin.empty() && Lower(request.origin) != "http://" + Lower(request.host)) {
    throw CommandError(403, "refused: a page from another origin (" +
                                request.origin.substr(0, 100) + ") may not use the console");
  }
  const std::string site = Lower(request.fetch_site);
  if (site == "cross-site" || site == "same-site") {
    throw CommandError(403, "refused: a page of another site may not use the console");
  }
  if (changes_state && !HasToken(request, true)) {
    throw CommandError(403,
                       "refused: a command needs this console's token in the X-Naoxcs-Token "
                       "header (the console's page sends it)");
  }
  if (token_for_reads_ && !HasToken(request, false)) {
    throw CommandError(403,
                       "refused: this console listens beyond loopback; open the URL it printed "
                       "at start (with ?token=)");
  }
}

json RequestGuard::CommandArguments(std::string_view content_type, std::string_view body) {
  std::vector<std::string> parts;
  for (std::string_view rest = content_type;;) {
    const std::size_t semi = rest.find(';');
    parts.push_back(Lower(Trim(rest.substr(0, semi))));
    if (semi == std::string_view::npos) break;
    rest.remove_prefix(semi + 1);
  }
  const bool json_type = parts[0] == "application/json" &&
                         (parts.size() == 1 || (parts.size() == 2 && parts[1] == "charset=utf-8"));
  if (!json_type) {
    throw CommandError(415, "send the arguments as Content-Type: application/json (got '" +
                                std::string(content_type.substr(0, 100)) + "')");
  }
  if (body.empty()) throw CommandError(400, "send the arguments as a JSON object ({} for none)");
  json args;
  try {
    args = json::parse(body, [](int depth, json::parse_event_t, json&) {
      if (depth > kMaxArgumentDepth) throw CommandError(400, "the arguments are nested too deep");
      return true;
    });
  } catch (const json::exception& e) {
    throw CommandError(400, std::string("the body is not valid JSON: ") + e.what());
  }
  if (!args.is_object()) {
    throw CommandError(400, "send the arguments as a JSON object ({} for none)");
  }
  return args;
}

}  // namespace naoxcs::console
