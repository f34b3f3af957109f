// FLD datasets for training: shape checks with file:line, round trip, error measures.
#include <gtest/gtest.h>

#include <cmath>

#include "fuzzygait/learn/dataset.hpp"

namespace fuzzygait::learn {
namespace {

TEST(Dataset, ReadsInputsThenTarget) {
  const auto data = read_fld("# comment\nx y out\n1 2 3\n\n4 5 6 # trailing\n", "d.fld", 2);
  ASSERT_TRUE(data.ok()) << to_string(data.errors());
  EXPECT_EQ(data->names, (std::vector<std::string>{"x", "y", "out"}));
  ASSERT_EQ(data->rows(), 2u);
  EXPECT_EQ(data->input_row(1)[0], 4.0);
  EXPECT_EQ(data->input_row(1)[1], 5.0);
  EXPECT_EQ(data->targets[1], 6.0);
}

TEST(Dataset, WrongColumnCountInTheHeaderNamesItsLine) {
  const auto data = read_fld("\n# two inputs expected\nx out\n1 2\n", "d.fld", 2);
  ASSERT_FALSE(data.ok());
  ASSERT_EQ(data.errors().size(), 1u);
  EXPECT_EQ(data.errors()[0].to_string(),
            "d.fld:3:1: expected 3 columns (the controller's 2 inputs, then its output), the header names 2");
}

TEST(Dataset, ReportsEveryMalformedRow) {
  const auto data = read_fld("x y out\n1 2 3\n1 2\n1 two 3\n4 5 6 7\n", "d.fld", 2);
  ASSERT_FALSE(data.ok());
  ASSERT_EQ(data.errors().size(), 3u) << to_string(data.errors());
  EXPECT_EQ(data.errors()[0].line, 3u);
  EXPECT_EQ(data.errors()[1].line, 4u);
  EXPECT_EQ(data.errors()[1].column, 3u);
  EXPECT_EQ(data.errors()[2].line, 5u);
}

TEST(Dataset, RejectsValuesThatAreNotFinite) {
  const auto data = read_fld("x out\n1 2\nnan 3\n4 inf\n", "d.fld", 1);
  ASSERT_FALSE(data.ok());
  ASSERT_EQ(data.errors().size(), 2u);
  EXPECT_EQ(data.errors()[0].to_string(), "d.fld:3: column 1 (x) is nan: training needs finite numbers");
  EXPECT_EQ(data.errors()[1].line, 4u);
}

TEST(Dataset, RejectsEmptyData) {
  EXPECT_FALSE(read_fld("", "d.fld", 1).ok());
  const auto header_only = read_fld("x out\n", "d.fld", 1);
  ASSERT_FALSE(header_only.ok());
  EXPECT_NE(to_string(header_only.errors()).find("no rows"), std::string::npos);
  const auto missing = read_fld_file("/nonexistent/d.fld", 1);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(to_string(missing.errors()).find("cannot open"), std::string::npos);
}

TEST(Dataset, WritesEveryDigit) {
  Dataset data;
  data.names = {"a", "b"};
  data.input_count = 1;
  const double x[] = {0.1 + 0.2};
  data.add_row(x, 1.0 / 3.0);
  const auto back = read_fld(write_fld(data), "", 1).value();
  EXPECT_EQ(back.inputs, data.inputs);
  EXPECT_EQ(back.targets, data.targets);
  EXPECT_EQ(back.names, data.names);
}

TEST(ErrorMeasures, RmseAndJangsApe) {
  const double predicted[] = {1.0, 2.5, 2.0};
  const double target[] = {1.0, 2.0, 4.0};
  EXPECT_NEAR(root_mean_square_error(predicted, target), std::sqrt((0.25 + 4.0) / 3.0), 1e-15);
  EXPECT_NEAR(average_percentage_error(predicted, target), 100.0 * (0.25 + 0.5) / 3.0, 1e-12);
}

}  // namespace
}  // namespace fuzzygait::learn
