# naoxcs::controller — trials, explore strategies, the two explore/exploit frameworks, records.
# One .cpp per header, named after it.
add_library(naoxcs_controller STATIC
  action_selector.cpp
  controller_config.cpp
  explore_strategy.cpp
  framework_kind.cpp
  framework_state.cpp
  learning_controller.cpp
  learning_rates.cpp
  paper_framework.cpp
  robot_environment.cpp
  trial_config.cpp
  trial_framework.cpp
  trial_kind.cpp
  trial_runner.cpp
  wilson_framework.cpp)
add_library(naoxcs::controller ALIAS naoxcs_controller)
target_include_directories(naoxcs_controller PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(naoxcs_controller PUBLIC naoxcs::core naoxcs::xcs naoxcs::vision
  PRIVATE naoxcs_warnings)
