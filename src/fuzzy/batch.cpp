// Dataset evaluation with fuzzylite's semantics: row after row, or all rows at once where no row depends on
// the one before.
#include "fuzzygait/fuzzy/batch.hpp"

#include <cmath>

namespace fuzzygait::fuzzy {

Result<Dataset> evaluate_dataset(const Engine& engine, const Controller& controller, const Dataset& data,
                                 std::string_view file_name) {
  std::vector<std::size_t> columns;
  Diagnostics problems;
  for (const auto& input : engine.inputs) {
    std::size_t c = 0;
    while (c < data.names.size() && data.names[c] != input.name) ++c;
    if (c == data.names.size())
      problems.push_back({std::string(file_name), 1, 1, "expected a column for input variable `" + input.name + "`"});
    columns.push_back(c);
  }
  if (!problems.empty()) return problems;
  Dataset result;
  for (const auto& input : engine.inputs) result.names.push_back(input.name);
  for (const auto& output : engine.outputs) result.names.push_back(output.name);
  if (controller.uses_batch_path() && !controller.reads_previous_outputs()) {
    // No row reads the one before it (no lock-previous, no formula reading an output; disabled outputs
    // stay NaN either way): all rows at once, in blocks.
    std::vector<double> inputs, outputs(data.rows.size() * engine.outputs.size(), kNaN);
    inputs.reserve(data.rows.size() * columns.size());
    for (const auto& row : data.rows)
      for (const std::size_t c : columns) inputs.push_back(row[c]);
    auto workspace = controller.make_batch_workspace();
    controller.evaluate_rows(inputs, outputs, workspace);
    for (std::size_t r = 0; r < data.rows.size(); ++r) {
      std::vector<double> out_row(inputs.begin() + static_cast<std::ptrdiff_t>(r * columns.size()),
                                  inputs.begin() + static_cast<std::ptrdiff_t>((r + 1) * columns.size()));
      out_row.insert(out_row.end(), outputs.begin() + static_cast<std::ptrdiff_t>(r * engine.outputs.size()),
                     outputs.begin() + static_cast<std::ptrdiff_t>((r + 1) * engine.outputs.size()));
      result.rows.push_back(std::move(out_row));
    }
    return result;
  }
  auto workspace = controller.make_workspace();
  std::vector<double> inputs(engine.inputs.size());
  std::vector<double> previous(engine.outputs.size(), kNaN), outputs(engine.outputs.size());
  for (const auto& row : data.rows) {
    for (std::size_t i = 0; i < columns.size(); ++i) inputs[i] = row[columns[i]];
    outputs = previous;
    controller.evaluate(inputs, outputs, workspace);
    for (std::size_t o = 0; o < outputs.size(); ++o)
      if (std::isfinite(outputs[o])) previous[o] = outputs[o];  // fuzzylite keeps the last finite value
    std::vector<double> out_row = inputs;
    out_row.insert(out_row.end(), outputs.begin(), outputs.end());
    result.rows.push_back(std::move(out_row));
  }
  return result;
}

Dataset grid_dataset(const Engine& engine, int points) {
  Dataset grid;
  for (const auto& input : engine.inputs) grid.names.push_back(input.name);
  const auto n = static_cast<std::size_t>(points < 1 ? 1 : points);
  std::size_t total = 1;
  for (std::size_t i = 0; i < engine.inputs.size(); ++i) total *= n;
  std::vector<std::size_t> at(engine.inputs.size(), 0);
  for (std::size_t r = 0; r < total; ++r) {
    std::vector<double> values;
    for (std::size_t i = 0; i < engine.inputs.size(); ++i) {
      const auto& input = engine.inputs[i];
      const double step = n > 1 ? (input.maximum - input.minimum) / static_cast<double>(n - 1) : 0.0;
      values.push_back(input.minimum + static_cast<double>(at[i]) * step);
    }
    grid.rows.push_back(std::move(values));
    for (std::size_t i = engine.inputs.size(); i-- > 0;) {
      if (++at[i] < n) break;
      at[i] = 0;
    }
  }
  return grid;
}

}  // namespace fuzzygait::fuzzy
