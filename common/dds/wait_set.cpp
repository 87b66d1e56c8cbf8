#include "common/dds/wait_set.hpp"

#include <algorithm>

#include "common/dds/dds_error.hpp"

namespace naoxcs::dds {

GuardCondition::GuardCondition(const Participant& participant)
    : entity_(Check(dds_create_guardcondition(participant.handle()), "create guard condition")) {}

void GuardCondition::Trigger() {
  Check(dds_set_guardcondition(entity_.handle(), true), "trigger guard condition");
}

void GuardCondition::Reset() {
  Check(dds_set_guardcondition(entity_.handle(), false), "reset guard condition");
}

bool GuardCondition::triggered() const {
  bool value = false;
  Check(dds_read_guardcondition(entity_.handle(), &value), "read guard condition");
  return value;
}

ReadCondition::ReadCondition(dds_entity_t reader, std::uint32_t mask)
    : entity_(Check(dds_create_readcondition(reader, mask), "create read condition")) {}

WaitSet::WaitSet(const Participant& participant)
    : entity_(Check(dds_create_waitset(participant.handle()), "create waitset")) {}

void WaitSet::Attach(dds_entity_t condition, std::intptr_t token) {
  Check(dds_waitset_attach(entity_.handle(), condition, token), "attach to waitset");
  ++attached_;
}

void WaitSet::Detach(dds_entity_t condition) {
  Check(dds_waitset_detach(entity_.handle(), condition), "detach from waitset");
  --attached_;
}

std::vector<std::intptr_t> WaitSet::Wait(std::chrono::nanoseconds timeout) {
  std::vector<dds_attach_t> fired(std::max<std::size_t>(attached_, 1));
  const dds_return_t n = Check(dds_waitset_wait(entity_.handle(), fired.data(), fired.size(),
                                                std::max<std::int64_t>(timeout.count(), 0)),
                               "wait on waitset");
  return std::vector<std::intptr_t>(fired.begin(), fired.begin() + n);
}

}  // namespace naoxcs::dds
