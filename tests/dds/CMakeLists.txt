# Every DDS test process isolates itself with this (loopback config, its own discovery tag).
add_library(naoxcs_dds_test_support STATIC dds_test_environment.cpp)
target_include_directories(naoxcs_dds_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(naoxcs_dds_test_support PRIVATE NAOXCS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(naoxcs_dds_test_support PRIVATE naoxcs_warnings)

naoxcs_add_test(NAME dds_test
  SOURCES conversion_test.cpp qos_test.cpp reader_test.cpp wait_set_test.cpp wire_test.cpp
    ros2_conformance_test.cpp
  LIBS naoxcs::dds naoxcs_dds_test_support)
