#pragma once

#include <sys/types.h>

#include <chrono>
#include <functional>
#include <string>

namespace naoxcs::testing {

/// Runs `body` in a forked child process, as another DDS participant on the same host. Cyclone
/// 0.10.2 does not keep participants of different security settings apart inside one process (an
/// unsecured and a secured participant in one domain crash it while matching; a second identity
/// never matches), so a rogue or a watcher runs here, forked before this process touches DDS.
/// The child waits for Go(); `body` gets a file descriptor that becomes readable when Finish()
/// asks it to stop, and returns the text Finish() hands back.
class ForkedParticipant {
 public:
  explicit ForkedParticipant(std::function<std::string(int stop_fd)> body);
  ~ForkedParticipant();
  ForkedParticipant(const ForkedParticipant&) = delete;
  ForkedParticipant& operator=(const ForkedParticipant&) = delete;

  /// Lets the child start.
  void Go();

  /// Asks the child to stop and waits at most `timeout` for its result; throws when it does not
  /// answer in time or fails ("error: ..." from an exception in `body`).
  std::string Finish(std::chrono::milliseconds timeout);

 private:
  pid_t pid_ = -1;
  int control_fd_ = -1;  // parent's write end: 'g' go, 's' stop
  int result_fd_ = -1;   // parent's read end
};

}  // namespace naoxcs::testing
