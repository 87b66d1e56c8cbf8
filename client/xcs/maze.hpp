#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "client/xcs/bit_string.hpp"
#include "client/xcs/random.hpp"

namespace naoxcs::xcs {

/// A multi-step grid world read from the usual text map format (Wilson's Woods, Lanzi's mazes).
///
/// Map text: one line per row, all rows of equal width; '*' or '.' is an empty cell, 'O', 'Q' and
/// 'T' are obstacles, 'F' and 'G' are food. The world wraps around at its edges (Woods1/Woods2 are
/// tori; bordered mazes never reach the edge). The animat senses its 8 neighbours, starting north
/// and going clockwise (N, NE, E, SE, S, SW, W, NW), each coded in 3 bits as in Wilson's Woods2
/// (empty 000, O 010, Q 011, T 010, F 110, G 111) or in 2 bits (empty 00, obstacle 10, food 11).
/// Action a in 0..7 moves one cell in direction a of that same order; a move into an obstacle
/// leaves the animat in place; a move onto food gives the reward 1000 and ends the problem.
class Maze {
 public:
  /// A cell position, column x and row y (row 0 is the first line of the map).
  struct Position {
    int x = 0;
    int y = 0;
    friend bool operator==(const Position&, const Position&) = default;
  };

  /// The result of one move.
  struct Outcome {
    double reward = 0;  ///< 1000 on food, else 0.
    bool at_food = false;
  };

  /// Parses map text; `cell_bits` is 2, 3, or 0 to choose 3 when the map uses Q, T or G and 2
  /// otherwise. Throws std::invalid_argument naming `source`, line and column for an unknown
  /// character, rows of unequal width, or a map without food or without an empty cell.
  static Maze FromText(std::string_view text, const std::string& source = "<map>",
                       int cell_bits = 0);

  /// Reads and parses a map file; throws std::invalid_argument if it cannot be read or is bad.
  static Maze FromFile(const std::filesystem::path& path, int cell_bits = 0);

  /// Returns the width in cells.
  int width() const { return width_; }

  /// Returns the height in cells.
  int height() const { return height_; }

  /// Returns the map character at `p` ('.' is reported as '*').
  char At(Position p) const;

  /// Returns the bits per sensed cell (2 or 3).
  int cell_bits() const { return cell_bits_; }

  /// Returns the input length: 8 neighbours times cell_bits().
  std::size_t input_length() const { return static_cast<std::size_t>(8 * cell_bits_); }

  /// The number of actions (8 directions).
  static constexpr int kActionCount = 8;

  /// The food reward.
  static constexpr double kFoodReward = 1000.0;

  /// Returns the empty cells, the possible start positions.
  const std::vector<Position>& empty_cells() const { return empty_cells_; }

  /// Returns a start position drawn uniformly from the empty cells.
  Position RandomStart(Random& random) const;

  /// Returns what the animat at `p` senses.
  BitString Sense(Position p) const;

  /// Writes what the animat at `p` senses into `out` (which must have input_length() bits).
  void Sense(Position p, BitString& out) const;

  /// Moves the animat at `p` in direction `action` (0 = north, clockwise) and reports the outcome.
  Outcome Move(Position& p, int action) const;

  /// Returns the shortest number of steps to food from `p` (breadth-first search), -1 if food
  /// cannot be reached from `p`.
  int StepsToFood(Position p) const;

  /// Returns the mean of StepsToFood() over the empty cells that reach food: the optimum.
  double OptimalMeanSteps() const;

 private:
  Maze() = default;
  Position Neighbour(Position p, int direction) const;
  int Code(char c) const;

  int width_ = 0;
  int height_ = 0;
  int cell_bits_ = 2;
  std::vector<char> cells_;
  std::vector<Position> empty_cells_;
  std::vector<int> distance_;
};

}  // namespace naoxcs::xcs
