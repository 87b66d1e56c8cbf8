naoxcs_add_test(NAME in_process_link_test
  SOURCES in_process_robot_link_test.cpp
  LIBS naoxcs::in_process_link)

naoxcs_add_test(NAME dds_robot_link_test
  SOURCES dds_robot_link_test.cpp
  LIBS naoxcs::client_link naoxcs_dds_test_support)

# The contract both RobotLinks keep: DdsRobotLink against a HeadServer, InProcessRobotLink.
naoxcs_add_test(NAME robot_link_contract_test
  SOURCES robot_link_contract_test.cpp
  LIBS naoxcs::client_link naoxcs::in_process_link naoxcs::server naoxcs_dds_test_support)

naoxcs_add_test(NAME session_identity_test
  SOURCES session_identity_test.cpp
  LIBS naoxcs::client_link)
