#pragma once

#include <dds/dds.h>

#include <chrono>
#include <cstdint>
#include <vector>

#include "common/dds/entity.hpp"
#include "common/dds/participant.hpp"

namespace naoxcs::dds {

/// A condition a thread can trigger by hand, e.g. to wake a waitset for shutdown. Trigger() is
/// safe from any thread, including a signal-handling thread.
class GuardCondition {
 public:
  explicit GuardCondition(const Participant& participant);

  void Trigger();
  void Reset();
  bool triggered() const;
  dds_entity_t handle() const { return entity_.handle(); }

 private:
  Entity entity_;
};

/// Fires while a reader holds samples in the states of its mask.
class ReadCondition {
 public:
  /// `mask`: the sample, view and instance states that count (default: any).
  explicit ReadCondition(dds_entity_t reader, std::uint32_t mask = DDS_ANY_STATE);
  dds_entity_t handle() const { return entity_.handle(); }

 private:
  Entity entity_;
};

/// A waitset: attach conditions with a token each, then Wait() for any of them.
class WaitSet {
 public:
  explicit WaitSet(const Participant& participant);

  /// Attaches `condition` (a guard, read or status condition) with `token`, which Wait() returns
  /// when the condition fires.
  void Attach(dds_entity_t condition, std::intptr_t token);
  void Detach(dds_entity_t condition);

  /// Blocks until a condition fires or `timeout` passes; returns the tokens of those that fired
  /// (empty on timeout).
  std::vector<std::intptr_t> Wait(std::chrono::nanoseconds timeout);

  dds_entity_t handle() const { return entity_.handle(); }

 private:
  Entity entity_;
  std::size_t attached_ = 0;
};

}  // namespace naoxcs::dds
