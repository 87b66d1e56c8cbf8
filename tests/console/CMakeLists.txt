if(NOT TARGET naoxcs_console)
  return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib>=0.11)

naoxcs_add_test(NAME console_session_test SOURCES session_test.cpp LIBS naoxcs::console)
naoxcs_add_test(NAME console_terminal_test SOURCES terminal_console_test.cpp LIBS naoxcs::console)
naoxcs_add_test(NAME console_supervised_link_test SOURCES supervised_link_test.cpp
  LIBS naoxcs::console)
naoxcs_add_test(NAME console_server_test SOURCES console_server_test.cpp
  LIBS naoxcs::console PkgConfig::HTTPLIB)
