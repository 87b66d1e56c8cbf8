find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib>=0.11)

naoxcs_add_test(NAME console_session_test SOURCES session_test.cpp LIBS naoxcs::console)
naoxcs_add_test(NAME console_session_config_test SOURCES session_config_test.cpp
  LIBS naoxcs::console)
naoxcs_add_test(NAME console_terminal_test SOURCES terminal_console_test.cpp LIBS naoxcs::console)
naoxcs_add_test(NAME console_population_query_test SOURCES population_query_test.cpp
  LIBS naoxcs::console)
naoxcs_add_test(NAME console_plot_history_test SOURCES plot_history_test.cpp
  LIBS naoxcs::console)
naoxcs_add_test(NAME console_command_table_test SOURCES command_table_test.cpp
  LIBS naoxcs::console)
naoxcs_add_test(NAME console_supervised_link_test SOURCES supervised_link_test.cpp
  LIBS naoxcs::console)
naoxcs_add_test(NAME console_deferred_link_test SOURCES deferred_link_test.cpp
  LIBS naoxcs::console)
naoxcs_add_test(NAME console_server_test SOURCES console_server_test.cpp
  LIBS naoxcs::console PkgConfig::HTTPLIB)
naoxcs_add_test(NAME console_request_guard_test SOURCES request_guard_test.cpp
  LIBS naoxcs::console PkgConfig::HTTPLIB)

# End-to-end: naoxcs-server + naoxcs-client console + the page in headless Chromium (Playwright).
find_program(NAOXCS_NODE node REQUIRED)
find_program(NAOXCS_NPM npm REQUIRED)
if(NOT EXISTS /usr/bin/chromium)
  message(FATAL_ERROR "the console's browser tests need Debian's chromium (scripts/lib.sh installs it)")
endif()
set(e2e_src ${CMAKE_CURRENT_SOURCE_DIR}/e2e)
set(e2e_dir ${CMAKE_CURRENT_BINARY_DIR}/e2e)
file(MAKE_DIRECTORY ${e2e_dir})
add_custom_command(
  OUTPUT ${e2e_dir}/node_modules/.package-lock.json
  COMMAND ${CMAKE_COMMAND} -E copy ${e2e_src}/package.json ${e2e_src}/package-lock.json ${e2e_dir}
  COMMAND ${NAOXCS_NPM} ci --no-audit --no-fund --ignore-scripts --loglevel=error
  COMMAND ${CMAKE_COMMAND} -E touch ${e2e_dir}/node_modules/.package-lock.json
  WORKING_DIRECTORY ${e2e_dir}
  DEPENDS ${e2e_src}/package.json ${e2e_src}/package-lock.json
  COMMENT "Installing playwright-core for the console's browser tests (npm ci)"
  VERBATIM)
set(e2e_scripts console_e2e.mjs console_page_e2e.mjs console_soak.mjs e2e_lib.mjs)
set(e2e_copies)
foreach(f ${e2e_scripts})
  add_custom_command(
    OUTPUT ${e2e_dir}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${e2e_src}/${f} ${e2e_dir}/${f}
    DEPENDS ${e2e_src}/${f} VERBATIM)
  list(APPEND e2e_copies ${e2e_dir}/${f})
endforeach()
add_custom_target(naoxcs_console_e2e ALL
  DEPENDS ${e2e_dir}/node_modules/.package-lock.json ${e2e_copies})
# Sanitized processes start and step several times slower; the waits stretch with them.
set(e2e_scale 1)
if(NAOXCS_SANITIZE)
  set(e2e_scale 5)
endif()
add_test(NAME ConsoleE2E.BrowserAgainstServerAndClient
  COMMAND ${NAOXCS_NODE} ${e2e_dir}/console_e2e.mjs --bin ${CMAKE_BINARY_DIR}/bin
          --shots ${CMAKE_CURRENT_BINARY_DIR}/shots --backend auto
  WORKING_DIRECTORY ${e2e_dir})
set_tests_properties(ConsoleE2E.BrowserAgainstServerAndClient PROPERTIES
  TIMEOUT 300
  ENVIRONMENT "CYCLONEDDS_URI=file://${NAOXCS_CYCLONEDDS_CONFIG};NAOXCS_E2E_TIME_SCALE=${e2e_scale}")

# The page's messages, legend and bounded plot history, against an in-process console (no DDS).
add_test(NAME ConsoleE2E.PageMessagesAndBoundedHistory
  COMMAND ${NAOXCS_NODE} ${e2e_dir}/console_page_e2e.mjs --bin ${CMAKE_BINARY_DIR}/bin
  WORKING_DIRECTORY ${e2e_dir})
set_tests_properties(ConsoleE2E.PageMessagesAndBoundedHistory PROPERTIES
  TIMEOUT 300 ENVIRONMENT "NAOXCS_E2E_TIME_SCALE=${e2e_scale}")

naoxcs_add_test(NAME console_controller_learner_test SOURCES controller_learner_test.cpp
  LIBS naoxcs::console naoxcs::in_process_link)

# The terminal's tables and completion, and the real naoxcs-client console --terminal under a
# pseudo-terminal (forkpty) and from a pipe.
naoxcs_add_test(NAME console_terminal_table_test SOURCES terminal_table_test.cpp
  LIBS naoxcs::console)
find_package(nlohmann_json REQUIRED)
naoxcs_add_test(NAME console_terminal_pty_test SOURCES terminal_pty_test.cpp
  LIBS nlohmann_json::nlohmann_json util PkgConfig::HTTPLIB)
target_include_directories(console_terminal_pty_test PRIVATE ${PROJECT_SOURCE_DIR})
add_dependencies(console_terminal_pty_test naoxcs-client)
