#include "client/xcs/maze.hpp"

#include <gtest/gtest.h>

#include <string>

namespace naoxcs::xcs {
namespace {

std::string MapPath(const std::string& name) {
  return std::string(NAOXCS_SOURCE_DIR) + "/tests/data/mazes/" + name;
}

TEST(MazeTest, OptimaOfThePublishedMaps) {
  // Published optima: Maze4 3.5 steps (Lanzi), Woods2 about 1.7 (Wilson 1995).
  EXPECT_DOUBLE_EQ(Maze::FromFile(MapPath("maze4.txt")).OptimalMeanSteps(), 3.5);
  EXPECT_NEAR(Maze::FromFile(MapPath("woods2.txt")).OptimalMeanSteps(), 1.7, 0.02);
  EXPECT_GT(Maze::FromFile(MapPath("maze5.txt")).OptimalMeanSteps(), 4.0);
}

TEST(MazeTest, CodesNeighboursClockwiseFromNorth) {
  const Maze maze = Maze::FromText("OOO\nO*F\nOOO\n");
  EXPECT_EQ(maze.cell_bits(), 2);
  ASSERT_EQ(maze.empty_cells().size(), 1U);
  // N, NE are obstacles (10), E is food (11), the rest obstacles.
  EXPECT_EQ(maze.Sense({1, 1}).ToString(), "1010111010101010");
}

TEST(MazeTest, WoodsCodingUsesThreeBits) {
  const Maze maze = Maze::FromText("QOF\n*.*\nG**\n");
  EXPECT_EQ(maze.cell_bits(), 3);
  EXPECT_EQ(maze.input_length(), 24U);
  // From (1,1): N = O 010, NE = F 110, E = empty, SE = empty, S = empty, SW = G 111, W = empty,
  // NW = Q 011.
  EXPECT_EQ(maze.Sense({1, 1}).ToString(), "010110000000000111000011");
}

TEST(MazeTest, MovesStopAtObstaclesAndEndOnFood) {
  const Maze maze = Maze::FromText("OOOO\nO**F\nOOOO\n");
  Maze::Position p{1, 1};
  EXPECT_FALSE(maze.Move(p, 0).at_food);  // north is a wall
  EXPECT_EQ(p, (Maze::Position{1, 1}));
  EXPECT_FALSE(maze.Move(p, 2).at_food);
  EXPECT_EQ(p, (Maze::Position{2, 1}));
  const Maze::Outcome food = maze.Move(p, 2);
  EXPECT_TRUE(food.at_food);
  EXPECT_EQ(food.reward, 1000);
}

TEST(MazeTest, WrapsAroundTheEdges) {
  const Maze maze = Maze::FromText("F**\n***\n");
  Maze::Position p{2, 1};
  EXPECT_TRUE(maze.Move(p, 3).at_food);  // south-east wraps to (0, 0)
}

TEST(MazeTest, BadMapsGetClearErrors) {
  auto message = [](const std::string& text) {
    try {
      Maze::FromText(text, "m.txt");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("OOO\nO*X\n").find("m.txt:2:3: unknown map character 'X'"), std::string::npos)
      << message("OOO\nO*X\n");
  EXPECT_NE(message("OOO\nO*\nOOF\n").find("m.txt:2: row has 2 cells"), std::string::npos);
  EXPECT_NE(message("OOO\nO*O\n").find("no food"), std::string::npos);
  EXPECT_NE(message("OOF\n").find("no empty cell"), std::string::npos);
  EXPECT_NE(message("").find("empty"), std::string::npos);
  EXPECT_THROW(Maze::FromFile("/nonexistent/map.txt"), std::invalid_argument);
}

TEST(MazeTest, AcceptsDotsCarriageReturnsAndTrailingBlankLines) {
  const Maze maze = Maze::FromText("OOO\r\nO.F\r\nOOO\r\n\r\n");
  EXPECT_EQ(maze.height(), 3);
  EXPECT_EQ(maze.At({1, 1}), '*');
}

}  // namespace
}  // namespace naoxcs::xcs
