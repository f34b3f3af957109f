// Fuzzes the FLL reader. Invariants beyond "no crash, no leak, no undefined behaviour": a failure has
// at least one diagnostic naming the file; an accepted engine writes canonical FLL that reads back and
// writes the same text again; a small accepted engine builds and evaluates without trouble, and as a walk's
// style controller (style.fll) it is either refused with a diagnostic naming the file or gives in-range keys,
// and so as a set's frontal controller (frontal.fll), whose style and shapes then stay in their ranges.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_support.hpp"
#include "fuzzygait/fuzzy/controller.hpp"
#include "fuzzygait/fuzzy/fll.hpp"
#include "fuzzygait/gait/frontal.hpp"
#include "fuzzygait/gait/style_controller.hpp"

namespace {

using namespace fuzzygait;
using fuzzing::require;

// Sampled defuzzifiers cost resolution x terms at build time; a fuzzer run is kept to small engines.
bool small_enough_to_build(const fuzzy::Engine& engine) {
  long work = 0;
  for (const auto& output : engine.outputs)
    work += static_cast<long>(output.defuzzifier.resolution) * static_cast<long>(output.terms.size() + 1);
  return work <= 100000;
}

void evaluate_at_mid_range(const fuzzy::Engine& engine) {
  auto controller = fuzzy::Controller::build(engine);
  if (!controller) return;
  require(controller->input_count() == engine.inputs.size(), "input count differs from the engine's");
  require(controller->output_count() == engine.outputs.size(), "output count differs from the engine's");
  std::vector<double> inputs;
  for (const auto& input : engine.inputs) inputs.push_back(0.5 * input.minimum + 0.5 * input.maximum);
  std::vector<double> outputs(engine.outputs.size(), fuzzy::kNaN);
  auto workspace = controller->make_workspace();
  controller->evaluate(inputs, outputs, workspace);
  controller->evaluate(inputs, outputs, workspace);
}

void build_as_style_controller(const fuzzy::Engine& engine) {
  const auto style = gait::StyleController::build(engine, "style.fll");
  if (!style) {
    require(!style.errors().empty(), "a refused style controller has no diagnostic");
    for (const auto& d : style.errors()) require(d.file == "style.fll", "a diagnostic does not name style.fll");
    return;
  }
  for (double speed : {-1.0, 0.0, 0.3, 0.7, 5.0}) {
    const auto at = style->style_at(gait::Style{}, speed);
    for (const auto& member : gait::style_members()) {
      const double v = at.*(member.member);
      require(v >= member.min && v <= member.max, "a style controller's key is out of its range");
    }
  }
}

void build_as_frontal_controller(const fuzzy::Engine& engine) {
  const auto frontal = gait::FrontalController::build(engine, "frontal.fll");
  if (!frontal) {
    require(!frontal.errors().empty(), "a refused frontal controller has no diagnostic");
    for (const auto& d : frontal.errors()) require(d.file == "frontal.fll", "a diagnostic does not name frontal.fll");
    return;
  }
  auto workspace = frontal->make_workspace();
  for (double x : {-1.0, 0.0, 0.3, 0.7, 1.0, 5.0}) {
    const auto style = frontal->style_at(x);
    require(style.step_width_leg_lengths >= 0.02 && style.step_width_leg_lengths <= 0.3, "step width out of range");
    const auto shape = frontal->shape_at(x, workspace);
    for (double v : {shape.obliquity, shape.rotation, shape.shift})
      require(v >= -1.0 && v <= 1.0, "a frontal shape is out of -1..1");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto engine = fuzzy::read_fll(text, "fuzz.fll");
  if (!engine) {
    require(!engine.errors().empty(), "a rejected FLL has no diagnostic");
    for (const auto& d : engine.errors()) require(d.file == "fuzz.fll", "a diagnostic does not name the file");
    return 0;
  }
  const std::string canonical = fuzzy::write_fll(*engine);
  const auto again = fuzzy::read_fll(canonical, "canonical.fll");
  if (!again) {
    std::fprintf(stderr, "%s\n---\n%s", canonical.c_str(), to_string(again.errors()).c_str());
    fuzzing::finding("the canonical FLL of an accepted engine does not read back");
  }
  require(fuzzy::write_fll(*again) == canonical, "canonical FLL is not a fixed point of read and write");
  // Written over its own text (as training writes a fitted controller), it reads back as the same engine.
  const auto over = fuzzy::read_fll(fuzzy::write_fll_over(text, *engine), "over.fll");
  require(over.ok() && fuzzy::write_fll(*over) == canonical, "an engine written over its text reads back differently");
  if (small_enough_to_build(*engine)) {
    evaluate_at_mid_range(*engine);
    build_as_style_controller(*engine);
    build_as_frontal_controller(*engine);
  }
  return 0;
}
