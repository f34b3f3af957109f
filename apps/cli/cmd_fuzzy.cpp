// `fuzzygait fuzzy eval|format|check`: evaluate an FLL controller on a dataset or grid, print it in
// canonical form, or list every problem in it.
#include <CLI/CLI.hpp>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli_errors.hpp"
#include "commands.hpp"
#include "fuzzygait/fuzzy/batch.hpp"
#include "fuzzygait/fuzzy/c_code.hpp"
#include "fuzzygait/fuzzy/controller.hpp"
#include "fuzzygait/fuzzy/controller_file.hpp"
#include "fuzzygait/fuzzy/fcl.hpp"
#include "fuzzygait/fuzzy/fis.hpp"
#include "fuzzygait/fuzzy/fld.hpp"
#include "fuzzygait/fuzzy/fll.hpp"
#include "fuzzygait/io/atomic_file.hpp"

namespace fuzzygait::cli {
namespace {

using namespace fuzzygait::fuzzy;

std::string read_text_file(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw UsageError(path + ": no such file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError(path + ": cannot open for reading");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// FLL, or FIS or FCL by the extension .fis or .fcl.
Result<Engine> read_engine(const std::string& path) { return read_controller_text(read_text_file(path), path); }

Engine load_engine(const std::string& path) {
  auto engine = read_engine(path);
  if (!engine) throw InputError(engine.errors());
  return std::move(engine).value();
}

void emit(const std::string& text, const std::string& output_path) {
  if (output_path.empty()) {
    std::cout << text;
    return;
  }
  if (const auto problem = io::write_file_atomically(output_path, text); !problem.empty()) throw UsageError(problem);
}

Dataset input_rows(const Engine& engine, const std::string& data_path, int grid) {
  if (!data_path.empty()) {
    auto dataset = read_fld(read_text_file(data_path), data_path);
    if (!dataset) throw InputError(dataset.errors());
    return std::move(dataset).value();
  }
  double total = 1;
  for (std::size_t i = 0; i < engine.inputs.size(); ++i) total *= grid;
  if (total > 1e7) throw UsageError("--grid " + std::to_string(grid) + " makes more than 10 million rows");
  for (const auto& input : engine.inputs)
    if (!std::isfinite(input.minimum) || !std::isfinite(input.maximum))
      throw UsageError("--grid needs finite ranges, but input `" + input.name + "` has an infinite one");
  return grid_dataset(engine, grid);
}

struct EvalOptions {
  std::string fll, data, output;
  int grid = 0;
  int decimals = 9;
  bool exact = false;
};

void run_eval(const EvalOptions& options) {
  if (options.data.empty() == (options.grid == 0)) throw UsageError("fuzzy eval: give exactly one of --data FILE or --grid N");
  const Engine engine = load_engine(options.fll);
  auto controller = Controller::build(engine, BuildOptions{options.exact});
  if (!controller) throw InputError(controller.errors());
  const std::string data_name = options.data.empty() ? "<grid>" : options.data;
  auto result = evaluate_dataset(engine, *controller, input_rows(engine, options.data, options.grid), data_name);
  if (!result) throw InputError(result.errors());
  emit(write_fld(*result, options.decimals), options.output);
}

std::string_view method_name(OutputMethod method) {
  switch (method) {
    case OutputMethod::Weighted: return "weighted average (exact)";
    case OutputMethod::Sampled: return "sampled";
    case OutputMethod::SampledAdditive: return "additive, sampled";
    case OutputMethod::ExactAdditive: return "additive (exact with --exact)";
    case OutputMethod::ExactMinMax: return "exact min/max centroid (with --exact)";
  }
  return "?";
}

void run_check(const std::string& path) {
  auto engine = read_engine(path);
  if (!engine) throw InputError(engine.errors());
  auto controller = Controller::build(*engine, BuildOptions{true});
  if (!controller) throw InputError(controller.errors());
  std::cout << path << ": ok (" << engine->inputs.size() << " inputs, " << engine->outputs.size() << " outputs, "
            << engine->rule_blocks.size() << " rule blocks)\n";
  for (std::size_t o = 0; o < engine->outputs.size(); ++o)
    std::cout << "  output " << engine->outputs[o].name << ": " << method_name(controller->output_method(o)) << "\n";
}

struct ConvertOptions {
  std::string input, to, output;
};

// The same engine in another format: what the target cannot say is refused (exit 1), nothing is dropped.
void run_convert(const ConvertOptions& o) {
  const Engine engine = load_engine(o.input);
  if (o.to == "fll") return emit(write_fll(engine), o.output);
  auto text = o.to == "fis" ? write_fis(engine) : write_fcl(engine);
  if (!text) {
    auto errors = text.errors();
    for (auto& e : errors) e.file = o.input;
    throw InputError(errors);
  }
  emit(*text, o.output);
}

struct CompileOptions {
  std::string input, out, header, prefix;
  bool single_precision = false, batch = false, exact = false;
};

// The prefix by default: the --out file's stem, made a C identifier.
std::string default_prefix(const std::string& out) {
  std::string name = std::filesystem::path(out).stem().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) name = "fuzzy_" + name;
  return name;
}

// Standalone C99 for the engine (fuzzy/c_code.hpp); what has no C form here is refused (exit 1), nothing written.
void run_compile(const CompileOptions& o) {
  const Engine engine = load_engine(o.input);
  CCodeOptions options;
  options.prefix = o.prefix.empty() ? default_prefix(o.out) : o.prefix;
  if (!o.header.empty()) options.header_name = std::filesystem::path(o.header).filename().string();
  options.single_precision = o.single_precision;
  options.batch = o.batch;
  options.exact = o.exact;
  auto code = write_c(engine, options, o.input);
  if (!code) throw InputError(code.errors());
  emit(code->source, o.out);
  if (!o.header.empty()) emit(code->header, o.header);
}

}  // namespace

void add_fuzzy_commands(CLI::App& app) {
  auto* fuzzy = app.add_subcommand("fuzzy", "Fuzzy controllers: evaluate, format, check and convert FLL, FIS and FCL files");
  fuzzy->require_subcommand(1);

  auto eval_options = std::make_shared<EvalOptions>();
  auto* eval = fuzzy->add_subcommand("eval", "Evaluate FILE.fll on a dataset (--data) or a grid (--grid); prints FLD");
  eval->add_option("fll", eval_options->fll, "the controller (FLL, or FIS or FCL by its .fis or .fcl extension)")->required();
  eval->add_option("--data", eval_options->data, "an FLD dataset whose input columns are evaluated");
  eval->add_option("--grid", eval_options->grid, "N values per input over its range, every combination")
      ->check(CLI::Range(1, 1000000));
  eval->add_option("--decimals", eval_options->decimals, "digits after the decimal point (default 9)")
      ->check(CLI::Range(1, 17));
  eval->add_flag("--exact", eval_options->exact, "closed forms instead of sampling where they exist");
  eval->add_option("-o,--output", eval_options->output, "write to this file instead of standard output");
  eval->callback([eval_options] { run_eval(*eval_options); });

  auto format_path = std::make_shared<std::pair<std::string, std::string>>();
  auto* format = fuzzy->add_subcommand("format", "Print FILE.fll in canonical FLL (full-precision numbers)");
  format->add_option("fll", format_path->first, "the controller (FLL, or FIS or FCL by its .fis or .fcl extension)")->required();
  format->add_option("-o,--output", format_path->second, "write to this file instead of standard output");
  format->callback([format_path] { emit(write_fll(load_engine(format_path->first)), format_path->second); });

  auto check_path = std::make_shared<std::string>();
  auto* check = fuzzy->add_subcommand("check", "List every problem in FILE.fll (exit 1 if any)");
  check->add_option("fll", *check_path, "the controller (FLL, or FIS or FCL by its .fis or .fcl extension)")->required();
  check->callback([check_path] { run_check(*check_path); });

  auto convert_options = std::make_shared<ConvertOptions>();
  auto* convert = fuzzy->add_subcommand("convert", "Write FILE (FLL, or FIS or FCL by its .fis or .fcl extension) as FLL, FIS or FCL");
  convert->add_option("file", convert_options->input, "the controller (.fll, .fis or .fcl)")->required();
  convert->add_option("--to", convert_options->to, "fll, fis or fcl")->required()->check(CLI::IsMember({"fll", "fis", "fcl"}));
  convert->add_option("-o,--output", convert_options->output, "write to this file instead of standard output");
  convert->callback([convert_options] { run_convert(*convert_options); });

  auto compile_options = std::make_shared<CompileOptions>();
  auto* compile = fuzzy->add_subcommand("compile", "Write FILE (FLL, or FIS or FCL by its .fis or .fcl extension) as standalone C99");
  compile->add_option("file", compile_options->input, "the controller (.fll, .fis or .fcl)")->required();
  compile->add_option("--out", compile_options->out, "the C file to write: void P_evaluate(const double* inputs, double* outputs)")
      ->required();
  compile->add_option("--header", compile_options->header, "also write this header (the declaration, P_INPUT_COUNT, P_OUTPUT_COUNT)");
  compile->add_option("--prefix", compile_options->prefix, "P, a C identifier (default: the --out file's stem)");
  compile->add_flag("--float", compile_options->single_precision, "float inputs and outputs (the arithmetic in double)");
  compile->add_flag("--exact", compile_options->exact, "closed forms instead of sampling where they exist (as fuzzy eval --exact)");
  compile->add_flag("--batch", compile_options->batch,
                    "also P_evaluate_rows(inputs, outputs, rows): many rows at once, each with its own outputs");
  compile->callback([compile_options] { run_compile(*compile_options); });
}

}  // namespace fuzzygait::cli
