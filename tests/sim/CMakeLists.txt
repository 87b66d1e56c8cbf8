naoxcs_add_test(NAME sim_test
  SOURCES
    simulated_head_test.cpp
    pinhole_camera_test.cpp
    scenario_file_test.cpp
    scene_renderer_test.cpp
    world_test.cpp
    simulated_robot_test.cpp
    scenarios_test.cpp
    scenario_source_test.cpp
    image_header_test.cpp
  LIBS naoxcs::sim naoxcs::vision opencv_imgcodecs)

naoxcs_add_test(NAME sim_backend_test
  SOURCES sim_backend_test.cpp
  LIBS naoxcs::server naoxcs::vision opencv_imgcodecs)

# naoxcs-server --backend sim and naoxcs-client as separate processes.
find_package(nlohmann_json REQUIRED)
naoxcs_add_test(NAME sim_server_test
  SOURCES sim_server_test.cpp ${PROJECT_SOURCE_DIR}/tests/client/child_process.cpp
  LIBS naoxcs::client_link naoxcs::vision naoxcs_dds_test_support nlohmann_json::nlohmann_json
    opencv_imgcodecs)
add_dependencies(sim_server_test naoxcs-server naoxcs-client)
