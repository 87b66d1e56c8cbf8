// libFuzzer harness: the maze map parser (client/xcs/maze.hpp). The first byte chooses the cell
// bits (0, 2, 3 or an invalid value), the rest is the map. A map that parses is walked: every
// empty cell sensed, every action tried from it, the optimum computed.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string_view>

#include "client/xcs/maze.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using naoxcs::xcs::Maze;
  if (size == 0) return 0;
  constexpr int kBits[] = {0, 2, 3, 1};
  const int cell_bits = kBits[data[0] % 4];
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    const Maze maze = Maze::FromText(text, "fuzz.map", cell_bits);
    for (const Maze::Position& start : maze.empty_cells()) {
      if (maze.Sense(start).size() != maze.input_length()) std::abort();
      for (int action = 0; action < Maze::kActionCount; ++action) {
        Maze::Position p = start;
        maze.Move(p, action);
        if (p.x < 0 || p.x >= maze.width() || p.y < 0 || p.y >= maze.height()) std::abort();
      }
      maze.StepsToFood(start);
    }
    maze.OptimalMeanSteps();
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
