// `fuzzygait analyze FILE.bvh --out DIR`: a captured walk's sagittal clip, cycle-normalized curves, gait
// events, metrics and actor measurements, in the same files and units as a synthesized walk.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "cli_errors.hpp"
#include "commands.hpp"
#include "fuzzygait/motion/body_json.hpp"
#include "fuzzygait/motion/bvh_reader.hpp"
#include "fuzzygait/motion/capture_extraction.hpp"
#include "fuzzygait/motion/curves_csv.hpp"
#include "fuzzygait/motion/metrics_json.hpp"
#include "fuzzygait/motion/motion_csv.hpp"

namespace fuzzygait::cli {
namespace {

struct AnalyzeOptions {
  std::string input;
  std::string out_dir;
  double unit_m = 0.0;
  std::vector<std::string> mapping;
  motion::ContactDetection contacts;
};

std::vector<std::pair<std::string, std::string>> parse_mapping(const std::vector<std::string>& items) {
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const std::string& item : items) {
    const auto equals = item.find('=');
    if (equals == std::string::npos || equals == 0 || equals + 1 == item.size()) {
      throw UsageError("--map " + item + ": expected ROLE=JOINT, e.g. --map left_ball=LeftToe");
    }
    pairs.emplace_back(item.substr(0, equals), item.substr(equals + 1));
  }
  return pairs;
}

void check(const std::string& problem) {
  if (!problem.empty()) throw UsageError(problem);
}

std::string figure(double value, const char* format) {
  if (!std::isfinite(value)) return "n/a";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

void run_analyze(const AnalyzeOptions& options) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(options.input, ec))
    throw UsageError(options.input + ": no such file");
  if (options.unit_m < 0.0 || !std::isfinite(options.unit_m)) {
    throw UsageError("--unit-m: expected metres per file unit (e.g. 0.01 for centimetres), got " +
                     std::to_string(options.unit_m));
  }
  const auto positive = [](double value, const char* option, const char* example) {
    if (!(value > 0.0 && std::isfinite(value))) {
      throw UsageError(std::string(option) + ": expected a positive number (" + example + "), got " +
                       std::to_string(value));
    }
  };
  positive(options.contacts.height_above_ground_m, "--contact-height-m", "metres, e.g. 0.05");
  positive(options.contacts.speed_m_per_s, "--contact-speed-m-per-s", "metres per second, e.g. 0.5");
  motion::CaptureSettings settings;
  settings.unit_m = options.unit_m;
  settings.contacts = options.contacts;
  settings.mapping = parse_mapping(options.mapping);
  const auto bvh = motion::read_bvh(options.input);
  if (!bvh) throw InputError(bvh.errors());
  auto extracted = motion::extract_sagittal(*bvh, settings);
  if (!extracted) {
    Diagnostics errors = extracted.errors();
    for (Diagnostic& d : errors) {
      if (d.file.empty()) d.file = options.input;
    }
    throw InputError(errors);
  }
  const motion::Clip& clip = extracted->clip;
  const motion::GaitEvents events = motion::events_from_contacts(clip);
  const motion::WalkReport report = motion::make_walk_report(clip, nullptr);
  const std::filesystem::path dir = options.out_dir;
  check(motion::write_motion_csv(dir / "motion.csv", clip));
  check(motion::write_curves_csv(dir / "curves.csv", motion::leg_curves(clip, events)));
  check(motion::write_events_csv(dir / "events.csv", clip, events));
  check(motion::write_metrics_json(dir / "metrics.json", report));
  check(motion::write_body_json(dir / "body.json", clip.body));

  const motion::GaitMetrics& g = report.gait;
  std::cout << options.input << ": " << clip.frames.size() << " frames at " << figure(clip.fps, "%.3g")
            << " fps, unit " << figure(extracted->unit_m, "%.6g") << " m, leg length "
            << figure(clip.body.leg_length_m(), "%.3f") << " m\n"
            << "strides " << g.stride_count[motion::kLeft] << " left, " << g.stride_count[motion::kRight]
            << " right; stance " << figure(100.0 * g.stance_fraction[motion::kLeft], "%.1f") << " % / "
            << figure(100.0 * g.stance_fraction[motion::kRight], "%.1f") << " %; swing knee peak "
            << figure(g.swing_knee_peak_deg[motion::kLeft], "%.1f") << " / "
            << figure(g.swing_knee_peak_deg[motion::kRight], "%.1f") << " deg\n"
            << "median step " << figure(g.median_step_m, "%.3f") << " m; cadence "
            << figure(g.cadence_steps_per_min, "%.1f") << " steps/min; Winter GPS "
            << figure(report.winter.gait_profile_score_deg, "%.1f") << " deg\n"
            << "wrote motion.csv curves.csv events.csv metrics.json body.json to " << dir.string() << "\n";
}

}  // namespace

void add_analyze_commands(CLI::App& app) {
  auto options = std::make_shared<AnalyzeOptions>();
  CLI::App* analyze = app.add_subcommand(
      "analyze",
      "Extract a captured walk (BVH) onto the sagittal rig: motion.csv, curves.csv, events.csv, "
      "metrics.json, body.json");
  analyze->add_option("file", options->input, "The capture, a BVH file")->required();
  analyze->add_option("--out", options->out_dir, "Folder for the files (created if missing)")->required();
  analyze->add_option(
      "--unit-m", options->unit_m,
      "Metres per file unit (0.01 for cm, 0.056444 for CMU); guessed from the leg length if omitted");
  analyze->add_option("--map", options->mapping,
                      "ROLE=JOINT: the joint playing a role (hips, trunk, left_hip, left_knee, left_ankle, "
                      "left_ball, right_...), overriding the naming rules; repeatable");
  analyze->add_option("--contact-height-m", options->contacts.height_above_ground_m,
                      "A foot point is in contact within this height of its local ground (default 0.05)");
  analyze->add_option("--contact-speed-m-per-s", options->contacts.speed_m_per_s,
                      "... and moving slower than this horizontally (default 0.5)");
  analyze->callback([options] { run_analyze(*options); });
}

}  // namespace fuzzygait::cli
