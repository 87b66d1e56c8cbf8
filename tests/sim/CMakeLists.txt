naoxcs_add_test(NAME sim_test
  SOURCES
    scenarios_test.cpp
  LIBS naoxcs::sim naoxcs::vision)
