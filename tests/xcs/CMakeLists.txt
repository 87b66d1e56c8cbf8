naoxcs_add_test(NAME xcs_test
  SOURCES
    condition_test.cpp
  LIBS naoxcs::xcs)
