// Training allocates nothing per epoch: every buffer is sized when the trainer is created.
// The counter (tests/support) replaces every form of operator new, so it is sanitizer-clean.
#include <gtest/gtest.h>

#include <cstdlib>

#include "fuzzygait/learn/benchmarks.hpp"
#include "fuzzygait/learn/training.hpp"
#include "support/allocation_counter.hpp"

namespace fuzzygait::learn {
namespace {

long allocations_of_run(std::size_t epochs) {
  const auto data = mackey_glass_example();
  auto network = Network::build(grid_partition(data.training, 2)).value();
  TrainingOptions options;
  options.epochs = epochs;
  auto trainer = HybridTrainer::create(network, data.training, &data.checking, options).value();
  const long before = fuzzygait::testing::allocation_count();
  const auto summary = trainer.run(network);
  const long count = fuzzygait::testing::allocation_count() - before;
  EXPECT_EQ(summary.epochs.size(), epochs);
  return count;
}

TEST(TrainingAllocation, NoAllocationPerEpoch) {
  // The summary's epoch list is reserved once; 2 and 40 epochs allocate the same.
  EXPECT_EQ(allocations_of_run(2), allocations_of_run(40));
}

}  // namespace
}  // namespace fuzzygait::learn
