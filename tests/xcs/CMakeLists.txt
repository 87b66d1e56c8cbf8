naoxcs_add_test(NAME xcs_test
  SOURCES
    action_set_test.cpp
    bit_string_test.cpp
    condition_test.cpp
    covering_test.cpp
    crossover_test.cpp
    deletion_test.cpp
    genetic_algorithm_test.cpp
    maze_test.cpp
    multiplexer_test.cpp
    mutation_test.cpp
    parameters_test.cpp
    population_printer_test.cpp
    population_test.cpp
    prediction_array_test.cpp
    selection_test.cpp
    serialization_test.cpp
    specify_test.cpp
    subsumption_test.cpp
    update_test.cpp
    xcs_test.cpp
  LIBS naoxcs::xcs)

# The learning tests run whole learning curves; the sanitizer build uses fewer seeds.
naoxcs_add_test(NAME xcs_learning_test
  SOURCES learning_curve_test.cpp
  LIBS naoxcs::xcs)
if(NAOXCS_SANITIZE)
  target_compile_definitions(xcs_learning_test PRIVATE NAOXCS_XCS_FEW_SEEDS)
endif()

naoxcs_add_test(NAME xcs_command_test
  SOURCES tools/xcs_command_test.cpp
  LIBS naoxcs::xcs)
add_dependencies(xcs_command_test naoxcs-xcs)
