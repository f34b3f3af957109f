#pragma once
// The flat Takagi-Sugeno path over many rows at once (Controller::evaluate_rows), and the additive fast
// path in the same form (SugenoPlan::additive): blocks of kLanes rows, each stage of evaluate_sugeno
// (lock-range, every membership, every rule kernel, every Linear and Function consequent, every output
// sum) a loop over the block's rows that the compiler vectorizes. Each row gets evaluate_sugeno's (or
// evaluate_fast's) arithmetic in its order, so the results are the same bits, but for `sin` in formulas
// (glibc's vector sine, within 4 ulp); a row's previous outputs (lock-previous, formulas reading outputs)
// are the values in its own output row.
#include <cstddef>
#include <cstdint>
#include <span>

#include "expression.hpp"
#include "sugeno_path.hpp"

namespace fuzzygait::fuzzy::detail {

inline constexpr std::size_t kLanes = 64;  // rows per block

// The lane memory (doubles) one block needs: the caller's, so that evaluation allocates nothing.
std::size_t sugeno_lane_count(const SugenoPlan& plan);

// `inputs`: rows x inputs, row major; `outputs`: rows x outputs, row major, in/out as in evaluate_sugeno.
// `lanes`: sugeno_lane_count(plan) doubles.
void evaluate_sugeno_rows(const SugenoPlan& plan, std::span<const expression::Program> programs,
                          const double* inputs, double* outputs, std::size_t rows, double* lanes) noexcept;

// Which compiled version of the block loops evaluate_sugeno_rows runs: the best the processor has, or (for
// tests, which compare every version with evaluate()) the one named, where the processor has it.
enum class RowsIsa : std::uint8_t { Best, Avx512, Avx2, Baseline };
void force_rows_isa(RowsIsa isa) noexcept;
bool has_rows_isa(RowsIsa isa);

}  // namespace fuzzygait::fuzzy::detail
