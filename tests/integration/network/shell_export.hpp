#pragma once

// Reading what scripts/fleet.sh prints for a client (`export NAME='value' ...`), shared by the
// fleet test and the fleet benchmark.
#include <cstddef>
#include <string>

namespace naoxcs::testing {

/// The value of `NAME='value'` in `text` (fleet.sh quotes every value with single quotes and
/// none contains one); empty when `name` is not there.
inline std::string ExportedValue(const std::string& text, const std::string& name) {
  const std::string key = name + "='";
  const std::size_t at = text.find(key);
  if (at == std::string::npos) return {};
  const std::size_t start = at + key.size();
  return text.substr(start, text.find('\'', start) - start);
}

}  // namespace naoxcs::testing
