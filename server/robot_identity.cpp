#include "server/robot_identity.hpp"

#include <unistd.h>

#include <array>
#include <stdexcept>

namespace naoxcs::server {
namespace {

constexpr std::size_t kMaxNameLength = 63;

bool Allowed(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
         c == '_' || c == '-';
}

std::string HostName() {
  std::array<char, 256> buffer{};
  if (gethostname(buffer.data(), buffer.size() - 1) != 0 || buffer[0] == '\0') return "host";
  return std::string(buffer.data());
}

}  // namespace

void ValidateRobotName(std::string_view name) {
  bool ok = !name.empty() && name.size() <= kMaxNameLength;
  for (char c : name) ok = ok && Allowed(c);
  if (!ok) {
    throw std::invalid_argument("robot name '" + std::string(name.substr(0, 80)) +
                                "' must be 1 to 63 characters of A-Z a-z 0-9 . _ -");
  }
}

std::string DefaultRobotName(std::string_view backend) {
  std::string name;
  for (char c : HostName() + "-" + std::string(backend)) name += Allowed(c) ? c : '-';
  return name.substr(0, kMaxNameLength);
}

std::string ThisProcess() {
  return HostName() + " pid " + std::to_string(getpid());
}

}  // namespace naoxcs::server
