find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc)
find_package(nlohmann_json REQUIRED)

# naoxcs::vision — camera frame -> red mask -> 3x3 grid -> the paper's 9-bit state and reward;
# the vision config file and the calibration that writes it.
naoxcs_add_library(vision
  SOURCES
  red_thresholds.cpp
  grid_config.cpp
  grid_observation.cpp
  reward.cpp
  red_grid_encoder.cpp
  grid_config_file.cpp
  calibration.cpp
  PUBLIC naoxcs::core opencv_core opencv_imgproc nlohmann_json::nlohmann_json)
# The per-pixel red test is the hot loop of every learning step; -O3 lets the compiler vectorize it.
set_source_files_properties(red_grid_encoder.cpp PROPERTIES COMPILE_OPTIONS "-O3")

# naoxcs::vision_cli — the vision flags (--vision-config and per-field overrides) of the
# naoxcs-client subcommands; apart so the vision library itself needs no CLI.
# ImageFileToWrite() checks an output image name against OpenCV's encoders.
find_package(OpenCV 4 REQUIRED COMPONENTS imgcodecs)
add_library(naoxcs_vision_cli STATIC vision_options.cpp image_output.cpp)
add_library(naoxcs::vision_cli ALIAS naoxcs_vision_cli)
target_link_libraries(naoxcs_vision_cli PUBLIC naoxcs::vision naoxcs::cli
  PRIVATE opencv_imgcodecs naoxcs_warnings)
