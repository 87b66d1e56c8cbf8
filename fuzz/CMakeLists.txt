# libFuzzer harnesses, one per parser that reads outside input. Built only with NAOXCS_FUZZ=ON
# (clang); scripts/fuzz.sh configures build-fuzz/, builds the `fuzz` target and runs each one.
add_custom_target(fuzz)

# naoxcs_add_fuzzer(name libs...): fuzz_<name> from <name>_fuzz.cpp, seeded by corpus/<name>/.
function(naoxcs_add_fuzzer name)
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN} naoxcs_warnings)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzz fuzz_${name})
endfunction()

naoxcs_add_fuzzer(scenario_parser naoxcs::sim)
naoxcs_add_fuzzer(maze_parser naoxcs::xcs)
naoxcs_add_fuzzer(population_loader naoxcs::xcs)
naoxcs_add_fuzzer(image_header naoxcs::sim)
naoxcs_add_fuzzer(wire_conversion naoxcs::dds)
naoxcs_add_fuzzer(console_request naoxcs::console_guard)
