#pragma once

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace naoxcs::sim {

/// A file could not be read as a regular file of bounded size. what() names the file and the
/// reason, never any of its content.
class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads a whole regular file of at most `max_bytes` bytes. Anything else is refused at once and
/// without blocking: a FIFO (opened non-blocking, so a missing writer cannot stall the caller), a
/// device such as /dev/zero, a directory, a socket, or a file larger than `max_bytes` (also one
/// that grows past it while being read). Throws FileError.
std::string ReadRegularFile(const std::filesystem::path& path, std::size_t max_bytes);

}  // namespace naoxcs::sim
