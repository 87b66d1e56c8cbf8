#include "client/xcs/maze.hpp"

#include <deque>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace naoxcs::xcs {

namespace {

constexpr int kDx[8] = {0, 1, 1, 1, 0, -1, -1, -1};
constexpr int kDy[8] = {-1, -1, 0, 1, 1, 1, 0, -1};

bool IsObstacle(char c) {
  return c == 'O' || c == 'Q' || c == 'T';
}
bool IsFood(char c) {
  return c == 'F' || c == 'G';
}

}  // namespace

Maze Maze::FromText(std::string_view text, const std::string& source, int cell_bits) {
  if (cell_bits != 0 && cell_bits != 2 && cell_bits != 3) {
    throw std::invalid_argument(source + ": cell bits must be 2 or 3, got " +
                                std::to_string(cell_bits));
  }
  std::vector<std::string> rows;
  std::size_t line_number = 0;
  std::size_t start = 0;
  bool needs_three = false;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) {
      end = text.size();
    }
    std::string row(text.substr(start, end - start));
    start = end + 1;
    ++line_number;
    if (!row.empty() && row.back() == '\r') {
      row.pop_back();
    }
    if (row.empty()) {
      if (end == text.size()) {
        break;
      }
      // Blank lines may only trail the map.
      const std::string_view rest = text.substr(std::min(start, text.size()));
      if (rest.find_first_not_of("\r\n \t") != std::string_view::npos) {
        throw std::invalid_argument(source + ":" + std::to_string(line_number) +
                                    ": empty line inside the map");
      }
      break;
    }
    for (std::size_t col = 0; col < row.size(); ++col) {
      const char c = row[col];
      if (c != '*' && c != '.' && !IsObstacle(c) && !IsFood(c)) {
        throw std::invalid_argument(source + ":" + std::to_string(line_number) + ":" +
                                    std::to_string(col + 1) + ": unknown map character '" +
                                    std::string(1, c) +
                                    "' (empty * or ., obstacles O Q T, food F G)");
      }
      needs_three = needs_three || c == 'Q' || c == 'T' || c == 'G';
    }
    if (!rows.empty() && row.size() != rows.front().size()) {
      throw std::invalid_argument(source + ":" + std::to_string(line_number) + ": row has " +
                                  std::to_string(row.size()) + " cells, the first row has " +
                                  std::to_string(rows.front().size()));
    }
    rows.push_back(row);
    if (end == text.size()) {
      break;
    }
  }
  if (rows.empty()) {
    throw std::invalid_argument(source + ": the map is empty");
  }
  Maze maze;
  maze.height_ = static_cast<int>(rows.size());
  maze.width_ = static_cast<int>(rows.front().size());
  maze.cell_bits_ = cell_bits != 0 ? cell_bits : (needs_three ? 3 : 2);
  bool has_food = false;
  for (int y = 0; y < maze.height_; ++y) {
    for (int x = 0; x < maze.width_; ++x) {
      char c = rows[static_cast<std::size_t>(y)][static_cast<std::size_t>(x)];
      if (c == '.') {
        c = '*';
      }
      maze.cells_.push_back(c);
      if (c == '*') {
        maze.empty_cells_.push_back({x, y});
      }
      has_food = has_food || IsFood(c);
    }
  }
  if (!has_food) {
    throw std::invalid_argument(source + ": the map has no food cell (F or G)");
  }
  if (maze.empty_cells_.empty()) {
    throw std::invalid_argument(source + ": the map has no empty cell to start from (* or .)");
  }
  // Distances to food, by breadth-first search backwards from every food cell.
  maze.distance_.assign(maze.cells_.size(), -1);
  std::deque<Position> frontier;
  for (int y = 0; y < maze.height_; ++y) {
    for (int x = 0; x < maze.width_; ++x) {
      if (IsFood(maze.At({x, y}))) {
        maze.distance_[static_cast<std::size_t>(y * maze.width_ + x)] = 0;
        frontier.push_back({x, y});
      }
    }
  }
  while (!frontier.empty()) {
    const Position p = frontier.front();
    frontier.pop_front();
    const int d = maze.distance_[static_cast<std::size_t>(p.y * maze.width_ + p.x)];
    for (int dir = 0; dir < 8; ++dir) {
      const Position q = maze.Neighbour(p, dir);
      const auto qi = static_cast<std::size_t>(q.y * maze.width_ + q.x);
      if (maze.distance_[qi] < 0 && maze.At(q) == '*') {
        maze.distance_[qi] = d + 1;
        frontier.push_back(q);
      }
    }
  }
  return maze;
}

Maze Maze::FromFile(const std::filesystem::path& path, int cell_bits) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::invalid_argument("cannot open map file " + path.string());
  }
  std::ostringstream text;
  text << in.rdbuf();
  return FromText(text.str(), path.string(), cell_bits);
}

char Maze::At(Position p) const {
  return cells_[static_cast<std::size_t>(p.y * width_ + p.x)];
}

Maze::Position Maze::Neighbour(Position p, int direction) const {
  return {(p.x + kDx[direction] + width_) % width_, (p.y + kDy[direction] + height_) % height_};
}

int Maze::Code(char c) const {
  if (cell_bits_ == 3) {
    switch (c) {
      case 'O':
      case 'T':
        return 0b010;
      case 'Q':
        return 0b011;
      case 'F':
        return 0b110;
      case 'G':
        return 0b111;
      default:
        return 0;
    }
  }
  if (IsObstacle(c)) {
    return 0b10;
  }
  return IsFood(c) ? 0b11 : 0;
}

Maze::Position Maze::RandomStart(Random& random) const {
  return empty_cells_[random.Below(empty_cells_.size())];
}

BitString Maze::Sense(Position p) const {
  BitString out(input_length());
  Sense(p, out);
  return out;
}

void Maze::Sense(Position p, BitString& out) const {
  std::size_t bit = 0;
  for (int dir = 0; dir < 8; ++dir) {
    const int code = Code(At(Neighbour(p, dir)));
    // The code's most significant bit comes first, as the codes are written above.
    for (int b = cell_bits_ - 1; b >= 0; --b) {
      out.Set(bit++, ((code >> b) & 1) != 0);
    }
  }
}

Maze::Outcome Maze::Move(Position& p, int action) const {
  const Position next = Neighbour(p, action);
  const char c = At(next);
  if (IsObstacle(c)) {
    return {};
  }
  p = next;
  if (IsFood(c)) {
    return {kFoodReward, true};
  }
  return {};
}

int Maze::StepsToFood(Position p) const {
  return distance_[static_cast<std::size_t>(p.y * width_ + p.x)];
}

double Maze::OptimalMeanSteps() const {
  double sum = 0;
  int reachable = 0;
  for (const Position& p : empty_cells_) {
    if (const int steps = StepsToFood(p); steps > 0) {
      sum += steps;
      ++reachable;
    }
  }
  return reachable > 0 ? sum / reachable : 0.0;
}

}  // namespace naoxcs::xcs
