#pragma once

#include <cstdint>
#include <string>

namespace naoxcs::testing {

/// Confines this test process's DDS traffic to loopback and to itself: points CYCLONEDDS_URI at
/// the repository's loopback-only config and sets NAOXCS_DDS_TAG (which that config expands into
/// its discovery tag) to a value unique to this process, so tests run by `ctest -j` never
/// discover each other. Child processes started afterwards inherit both. Call before creating the
/// first participant; later calls return the same tag.
const std::string& IsolateDds();

/// The variant for code that must run without a discovery tag (the naoqi-ros2 backend refuses
/// one, as a real ROS 2 node has none): points CYCLONEDDS_URI at an untagged loopback-only config
/// (tests/dds/cyclonedds-loopback-untagged.xml), unsets NAOXCS_DDS_TAG, and claims a domain id in
/// [100, 230) that no other test process holds (an exclusive lock on a file in the temporary
/// directory, held until the process exits). Use the returned id for every participant. Do not
/// combine with IsolateDds() in one process; later calls return the same id.
std::uint32_t IsolateDdsByDomain();

}  // namespace naoxcs::testing
