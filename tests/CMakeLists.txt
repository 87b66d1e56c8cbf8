find_package(GTest REQUIRED)
include(GoogleTest)

# naoxcs_add_test(NAME name SOURCES ... LIBS ...): one GoogleTest executable, its cases registered with ctest.
# Tests run from the build tree with the loopback-only Cyclone config and their own discovery tag.
function(naoxcs_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main naoxcs_warnings)
  target_compile_definitions(${T_NAME} PRIVATE
    NAOXCS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" NAOXCS_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${T_NAME} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "NAOXCS_SOURCE_DIR=${PROJECT_SOURCE_DIR}" ${T_PROPERTIES})
endfunction()

# One folder per part of the tree, mirroring it; every one is required.
add_subdirectory(commands)
add_subdirectory(common)
add_subdirectory(console)
add_subdirectory(controller)
add_subdirectory(dds)
add_subdirectory(experiment)
add_subdirectory(integration)
add_subdirectory(link)
add_subdirectory(security)
add_subdirectory(server)
add_subdirectory(sim)
add_subdirectory(vision)
add_subdirectory(xcs)
