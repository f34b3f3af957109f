#pragma once
// The compiled controller: built once from an Engine, then evaluated by index into caller-owned outputs
// with no allocation, no exception, no string and no virtual call. Immutable, so one controller serves
// many threads at once, each with its own Workspace.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/fuzzy/engine.hpp"

namespace fuzzygait::fuzzy {

class Controller;
namespace detail {
struct ControllerData;
const ControllerData& controller_data(const Controller& controller);  // the library's own code generators
}

struct BuildOptions {
  // Closed forms where they exist: the additive Mamdani centroid sum w_i A_i c_i / sum w_i A_i with the
  // exact area A_i and centroid c_i of each output term over the output range (instead of sampling at
  // the defuzzifier's resolution), and the exact centroid of min/max outputs with piecewise linear terms
  // (OutputMethod::ExactMinMax). Takagi-Sugeno and Tsukamoto outputs are always exact. Outputs with
  // no closed form are sampled as fuzzylite does; has_exact_form() tells which.
  bool exact = false;
  // The flat fast path where the engine allows it (Controller::uses_fast_path): rules that chain one
  // operator over `input is [hedges] term` or `any`, no consequent hedges, General activation, every
  // output additive or a weighted sum/average of constants; or, for engines whose outputs are all
  // weighted sums/averages of Constant, Linear or Function terms, the flat Takagi-Sugeno path. Its results are the general path's within
  // an ulp or two (edge widths as reciprocals); false forces the general path.
  bool fast_path = true;
};

// How an output is computed once the rules have fired.
enum class OutputMethod : std::uint8_t {
  Weighted,         // Takagi-Sugeno / Tsukamoto weighted average or sum: exact
  Sampled,          // integral defuzzifier over the aggregated set sampled at the resolution (fuzzylite)
  SampledAdditive,  // product implication + unbounded sum + centroid, sampled sums precomputed per term
  ExactAdditive,    // the same, with exact areas and centroids
  ExactMinMax,      // (exact) Centroid of Minimum/AlgebraicProduct implication + Maximum aggregation over
                    // piecewise linear terms, integrated exactly over its pieces
};

class Controller {
 public:
  // Caller-owned scratch memory, sized once by make_workspace(); one per thread.
  class Workspace {
   public:
    Workspace() = default;

   private:
    friend class Controller;
    std::vector<double> reals_;
    std::vector<std::uint32_t> indices_;
  };

  // Scratch memory for evaluate_rows, sized once by make_batch_workspace(); one per thread.
  class BatchWorkspace {
   public:
    BatchWorkspace() = default;

   private:
    friend class Controller;
    Workspace row_;              // engines evaluated row by row
    std::vector<double> lanes_;  // one block of rows, structure of arrays (the Takagi-Sugeno path)
  };

  static Result<Controller> build(const Engine& engine, BuildOptions options = {});

  std::size_t input_count() const;
  std::size_t output_count() const;
  std::optional<std::size_t> input_index(std::string_view name) const;  // build time only: not for hot loops
  std::optional<std::size_t> output_index(std::string_view name) const;
  Workspace make_workspace() const;

  // `inputs` has input_count() values; `outputs` has output_count() values and is in/out: it holds the
  // previous values (used by lock-previous when no rule fires; NaN means none) and receives the new ones.
  // Wrong sizes or a workspace from another controller: every output becomes NaN.
  void evaluate(std::span<const double> inputs, std::span<double> outputs, Workspace& ws) const noexcept;

  BatchWorkspace make_batch_workspace() const;
  // Many rows at once: `inputs` is rows x input_count() values and `outputs` rows x output_count(), both row
  // major. Exactly evaluate() on each row with that row's own previous outputs (in/out, as in evaluate():
  // state never passes from one row to the next; rows are independent, e.g. one per character). Engines
  // on a flat path (uses_batch_path(): the Takagi-Sugeno path and the additive fast path) are evaluated in
  // blocks of 64 rows with vector instructions, with evaluate()'s bits (but for `sin` in formulas: glibc's
  // vector sine, within 4 ulp); others row by row. No allocation, no exception; one workspace per thread.
  // Sizes that are not a whole number of rows, or a workspace from another controller: every output NaN.
  void evaluate_rows(std::span<const double> inputs, std::span<double> outputs, BatchWorkspace& ws) const noexcept;
  bool uses_batch_path() const;  // evaluate_rows evaluates in blocks (the flat paths)
  // Whether a row's outputs depend on the previous outputs passed in (lock-previous, a Function term that
  // reads an output variable); disabled outputs keep theirs in any case. Dataset evaluation, where each
  // row's previous outputs are the last row's, may use evaluate_rows only when this is false.
  bool reads_previous_outputs() const;

  bool exact() const;  // every output in closed form
  bool has_exact_form(std::size_t output) const;
  OutputMethod output_method(std::size_t output) const;
  bool uses_fast_path() const;  // evaluate() takes a flat path (BuildOptions::fast_path): either below
  bool uses_sugeno_path() const;  // the flat Takagi-Sugeno path (weighted constant/Linear/Function outputs)

 private:
  explicit Controller(std::shared_ptr<const detail::ControllerData> data);
  friend const detail::ControllerData& detail::controller_data(const Controller& controller);
  std::shared_ptr<const detail::ControllerData> data_;
};

}  // namespace fuzzygait::fuzzy
