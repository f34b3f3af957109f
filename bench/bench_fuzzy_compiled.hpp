#pragma once
// The C that `fuzzygait fuzzy compile` writes for the engines handwritten/<stem> covers, two sampled Mamdani
// engines and the walk's controllers, generated and built as plain C99 by the build (bench_fuzzy.cmake), linked into bench_fuzzy as
// compiled_c/<stem>: what a game that compiles its controllers gets, beside the hand-written floor and the
// engine. Each is checked against Controller::evaluate on the file it was compiled from before it is timed.
#include <span>

namespace fuzzygait::bench::compiled {

struct CompiledC {
  const char* stem;
  const char* path;  // the controller file it was compiled from
  void (*evaluate)(const double* inputs, double* outputs);
};

std::span<const CompiledC> all();

}  // namespace fuzzygait::bench::compiled
