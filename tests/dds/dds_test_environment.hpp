#pragma once

#include <string>

namespace naoxcs::testing {

/// Confines this test process's DDS traffic to loopback and to itself: points CYCLONEDDS_URI at
/// the repository's loopback-only config and sets NAOXCS_DDS_TAG (which that config expands into
/// its discovery tag) to a value unique to this process, so tests run by `ctest -j` never
/// discover each other. Child processes started afterwards inherit both. Call before creating the
/// first participant; later calls return the same tag.
const std::string& IsolateDds();

}  // namespace naoxcs::testing
