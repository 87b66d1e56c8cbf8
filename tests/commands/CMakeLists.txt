naoxcs_add_test(NAME link_options_test
  SOURCES link_options_test.cpp
  LIBS naoxcs::client_commands)
