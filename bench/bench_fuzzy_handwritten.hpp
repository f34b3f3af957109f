#pragma once
// Hand-written C++ for three shipped Takagi-Sugeno engines, each for its one file and nothing else: what one
// evaluation costs with no engine at all (no description, no loops over terms or rules, every constant
// known to the compiler). bench_fuzzy registers them as handwritten/<stem>, beside fuzzylite/<stem> and
// fuzzygait_exact/<stem>, to show how far below a general engine's cost the floor of each file lies. Not part
// of the library; each one is checked against fuzzygait's exact controller on the benchmark's rows before it
// is registered (bench_fuzzy.cpp), so that it computes the same function.
#include <span>

namespace fuzzygait::bench::handwritten {

// One evaluation: inputs in the file's order, outputs in the file's order (in/out: lock-previous reads them).
using Function = void (*)(std::span<const double> inputs, std::span<double> outputs) noexcept;

// The function for a shipped engine's stem, or nullptr when there is none.
Function for_stem(const char* stem);

}  // namespace fuzzygait::bench::handwritten
