#include "sim/regular_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace naoxcs::sim {
namespace {

class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }

 private:
  int fd_;
};

}  // namespace

std::string ReadRegularFile(const std::filesystem::path& path, std::size_t max_bytes) {
  const std::string name = path.string();
  // O_NONBLOCK: opening a FIFO for reading would otherwise wait for a writer, forever.
  const Descriptor fd(::open(name.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
  if (fd.get() < 0) {
    throw FileError(name + ": cannot open (" + std::strerror(errno) + ")");
  }
  struct stat info {};
  if (::fstat(fd.get(), &info) != 0) {
    throw FileError(name + ": cannot stat (" + std::strerror(errno) + ")");
  }
  if (!S_ISREG(info.st_mode)) {
    throw FileError(name + ": not a regular file (a FIFO, device, directory or socket is refused)");
  }
  const auto limit_text = std::to_string(max_bytes) + " bytes";
  if (static_cast<std::uintmax_t>(info.st_size) > max_bytes) {
    throw FileError(name + ": " + std::to_string(info.st_size) + " bytes, more than the limit of " +
                    limit_text);
  }
  std::string text(static_cast<std::size_t>(info.st_size), '\0');
  std::size_t used = 0;
  char probe = 0;
  for (;;) {
    // One byte past the size seen by fstat tells a file that grew while being read.
    char* target = used < text.size() ? text.data() + used : &probe;
    const std::size_t room = used < text.size() ? text.size() - used : 1;
    const ssize_t got = ::read(fd.get(), target, room);
    if (got < 0) {
      if (errno == EINTR) continue;
      throw FileError(name + ": read error (" + std::strerror(errno) + ")");
    }
    if (got == 0) break;
    if (target == &probe) {
      throw FileError(name + ": grew past its size while being read (limit " + limit_text + ")");
    }
    used += static_cast<std::size_t>(got);
  }
  text.resize(used);
  return text;
}

}  // namespace naoxcs::sim
