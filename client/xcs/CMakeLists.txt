# naoxcs::xcs — the XCS learning classifier system (std only), with the validation problems.
naoxcs_add_library(xcs
  SOURCES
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
  xcs.cpp
  PUBLIC naoxcs::core)

add_subdirectory(tools)
