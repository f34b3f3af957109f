// `fuzzygait fit-style --groups TABLE.csv [--from SET] --out DIR`: a controller set whose style controller
// (style.fll) follows people's walk at several speeds. The starting set's joint controllers and style.json
// are kept; the key poses and timing per speed group are found by walking the set (training/style_fit.hpp).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli_errors.hpp"
#include "commands.hpp"
#include "fuzzygait/gait/controller_set.hpp"
#include "fuzzygait/io/atomic_file.hpp"
#include "fuzzygait/motion/speed_groups.hpp"
#include "fuzzygait/training/group_walk.hpp"
#include "fuzzygait/training/set_files.hpp"
#include "fuzzygait/training/style_fit.hpp"
#include "fuzzygait/world/terrain_spec.hpp"
#include "progress.hpp"

namespace fuzzygait::cli {
namespace {

namespace fs = std::filesystem;

struct FitStyleArguments {
  std::string groups, from = "default", out;
  int rounds = 4, level_rounds = 3, steps = 14;
  std::vector<double> heights{1.55, 1.75, 1.95};
  std::vector<std::string> keys;
  bool hold_smoothness = false;
};

void write(const fs::path& path, const std::string& text) {
  if (const auto problem = io::write_file_atomically(path, text); !problem.empty()) throw UsageError(problem);
}

// One line per group and body: what the fitted set's walk shows beside the group's figures.
std::string report_of(const gait::ControllerSet& set, const training::StyleFit& fit, const FitStyleArguments& a) {
  const auto level = world::Terrain::build(world::parse_terrain_spec("flat").value()).value();
  std::ostringstream r;
  r << std::fixed << std::setprecision(1);
  r << "speed group (v/sqrt(gL)), body: stance % (group), swing knee peak (group), knee loading peak (group); "
       "knee, hip (offset removed), ankle: RMSE deg / r / % of the cycle inside 1 SD; pelvis excursion cm; the "
       "knee's fastest fold from toe off to its peak\n";
  for (std::size_t g = 0; g < fit.groups.size(); ++g) {
    const auto& group = fit.groups[g];
    for (double h : a.heights) {
      const auto w = training::walk_group(set, level, h, group, a.steps);
      const auto& c = w.curves;
      const auto joint = [&](const motion::GroupFit& f) {
        std::ostringstream j;
        j << std::fixed << std::setprecision(1) << f.rmse_deg << " / " << std::setprecision(3) << f.r << " / "
          << std::setprecision(0) << 100.0 * f.inside_sd;
        return j.str();
      };
      r << group.name << " (" << std::setprecision(3) << group.speed << "), " << std::setprecision(2) << h << std::setprecision(1) << " m: stance " << w.stance_percent << " ("
        << group.foot_off_percent << "), swing peak " << c.swing_knee_peak_deg << " (" << c.group_swing_knee_peak_deg
        << "), loading " << c.knee_loading_peak_deg << " (" << c.group_knee_loading_peak_deg << "); knee "
        << joint(c.knee) << ", hip " << joint(c.hip) << ", ankle " << joint(c.ankle) << "; excursion "
        << 100.0 * w.pelvis_excursion_m << "; fastest knee fold after toe off " << std::setprecision(0)
        << w.fastest_knee_fold_deg_per_s << " deg/s" << std::setprecision(1)
        << (training::physically_clean(w.checks) ? "" : "; BREAKS A PHYSICAL CHECK") << "\n";
    }
  }
  r << "fit loss per group (the search's score, bodies summed; 1000 for each walk that breaks a physical check):";
  for (std::size_t g = 0; g < fit.groups.size(); ++g) r << " " << fit.groups[g].name << " " << fit.losses[g];
  r << "\n";
  r << "style.fll, per group (" ;
  for (std::size_t g = 0; g < fit.groups.size(); ++g) r << (g ? ", " : "") << fit.groups[g].name;
  r << "):\n" << std::setprecision(4) << std::defaultfloat;
  for (const auto& name : fit.members) {
    const auto* member = gait::find_style_member(name);
    r << "  " << name << ":";
    for (std::size_t g = 0; g < fit.groups.size(); ++g)
      r << " " << (name == "step_length_leg_lengths" ? fit.groups[g].step_leg_lengths : fit.styles[g].*(member->member));
    r << "\n";
  }
  return r.str();
}

void run_fit_style(const FitStyleArguments& a) {
  std::error_code ec;
  if (!fs::is_regular_file(a.groups, ec)) throw UsageError("--groups " + a.groups + ": no such file");
  if (a.rounds < 1 || a.rounds > 20) throw UsageError("--rounds: expected 1 to 20, got " + std::to_string(a.rounds));
  if (a.level_rounds < 0 || a.level_rounds > 20)
    throw UsageError("--level-rounds: expected 0 to 20, got " + std::to_string(a.level_rounds));
  if (a.steps < 6 || a.steps > 100) throw UsageError("--steps: expected 6 to 100, got " + std::to_string(a.steps));
  if (a.heights.empty()) throw UsageError("--heights: expected at least one body height");
  for (double h : a.heights)
    if (!(std::isfinite(h) && h >= 0.5 && h <= 3.0))
      throw UsageError("--heights: expected body heights from 0.5 to 3 m, got " + std::to_string(h));
  auto files = training::read_set_files(a.from);
  if (!files) throw UsageError("--from " + to_string(files.errors()));
  auto engines = training::read_engines(*files);
  if (!engines) throw InputError(engines.errors());
  std::vector<std::string> style_keys;
  auto base = training::read_style(*files, &style_keys);
  if (!base) throw InputError(base.errors());
  auto start = gait::ControllerSet::is_builtin(a.from) ? gait::ControllerSet::load_builtin(a.from)
                                                       : gait::ControllerSet::load(a.from);
  if (!start) throw InputError(start.errors());
  auto groups = motion::read_speed_groups(a.groups);
  if (!groups) throw InputError(groups.errors());

  training::StyleFitOptions options;
  options.heights_m = a.heights;
  options.rounds = a.rounds;
  options.level_rounds = a.level_rounds;
  options.keys = a.keys;
  options.hold_smoothness = a.hold_smoothness;
  options.steps = a.steps;
  ProgressLine line("fitting the style by walking");
  const std::size_t total = static_cast<std::size_t>(a.rounds + options.level_rounds) * groups->size();
  auto fit = training::fit_style(*engines, *start, *groups, options, [&](int round, int, std::size_t g, double) {
    line.update(static_cast<std::size_t>(round - 1) * groups->size() + g + 1, total);
  });
  line.finish();
  if (!fit) throw UsageError(to_string(fit.errors()));

  const fs::path out(a.out);
  for (std::size_t k = 0; k < gait::kControllerCount; ++k)
    write(out / (std::string(gait::controller_info(static_cast<gait::ControllerId>(k)).file) + ".fll"), files->fll[k]);
  // style.json keeps the starting set's keys but those the style controller now sets (a key style.json names
  // would override it); the tempo and step length stay the defaults of a walk asked for no speed.
  std::erase_if(style_keys, [&](const std::string& key) {
    return key != "step_length_leg_lengths" &&
           std::find(fit->members.begin(), fit->members.end(), key) != fit->members.end();
  });
  write(out / "style.json", gait::write_style_json(*base, style_keys));
  write(out / "style.fll", fit->style_fll);
  if (files->frontal_fll) write(out / "frontal.fll", *files->frontal_fll);
  // The set must load as the walk loads it.
  auto fitted = gait::ControllerSet::load(out);
  if (!fitted) throw InputError(fitted.errors());
  const std::string report = report_of(*fitted, *fit, a);
  write(out / "report.txt", report);
  std::cout << report << "wrote " << out.string() << "\n";
}

}  // namespace

void add_fit_style_commands(CLI::App& app) {
  auto args = std::make_shared<FitStyleArguments>();
  auto* cmd = app.add_subcommand(
      "fit-style", "Fit a set's style controller (style.fll) to people's walk at several speeds, by walking it");
  cmd->add_option("--groups", args->groups,
                  "Speed groups: mean and SD curves per group, as ../shared/reference/schwartz2008_all_planes.csv")
      ->required();
  cmd->add_option("--from", args->from, "Starting set: default, light, heavy or a folder (default: default)");
  cmd->add_option("--rounds", args->rounds,
                  "Passes of the search over every group and key with the slope and stairs probes (default 4)");
  cmd->add_option("--level-rounds", args->level_rounds,
                  "Passes before those on level ground alone, quicker and closer to people (default 3)");
  cmd->add_option("--steps", args->steps, "Steps per walk (default 14)");
  cmd->add_option("--heights", args->heights, "Body heights every group is walked with (default 1.55 1.75 1.95)");
  cmd->add_option("--keys", args->keys,
                  "Only these style keys follow the speed (default: every key the fit moves), e.g. "
                  "--keys double_support_share knee_loading_deg");
  cmd->add_flag("--hold-smoothness", args->hold_smoothness,
               "Keep every walk as smooth as the starting set's (the knee's fold after toe off, the hip's jolts, "
               "the pace, the cadence) and the walk asked for no speed within Winter's limits");
  cmd->add_option("--out", args->out, "Folder for the set (FLL files, style.json, style.fll, report.txt)")->required();
  cmd->callback([args] { run_fit_style(*args); });
}

}  // namespace fuzzygait::cli
