#include "server/backend_registry.hpp"

#include <array>
#include <stdexcept>

#include "server/backends/mock_backend.hpp"
#include "server/backends/naoqi_backend.hpp"
#include "server/backends/sim_backend.hpp"

namespace naoxcs::server {
namespace {

struct Entry {
  std::string_view name;
  std::string_view description;
  std::unique_ptr<RobotBackend> (*make)(const BackendOptions&);
};

template <typename Backend>
std::unique_ptr<RobotBackend> Make(const BackendOptions& options) {
  return std::make_unique<Backend>(options);
}

// One row per backend.
constexpr std::array kBackends{
    Entry{"mock", "mirrors commands into state, plain frames showing the pose (tests)",
          &Make<MockBackend>},
    Entry{"sim",
          "simulated NAO head and top camera in a scenario world (--scenario, --world-image)",
          &Make<SimBackend>},
    Entry{"naoqi-ros2",
          "a real NAO through naoqi_driver's ROS 2 topics (camera, joint_states, joint_angles, "
          "speech) on the same DDS domain",
          &Make<NaoqiBackend>},
};

}  // namespace

std::vector<BackendInfo> RegisteredBackends() {
  std::vector<BackendInfo> out;
  for (const Entry& entry : kBackends) {
    out.push_back({std::string(entry.name), std::string(entry.description)});
  }
  return out;
}

std::unique_ptr<RobotBackend> MakeBackend(std::string_view name, const BackendOptions& options) {
  for (const Entry& entry : kBackends) {
    if (entry.name == name) return entry.make(options);
  }
  std::string known;
  for (const Entry& entry : kBackends) {
    if (!known.empty()) known += ", ";
    known += entry.name;
  }
  throw std::invalid_argument("unknown backend '" + std::string(name) + "' (known: " + known + ")");
}

}  // namespace naoxcs::server
