# naoxcs::xcs — the XCS learning classifier system (std only), with the validation problems.
add_library(naoxcs_xcs STATIC
  action_selection.cpp
  action_set.cpp
  bit_string.cpp
  condition.cpp
  covering.cpp
  crossover.cpp
  deletion.cpp
  genetic_algorithm.cpp
  learning_curve.cpp
  maze.cpp
  multiplexer.cpp
  mutation.cpp
  parameters.cpp
  population.cpp
  population_printer.cpp
  prediction_array.cpp
  random.cpp
  selection.cpp
  serialization.cpp
  specify.cpp
  subsumption.cpp
  update.cpp
  xcs.cpp)
add_library(naoxcs::xcs ALIAS naoxcs_xcs)
target_include_directories(naoxcs_xcs PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(naoxcs_xcs PUBLIC naoxcs::core PRIVATE naoxcs_warnings)

add_subdirectory(tools)
