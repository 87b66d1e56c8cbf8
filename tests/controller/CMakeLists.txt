naoxcs_add_test(NAME controller_test
  SOURCES
    action_selector_test.cpp
    learning_controller_test.cpp
    paper_framework_test.cpp
    trial_runner_test.cpp
    wilson_framework_test.cpp
  LIBS naoxcs::controller)
