// Training allocates nothing per epoch: every buffer is sized when the trainer is created.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "fuzzygait/learn/benchmarks.hpp"
#include "fuzzygait/learn/training.hpp"

namespace {
std::atomic<long> allocations{0};
}

void* operator new(std::size_t size) {
  ++allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace fuzzygait::learn {
namespace {

long allocations_of_run(std::size_t epochs) {
  const auto data = mackey_glass_example();
  auto network = Network::build(grid_partition(data.training, 2)).value();
  TrainingOptions options;
  options.epochs = epochs;
  auto trainer = HybridTrainer::create(network, data.training, &data.checking, options).value();
  const long before = allocations.load();
  const auto summary = trainer.run(network);
  const long count = allocations.load() - before;
  EXPECT_EQ(summary.epochs.size(), epochs);
  return count;
}

TEST(TrainingAllocation, NoAllocationPerEpoch) {
  // The summary's epoch list is reserved once; 2 and 40 epochs allocate the same.
  EXPECT_EQ(allocations_of_run(2), allocations_of_run(40));
}

}  // namespace
}  // namespace fuzzygait::learn
