naoxcs_add_test(NAME common_test
  SOURCES log_test.cpp shutdown_signal_test.cpp
  LIBS naoxcs::core)
