#include "client/xcs/population_printer.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "tests/xcs/test_support.hpp"

namespace naoxcs::xcs {
namespace {

using testing::MakeClassifier;

TEST(PopulationPrinterTest, PrintsTableThreeColumnsSorted) {
  Population pop(9);
  pop.Add(MakeClassifier("1001#0000", 1, 10, 0, 0.01, 0, 1));
  pop.Add(MakeClassifier("#0###0##0", 3, 355.7, 95.1, 0.99, 13, 5));
  pop.Add(MakeClassifier("0##00#00#", 1, 262.6, 40.1, 0.41, 16, 9));
  std::ostringstream out;
  PrintOptions options;
  options.sort = SortKey::kFitness;
  options.action_bits = 2;
  PrintPopulation(out, pop, options);
  const std::string text = out.str();
  EXPECT_EQ(text.substr(0, text.find('\n')),
            "Condition  Action  Prediction  Error  Fitness  Exp.  Num.");
  const auto first = text.find("#0###0##0  11");
  const auto second = text.find("0##00#00#  01");
  const auto third = text.find("1001#0000  01");
  ASSERT_NE(first, std::string::npos) << text;
  ASSERT_NE(second, std::string::npos) << text;
  ASSERT_NE(third, std::string::npos) << text;
  EXPECT_LT(first, second);
  EXPECT_LT(second, third);
  EXPECT_NE(text.find("355.7   95.1     0.99    13     5"), std::string::npos) << text;
}

TEST(PopulationPrinterTest, LimitAndSortKeys) {
  Population pop(1);
  pop.Add(MakeClassifier("0", 0, 1, 0, 0.1, 3));
  pop.Add(MakeClassifier("1", 0, 2, 0, 0.1, 1));
  std::ostringstream out;
  PrintOptions options;
  options.sort = ParseSortKey("experience");
  options.descending = false;
  options.limit = 1;
  PrintPopulation(out, pop, options);
  EXPECT_NE(out.str().find("\n1 "), std::string::npos) << out.str();
  EXPECT_EQ(out.str().find("\n0 "), std::string::npos) << out.str();
  EXPECT_THROW(ParseSortKey("speed"), std::invalid_argument);
}

}  // namespace
}  // namespace naoxcs::xcs
