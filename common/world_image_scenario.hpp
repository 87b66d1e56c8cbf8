#pragma once

#include <string_view>

namespace naoxcs::msg {

/// The scenario name of an EnvironmentChange (kind kScenario) that takes a simulated robot back to
/// the photograph it was started with (naoxcs-server --world-image), the body turned back to its
/// initial orientation. A sim backend without a photograph rejects it.
inline constexpr std::string_view kWorldImageScenario = "world-image";

}  // namespace naoxcs::msg
