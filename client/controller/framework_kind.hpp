#pragma once

#include <string_view>

namespace naoxcs::controller {

/// Who decides between explore and exploit trials (the paper's section III-D2).
enum class FrameworkKind {
  kWilson,  ///< explore and exploit trials alternate; learning only in explore trials
  kPaper,   ///< the paper's: goal memory, extra exploit trial, stop exploring once learned
};

/// "wilson" or "paper".
std::string_view ToString(FrameworkKind kind);
/// Parses the names ToString() returns; throws std::invalid_argument naming the accepted ones.
FrameworkKind ParseFrameworkKind(std::string_view text);

}  // namespace naoxcs::controller
