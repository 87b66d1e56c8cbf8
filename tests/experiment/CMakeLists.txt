if(NOT TARGET naoxcs::experiment)
  return()
endif()
naoxcs_add_test(NAME experiment_test
  SOURCES
    atomic_file_test.cpp
    experiment_runner_test.cpp
    preset_test.cpp
    records_csv_test.cpp
  LIBS naoxcs::experiment)

# naoxcs-server (sim backend) in its own process, the controller in the test process, over DDS.
if(TARGET naoxcs-server AND TARGET naoxcs::client_link)
  naoxcs_add_test(NAME learning_over_dds_test
    SOURCES learning_over_dds_test.cpp ${PROJECT_SOURCE_DIR}/tests/client/child_process.cpp
    LIBS naoxcs::experiment naoxcs::client_link naoxcs_dds_test_support)
  add_dependencies(learning_over_dds_test naoxcs-server)
endif()

# naoxcs-fake-naoqi, naoxcs-server --backend naoqi-ros2 and the controller: three processes.
if(TARGET naoxcs-server AND TARGET naoxcs-fake-naoqi AND TARGET naoxcs::client_link)
  naoxcs_add_test(NAME learning_through_fake_naoqi_test
    SOURCES learning_through_fake_naoqi_test.cpp ${PROJECT_SOURCE_DIR}/tests/client/child_process.cpp
    LIBS naoxcs::experiment naoxcs::client_link naoxcs_dds_test_support)
  add_dependencies(learning_through_fake_naoqi_test naoxcs-server naoxcs-fake-naoqi)
endif()
