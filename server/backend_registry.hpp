#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "server/backend_options.hpp"
#include "server/robot_backend.hpp"

namespace naoxcs::server {

/// One backend naoxcs-server can run.
struct BackendInfo {
  std::string name;
  std::string description;
};

/// The backend naoxcs-server uses when --backend is not given.
inline constexpr std::string_view kDefaultBackend = "sim";

/// Every registered backend, in the order --help lists them.
std::vector<BackendInfo> RegisteredBackends();

/// Creates the backend called `name`. Throws std::invalid_argument naming the known backends when
/// `name` is not one of them, and whatever the backend throws for bad options.
std::unique_ptr<RobotBackend> MakeBackend(std::string_view name, const BackendOptions& options);

}  // namespace naoxcs::server
