find_package(OpenCV 4 REQUIRED COMPONENTS imgcodecs)
naoxcs_add_test(NAME vision_test
  SOURCES
    red_thresholds_test.cpp
    reward_test.cpp
    red_grid_encoder_test.cpp
    real_photo_test.cpp
    grid_config_file_test.cpp
    calibration_test.cpp
  LIBS naoxcs::vision opencv_imgcodecs)
