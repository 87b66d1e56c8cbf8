# naoxcs::controller — trials, explore strategies, the two explore/exploit frameworks, records.
# One .cpp per header, named after it.
naoxcs_add_library(controller
  SOURCES
  action_selector.cpp
  controller_config.cpp
  explore_strategy.cpp
  framework_kind.cpp
  framework_state.cpp
  learning_controller.cpp
  learned_rule.cpp
  learning_rates.cpp
  paper_framework.cpp
  robot_environment.cpp
  trial_config.cpp
  trial_framework.cpp
  trial_kind.cpp
  trial_runner.cpp
  wilson_framework.cpp
  PUBLIC naoxcs::core naoxcs::xcs naoxcs::vision)
