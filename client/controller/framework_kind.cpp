#include "client/controller/framework_kind.hpp"

#include <stdexcept>
#include <string>

namespace naoxcs::controller {

std::string_view ToString(FrameworkKind kind) {
  switch (kind) {
    case FrameworkKind::kWilson:
      return "wilson";
    case FrameworkKind::kPaper:
      return "paper";
  }
  return "?";
}

FrameworkKind ParseFrameworkKind(std::string_view text) {
  if (text == "wilson") return FrameworkKind::kWilson;
  if (text == "paper") return FrameworkKind::kPaper;
  throw std::invalid_argument("unknown framework '" + std::string(text) +
                              "' (expected wilson or paper)");
}

}  // namespace naoxcs::controller
