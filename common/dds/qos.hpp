#pragma once

#include <dds/dds.h>

#include <chrono>
#include <cstdint>
#include <memory>

namespace naoxcs::dds {

/// An owned dds_qos_t.
class Qos {
 public:
  Qos();
  const dds_qos_t* get() const { return qos_.get(); }
  dds_qos_t* get() { return qos_.get(); }

 private:
  struct Deleter {
    void operator()(dds_qos_t* qos) const { dds_delete_qos(qos); }
  };
  std::unique_ptr<dds_qos_t, Deleter> qos_;
};

/// The QoS profiles of the naoxcs topics, named after their use. Writers and readers of a topic
/// use the same profile.
namespace qos {

/// How long a server may stay silent before its status writer counts as gone.
inline constexpr std::chrono::milliseconds kStatusLease{1000};

/// camera, head_state: the newest value is what matters and a late joiner gets it at once
/// (reliable, keep-last 1, transient-local).
Qos State();

/// head_command, speech, environment_change: every request must arrive, in order (reliable,
/// keep-all, volatile: a request is meaningless to a server that was not there when it was made).
Qos Request();

/// server_status: like State(), plus an automatic liveliness lease so clients notice a server
/// that vanished without saying goodbye.
Qos Status(std::chrono::milliseconds lease = kStatusLease);

/// learning_progress: the last `depth` trials, kept for consoles that join late (reliable,
/// keep-last depth, transient-local).
Qos Progress(std::int32_t depth = 256);

}  // namespace qos
}  // namespace naoxcs::dds
