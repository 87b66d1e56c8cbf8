naoxcs_add_test(NAME link_options_test
  SOURCES link_options_test.cpp
  LIBS naoxcs::client_commands)

naoxcs_add_test(NAME operator_link_test
  SOURCES operator_link_test.cpp
  LIBS naoxcs::client_commands)
