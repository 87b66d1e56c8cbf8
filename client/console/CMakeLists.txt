find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian's cpp-httplib is a compiled library; its pkg-config flags must match how it was built.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib>=0.11)
# The terminal's line editor: libedit (BSD licence; Debian: libedit-dev).
pkg_check_modules(LIBEDIT REQUIRED IMPORTED_TARGET libedit)

# The page, with its chart library installed from npm into the build tree (never committed).
find_program(NAOXCS_NPM npm)
if(NOT NAOXCS_NPM)
  message(FATAL_ERROR "npm is needed to vendor the console page's chart library (Debian: npm)")
endif()
set(web_src ${CMAKE_CURRENT_SOURCE_DIR}/web)
set(web_out ${CMAKE_CURRENT_BINARY_DIR}/web)
set(npm_dir ${CMAKE_CURRENT_BINARY_DIR}/npm)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/npm)
set(npm_stamp ${npm_dir}/node_modules/.package-lock.json)
add_custom_command(
  OUTPUT ${npm_stamp}
  COMMAND ${CMAKE_COMMAND} -E copy ${web_src}/package.json ${web_src}/package-lock.json ${npm_dir}
  COMMAND ${NAOXCS_NPM} ci --no-audit --no-fund --ignore-scripts --loglevel=error
  COMMAND ${CMAKE_COMMAND} -E touch ${npm_stamp}
  WORKING_DIRECTORY ${npm_dir}
  DEPENDS ${web_src}/package.json ${web_src}/package-lock.json
  COMMENT "Installing the console page's npm packages (npm ci)"
  VERBATIM)
set(web_files index.html console.css console.js messages.js plots.js)
set(web_outputs)
foreach(f ${web_files})
  list(APPEND web_outputs ${web_out}/${f})
  add_custom_command(OUTPUT ${web_out}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy ${web_src}/${f} ${web_out}/${f}
    DEPENDS ${web_src}/${f} VERBATIM)
endforeach()
set(uplot_dist ${npm_dir}/node_modules/uplot/dist)
list(APPEND web_outputs ${web_out}/vendor/uPlot.iife.min.js ${web_out}/vendor/uPlot.min.css
  ${web_out}/vendor/uPlot.LICENSE)
add_custom_command(
  OUTPUT ${web_out}/vendor/uPlot.iife.min.js ${web_out}/vendor/uPlot.min.css ${web_out}/vendor/uPlot.LICENSE
  COMMAND ${CMAKE_COMMAND} -E make_directory ${web_out}/vendor
  COMMAND ${CMAKE_COMMAND} -E copy ${uplot_dist}/uPlot.iife.min.js ${uplot_dist}/uPlot.min.css
    ${web_out}/vendor
  COMMAND ${CMAKE_COMMAND} -E copy ${npm_dir}/node_modules/uplot/LICENSE ${web_out}/vendor/uPlot.LICENSE
  DEPENDS ${npm_stamp} VERBATIM)
add_custom_target(naoxcs_console_web ALL DEPENDS ${web_outputs})

# naoxcs::console_guard — who may talk to the console's HTTP side; small, so fuzz/ links it alone.
add_library(naoxcs_console_guard STATIC request_guard.cpp)
add_library(naoxcs::console_guard ALIAS naoxcs_console_guard)
target_link_libraries(naoxcs_console_guard PUBLIC nlohmann_json::nlohmann_json PRIVATE naoxcs_warnings)
target_include_directories(naoxcs_console_guard PUBLIC ${PROJECT_SOURCE_DIR})

# naoxcs::console — the operator console: session runner, HTTP API, streams, terminal commands.
add_library(naoxcs_console STATIC
  api_json.cpp
  command_args.cpp
  command_table.cpp
  connection_report.cpp
  controller_learner.cpp
  deferred_link.cpp
  emergency_stop.cpp
  environment_change.cpp
  environment_request.cpp
  learner_settings.cpp
  learner.cpp
  manual_head.cpp
  plot_history.cpp
  population_commands.cpp
  population_query.cpp
  population_store.cpp
  supervised_link.cpp
  frame_monitor.cpp
  encode_jpeg.cpp
  session_config.cpp
  session.cpp
  session_snapshot.cpp
  trial_log.cpp
  step_attempt.cpp
  run_state.cpp
  console_server.cpp
  line_editor.cpp
  terminal_completion.cpp
  terminal_console.cpp
  terminal_table.cpp)
add_library(naoxcs::console ALIAS naoxcs_console)
add_dependencies(naoxcs_console naoxcs_console_web)
target_link_libraries(naoxcs_console
  PUBLIC naoxcs::console_guard naoxcs::core naoxcs::controller naoxcs::vision nlohmann_json::nlohmann_json opencv_core Threads::Threads
  PRIVATE opencv_imgproc opencv_imgcodecs PkgConfig::HTTPLIB PkgConfig::LIBEDIT naoxcs_warnings)
target_include_directories(naoxcs_console PUBLIC ${OpenCV_INCLUDE_DIRS})
# The page built with this tree, the default for --web-root.
target_compile_definitions(naoxcs_console PUBLIC NAOXCS_CONSOLE_WEB_ROOT="${web_out}")
