#pragma once

#include <filesystem>
#include <string_view>

namespace naoxcs {

/// Writes `content` to `path` so that readers see either the old file or the whole new one: the
/// text goes to a temporary file in the same folder, is flushed to disk, and is renamed over
/// `path`. Creates missing parent folders. Throws std::runtime_error naming the path on failure,
/// leaving any previous file untouched.
void WriteFileAtomically(const std::filesystem::path& path, std::string_view content);

/// Reads a whole file; throws std::runtime_error naming the path if it cannot be read.
std::string ReadFile(const std::filesystem::path& path);

}  // namespace naoxcs
