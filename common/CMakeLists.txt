find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

# naoxcs::core — std and POSIX only: logging, shutdown signal, atomic files, child processes, the
# domain message types.
naoxcs_add_library(core
  SOURCES
  atomic_file.cpp
  config_checker.cpp
  child_process.cpp
  log.cpp
  shutdown_signal.cpp
  messages.cpp
  PUBLIC Threads::Threads)

# naoxcs::cli — the command-line conventions every naoxcs executable shares.
add_library(naoxcs_cli STATIC cli.cpp cli_checks.cpp)
add_library(naoxcs::cli ALIAS naoxcs_cli)
target_link_libraries(naoxcs_cli PUBLIC naoxcs::core CLI11::CLI11 nlohmann_json::nlohmann_json
  PRIVATE naoxcs::dds naoxcs_warnings)
target_compile_definitions(naoxcs_cli PRIVATE NAOXCS_VERSION="${PROJECT_VERSION}")
