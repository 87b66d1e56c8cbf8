# naoxcs::dds — RAII wrappers over Cyclone DDS's C API, QoS profiles, typed readers and writers,
# and the one place where domain messages meet the generated C structs.
add_library(naoxcs_dds STATIC
  conversion.cpp
  dds_error.cpp
  match.cpp
  participant.cpp
  qos.cpp
  ros2_conversion.cpp
  ros2_qos.cpp
  security_config.cpp
  wait_set.cpp)
add_library(naoxcs::dds ALIAS naoxcs_dds)
target_link_libraries(naoxcs_dds PUBLIC naoxcs::idl naoxcs::ros2_idl naoxcs::core PRIVATE naoxcs_warnings)
