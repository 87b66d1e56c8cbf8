naoxcs_add_test(NAME common_test
  SOURCES atomic_file_test.cpp atomic_file_full_disk_test.cpp child_process_test.cpp config_checker_test.cpp log_test.cpp shutdown_signal_test.cpp
  LIBS naoxcs::core)

naoxcs_add_test(NAME cli_checks_test
  SOURCES cli_checks_test.cpp
  LIBS naoxcs::cli)
