naoxcs_add_test(NAME sim_test
  SOURCES
    simulated_head_test.cpp
    pinhole_camera_test.cpp
    scenario_file_test.cpp
    scene_renderer_test.cpp
    world_test.cpp
    simulated_robot_test.cpp
    scenarios_test.cpp
  LIBS naoxcs::sim naoxcs::vision opencv_imgcodecs)

naoxcs_add_test(NAME sim_backend_test
  SOURCES sim_backend_test.cpp
  LIBS naoxcs::server_core naoxcs::sim_backend naoxcs::vision)
