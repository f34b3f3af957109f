// Controller::evaluate_rows: the flat Takagi-Sugeno path and the additive fast path over blocks of rows
// (sugeno_rows.hpp), other engines row by row through evaluate().
#include <algorithm>

#include "compiled.hpp"
#include "fuzzygait/fuzzy/controller.hpp"
#include "sugeno_rows.hpp"

namespace fuzzygait::fuzzy {

namespace {
const detail::SugenoPlan* rows_plan(const detail::ControllerData& d) {
  if (d.sugeno) return &d.sugeno_plan;
  return d.fast ? &d.additive_plan : nullptr;
}
}  // namespace

Controller::BatchWorkspace Controller::make_batch_workspace() const {
  BatchWorkspace ws;
  ws.row_ = make_workspace();
  if (const auto* plan = rows_plan(*data_)) ws.lanes_.assign(detail::sugeno_lane_count(*plan), 0.0);
  return ws;
}

void Controller::evaluate_rows(std::span<const double> inputs, std::span<double> outputs,
                               BatchWorkspace& ws) const noexcept {
  const detail::ControllerData& d = *data_;
  const std::size_t input_count = d.inputs.size(), output_count = d.outputs.size();
  const std::size_t rows = output_count > 0 ? outputs.size() / output_count : 0;
  const detail::SugenoPlan* plan = rows_plan(d);
  const bool lanes_fit = !plan || ws.lanes_.size() == detail::sugeno_lane_count(*plan);
  if (rows * output_count != outputs.size() || inputs.size() != rows * input_count || !lanes_fit ||
      ws.row_.reals_.size() != d.real_count() || ws.row_.indices_.size() != d.index_count()) {
    std::fill(outputs.begin(), outputs.end(), kNaN);
    return;
  }
  if (plan)
    return detail::evaluate_sugeno_rows(*plan, d.programs, inputs.data(), outputs.data(), rows,
                                        ws.lanes_.data());
  for (std::size_t r = 0; r < rows; ++r)
    evaluate(inputs.subspan(r * input_count, input_count), outputs.subspan(r * output_count, output_count),
             ws.row_);
}

bool Controller::uses_batch_path() const {
  return rows_plan(*data_) != nullptr;
}

bool Controller::reads_previous_outputs() const {
  if (data_->reads_outputs) return true;
  return std::any_of(data_->outputs.begin(), data_->outputs.end(),
                     [](const detail::CompiledOutput& output) { return output.lock_previous; });
}

}  // namespace fuzzygait::fuzzy
