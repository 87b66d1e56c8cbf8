find_package(nlohmann_json REQUIRED)

# naoxcs::experiment — runs the paper's experiments on any RobotLink and reports them.
add_library(naoxcs_experiment STATIC
  execute_run.cpp
  experiment_report.cpp
  experiment_runner.cpp
  population_table.cpp
  preset.cpp
  progress_bar.cpp
  records_csv.cpp)
add_library(naoxcs::experiment ALIAS naoxcs_experiment)
target_include_directories(naoxcs_experiment PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(naoxcs_experiment PUBLIC naoxcs::controller nlohmann_json::nlohmann_json
  PRIVATE naoxcs_warnings)
