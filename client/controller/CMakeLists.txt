if(NOT TARGET naoxcs::xcs OR NOT TARGET naoxcs::vision)
  message(STATUS "naoxcs::controller needs naoxcs::xcs and naoxcs::vision; skipped")
  return()
endif()

# naoxcs::controller — trials, explore strategies, the two explore/exploit frameworks, records.
add_library(naoxcs_controller STATIC
  action_selector.cpp
  config.cpp
  enums.cpp
  learning_controller.cpp
  robot_environment.cpp
  trial_framework.cpp
  trial_runner.cpp)
add_library(naoxcs::controller ALIAS naoxcs_controller)
target_include_directories(naoxcs_controller PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(naoxcs_controller PUBLIC naoxcs::core naoxcs::xcs naoxcs::vision
  PRIVATE naoxcs_warnings)
