#pragma once
// Counts calls of the global operator new in a test binary that links support/allocation_counter.cpp,
// so a test can prove that a hot path does not allocate after warm-up (STYLE.md, habit 2).
namespace fuzzygait::testing {

long allocation_count();

}  // namespace fuzzygait::testing
