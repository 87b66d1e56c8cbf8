naoxcs_add_test(NAME in_process_link_test
  SOURCES in_process_robot_link_test.cpp
  LIBS naoxcs::in_process_link)

naoxcs_add_test(NAME dds_robot_link_test
  SOURCES dds_robot_link_test.cpp
  LIBS naoxcs::client_link naoxcs_dds_test_support)
