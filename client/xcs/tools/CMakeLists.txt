add_executable(naoxcs-xcs naoxcs_xcs_main.cpp xcs_command.cpp)
target_link_libraries(naoxcs-xcs PRIVATE naoxcs::xcs naoxcs::cli naoxcs_warnings)
set_target_properties(naoxcs-xcs PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
