find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)

# naoxcs::sim — the simulated NAO head, its camera and world; no DDS.
naoxcs_add_library(sim
  SOURCES
  simulated_head.cpp
  pinhole_camera.cpp
  scenario.cpp
  scenario_file.cpp
  regular_file.cpp
  image_header.cpp
  world_image.cpp
  background.cpp
  world.cpp
  scene_renderer.cpp
  simulated_robot.cpp
  PUBLIC naoxcs::core Eigen3::Eigen opencv_core opencv_imgproc
  PRIVATE opencv_imgcodecs)
target_compile_definitions(naoxcs_sim PRIVATE
  NAOXCS_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenarios")

# naoxcs-sim-render: looks at a scenario through the simulated camera (needs the vision layer).
add_executable(naoxcs-sim-render tools/render_main.cpp)
target_link_libraries(naoxcs-sim-render PRIVATE naoxcs::sim naoxcs::vision naoxcs::vision_cli naoxcs::cli
  opencv_imgcodecs naoxcs_warnings)

# The per-byte lighting and noise passes run on every frame; -O3 lets the compiler vectorize them.
set_source_files_properties(scene_renderer.cpp PROPERTIES COMPILE_OPTIONS "-O3")
