#include "common/dds/participant.hpp"

#include <string>

#include "common/dds/dds_error.hpp"

namespace naoxcs::dds {

Participant::Participant(std::uint32_t domain_id)
    : domain_id_(domain_id),
      entity_(Check(dds_create_participant(domain_id, nullptr, nullptr),
                    "create participant on domain " + std::to_string(domain_id))) {}

}  // namespace naoxcs::dds
