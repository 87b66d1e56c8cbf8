naoxcs_add_test(NAME server_core_test
  SOURCES command_executor_test.cpp command_validator_test.cpp backends/mock_backend_test.cpp
    command_admission_test.cpp robot_lease_test.cpp
  LIBS naoxcs::server_core)

naoxcs_add_test(NAME backend_registry_test
  SOURCES backend_registry_test.cpp
  LIBS naoxcs::backends)

naoxcs_add_test(NAME naoqi_backend_test
  SOURCES backends/naoqi_backend_test.cpp backends/naoqi_dds_config_test.cpp
    backends/naoqi_doctor_test.cpp
  LIBS naoxcs::backends naoxcs::fake_naoqi naoxcs_dds_test_support)

naoxcs_add_test(NAME head_server_test
  SOURCES head_server_test.cpp
  LIBS naoxcs::server naoxcs::backends naoxcs::client_link naoxcs_dds_test_support)

naoxcs_add_test(NAME sim_backend_test
  SOURCES backends/sim_backend_test.cpp
  LIBS naoxcs::backends naoxcs::vision opencv_imgcodecs)

# The contract every registered backend keeps (naoqi-ros2 against its stand-in driver).
naoxcs_add_test(NAME backend_contract_test
  SOURCES backends/backend_contract_test.cpp
  LIBS naoxcs::backends naoxcs::server_core naoxcs::fake_naoqi naoxcs_dds_test_support)

# The lease, and commands from others, replays, floods and oversized texts.
naoxcs_add_test(NAME head_server_lease_test
  SOURCES head_server_lease_test.cpp
  LIBS naoxcs::server naoxcs::backends naoxcs::client_link naoxcs_dds_test_support)
