# naoxcs::server_core — the DDS-free command core (validation, execution, counters) and the
# RobotBackend interface; it owns a backend's Start/Stop.
add_library(naoxcs_server_core STATIC
  backend_options.cpp
  backends/mock_backend.cpp
  command_admission.cpp
  command_executor.cpp
  command_validator.cpp
  robot_identity.cpp
  robot_lease.cpp)
add_library(naoxcs::server_core ALIAS naoxcs_server_core)
target_link_libraries(naoxcs_server_core PUBLIC naoxcs::core PRIVATE naoxcs_warnings)

# naoxcs::backends — every RobotBackend (mock, sim, naoqi-ros2) and the registry that makes them
# by name. Both naoxcs-server and naoxcs-client's in-process link use it; it holds no HeadServer.
find_package(OpenCV 4 REQUIRED COMPONENTS imgcodecs)
add_library(naoxcs_backends STATIC
  backend_registry.cpp
  backends/naoqi_backend.cpp
  backends/naoqi_dds_config.cpp
  backends/naoqi_doctor.cpp
  backends/naoqi_head_limits.cpp
  backends/sim_backend.cpp)
add_library(naoxcs::backends ALIAS naoxcs_backends)
target_link_libraries(naoxcs_backends PUBLIC naoxcs::server_core naoxcs::sim naoxcs::dds
  PRIVATE opencv_imgcodecs naoxcs_warnings)

# naoxcs::server — HeadServer, the DDS shell around the command core.
add_library(naoxcs_server STATIC head_server.cpp robot_name_claim.cpp)
add_library(naoxcs::server ALIAS naoxcs_server)
target_link_libraries(naoxcs_server PUBLIC naoxcs::server_core naoxcs::dds PRIVATE naoxcs_warnings)

add_executable(naoxcs-server main.cpp)
target_link_libraries(naoxcs-server PRIVATE naoxcs::server naoxcs::backends naoxcs::cli
  naoxcs_warnings)
set_target_properties(naoxcs-server PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# naoxcs::fake_naoqi — a stand-in for naoqi_driver speaking its ROS 2 topics (tests, and the
# naoxcs-fake-naoqi program).
add_library(naoxcs_fake_naoqi STATIC fake_naoqi/fake_naoqi_driver.cpp)
add_library(naoxcs::fake_naoqi ALIAS naoxcs_fake_naoqi)
target_link_libraries(naoxcs_fake_naoqi PUBLIC naoxcs::backends PRIVATE naoxcs_warnings)

add_executable(naoxcs-fake-naoqi fake_naoqi/fake_naoqi_main.cpp)
target_link_libraries(naoxcs-fake-naoqi PRIVATE naoxcs::fake_naoqi naoxcs::sim naoxcs::cli
  naoxcs_warnings)
set_target_properties(naoxcs-fake-naoqi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
