// The 18 datasets shipped with fuzzylite 6, reproduced from their FLL engines.
#include "fuzzy_support.hpp"

#include "fuzzygait/fuzzy/controller.hpp"

namespace fuzzygait::testing {
namespace {

class ShippedDataset : public ::testing::TestWithParam<std::filesystem::path> {};

TEST_P(ShippedDataset, ReproducedWithinOneMillionth) {
  const auto fld = GetParam();
  auto fll = fld;
  fll.replace_extension(".fll");
  const auto engine = read_engine_or_fail(fll);
  auto controller = fuzzy::Controller::build(engine);
  ASSERT_TRUE(controller.ok()) << to_string(controller.errors());
  const auto expected = read_dataset_or_fail(fld);
  ASSERT_GT(expected.rows.size(), 100u);
  auto actual = fuzzy::evaluate_dataset(engine, *controller, expected, fld.string());
  ASSERT_TRUE(actual.ok()) << to_string(actual.errors());
  expect_same_dataset(expected, *actual, 1e-6, fld.string());
}

TEST(ShippedDatasets, AllEighteenArePresent) { EXPECT_EQ(example_files(".fld").size(), 18u); }

INSTANTIATE_TEST_SUITE_P(Fuzzylite6, ShippedDataset, ::testing::ValuesIn(example_files(".fld")),
                         [](const auto& param_info) { return example_name(param_info.param); });

}  // namespace
}  // namespace fuzzygait::testing
