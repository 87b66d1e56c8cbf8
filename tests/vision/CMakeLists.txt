find_package(OpenCV 4 REQUIRED COMPONENTS imgcodecs)
naoxcs_add_test(NAME vision_test
  SOURCES
    grid_observation_test.cpp
    red_thresholds_test.cpp
    reward_test.cpp
    red_grid_encoder_test.cpp
    real_photo_test.cpp
    grid_config_file_test.cpp
    calibration_test.cpp
    vision_options_test.cpp
  LIBS naoxcs::vision naoxcs::vision_cli opencv_imgcodecs)

# The calibrate subcommand end to end: a simulated frame of the paper's Fig. 2(c), a rectangle on
# the ball; the derived thresholds must still give the figure's bits, and the file is written.
if(TARGET naoxcs-client)
  add_test(NAME CalibrateCommand.WritesConfigThatKeepsTheBits
    COMMAND naoxcs-client calibrate --json
      --image ${PROJECT_SOURCE_DIR}/tests/data/images/sim_fig2c.png --rect 85,57,30,30
      --out ${CMAKE_CURRENT_BINARY_DIR}/calibrated-vision.json)
  set_tests_properties(CalibrateCommand.WritesConfigThatKeepsTheBits PROPERTIES
    PASS_REGULAR_EXPRESSION "\"bits\":\"110110000\".*\"written\"")
  add_test(NAME CalibrateCommand.RefusesARectangleOutsideTheImage
    COMMAND naoxcs-client calibrate
      --image ${PROJECT_SOURCE_DIR}/tests/data/images/sim_fig2c.png --rect 300,200,50,50)
  set_tests_properties(CalibrateCommand.RefusesARectangleOutsideTheImage PROPERTIES
    PASS_REGULAR_EXPRESSION "error: calibration rectangle 300,200,50,50")
endif()
