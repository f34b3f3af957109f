// The compiled controllers' table (bench_fuzzy_compiled.hpp), from the list the build generated them from.
#include "bench_fuzzy_compiled.hpp"

// compiled_c_table.inc: one FUZZYGAIT_COMPILED_C(stem, "path") per generated file (bench_fuzzy.cmake).
extern "C" {
#define FUZZYGAIT_COMPILED_C(stem, path) void compiled_##stem##_evaluate(const double* inputs, double* outputs);
#include "compiled_c_table.inc"
#undef FUZZYGAIT_COMPILED_C
}

namespace fuzzygait::bench::compiled {
namespace {

constexpr CompiledC kCompiled[] = {
#define FUZZYGAIT_COMPILED_C(stem, path) {#stem, path, compiled_##stem##_evaluate},
#include "compiled_c_table.inc"
#undef FUZZYGAIT_COMPILED_C
};

}  // namespace

std::span<const CompiledC> all() { return kCompiled; }

}  // namespace fuzzygait::bench::compiled
