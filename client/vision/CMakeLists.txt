find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)

# naoxcs::vision — camera frame -> red mask -> 3x3 grid -> the paper's 9-bit state and reward.
add_library(naoxcs_vision STATIC
  red_thresholds.cpp
  grid_config.cpp
  grid_observation.cpp
  reward.cpp
  red_grid_encoder.cpp)
add_library(naoxcs::vision ALIAS naoxcs_vision)
target_include_directories(naoxcs_vision PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(naoxcs_vision PUBLIC naoxcs::core opencv_core opencv_imgproc
  PRIVATE naoxcs_warnings)
# The per-pixel red test is the hot loop of every learning step; -O3 lets the compiler vectorize it.
set_source_files_properties(red_grid_encoder.cpp PROPERTIES COMPILE_OPTIONS "-O3")
