// Walk settings from C, poses to C, and single characters.
#include <cmath>
#include <string>

#include "fuzzygait/body/anthropometry.hpp"
#include "handles.hpp"

namespace fuzzygait::capi {
namespace {

constexpr double kMinTimeStepS = 1.0 / 10000.0;  // below this a frame would take too many steps
constexpr double kMaxTimeStepS = 1.0 / 30.0;  // above this a swing is a handful of steps: no contact is exact
constexpr double kMaxAdvanceS = 60.0;

void optional_positive(double value, const char* name, Diagnostics& problems) {
  if (!(std::isfinite(value) && value >= 0.0)) {
    problems.push_back({"", 0, 0,
                        std::string(name) + ": expected 0 (the style's) or a positive number, got " +
                            std::to_string(value)});
  }
}

}  // namespace

Result<gait::WalkSettings> walk_settings(const fg_walk_settings& in) {
  Diagnostics problems;
  gait::WalkSettings out;
  const bool measured = in.thigh_m != 0.0 || in.shank_m != 0.0 || in.foot_m != 0.0;
  auto body = measured ? body::build_segments_from_lengths(in.thigh_m, in.shank_m, in.foot_m)
                       : body::build_segments_from_height(in.body_height_m);
  if (body) {
    out.body = body.value();
  } else {
    problems.insert(problems.end(), body.errors().begin(), body.errors().end());
  }
  optional_positive(in.step_length_m, "step_length_m", problems);
  optional_positive(in.tempo_steps_per_min, "tempo_steps_per_min", problems);
  if (in.speed_m_per_s != 0.0 && !(in.speed_m_per_s >= 0.1 && in.speed_m_per_s <= 3.0))
    problems.push_back({"", 0, 0, "speed_m_per_s: expected 0 (from step and tempo) or 0.1 to 3 m/s, got " +
                                      std::to_string(in.speed_m_per_s)});
  if (in.speed_m_per_s != 0.0 && in.step_length_m != 0.0 && in.tempo_steps_per_min != 0.0)
    problems.push_back({"", 0, 0, "speed_m_per_s, step_length_m, tempo_steps_per_min: give at most two"});
  optional_positive(in.knee_lift, "knee_lift", problems);
  optional_positive(in.toe_clearance_m, "toe_clearance_m", problems);
  if (!(in.time_step_s >= kMinTimeStepS && in.time_step_s <= kMaxTimeStepS)) {
    problems.push_back(
        {"", 0, 0, "time_step_s: expected 1/10000 to 1/30 s, got " + std::to_string(in.time_step_s)});
  }
  if (!problems.empty()) return problems;
  out.step_length_m = in.step_length_m;
  out.tempo_steps_per_min = in.tempo_steps_per_min;
  out.speed_m_per_s = in.speed_m_per_s;
  out.knee_lift = in.knee_lift;
  out.toe_clearance_m = in.toe_clearance_m;
  out.time_step_s = in.time_step_s;
  return out;
}

gait::StartPose start_pose(const fg_walk_settings& settings) {
  return {settings.random_start != 0, settings.random_seed, settings.start_x_m};
}

void check_start(const fg_walk_settings& settings, const world::Terrain& terrain, Diagnostics& problems) {
  const auto wrong = gait::check_start_x(settings.start_x_m, terrain);
  if (!wrong.empty()) problems.push_back({"", 0, 0, "start_x_m: " + wrong.substr(wrong.find(':') + 2)});
}

void fill_pose(const motion::Frame& frame, std::uint32_t heel_strikes, fg_pose& out) {
  out.time_s = frame.time_s;
  out.root = {frame.root.x, frame.root.y};
  out.trunk_pitch_deg = frame.trunk_pitch_deg;
  auto leg = [](const motion::LegFrame& f, fg_leg_pose& p) {
    p.hip_deg = f.hip_deg;
    p.knee_deg = f.knee_deg;
    p.ankle_deg = f.ankle_deg;
    p.ball_deg = f.ball_deg;
    p.hip = {f.hip.x, f.hip.y};
    p.knee = {f.knee.x, f.knee.y};
    p.ankle = {f.ankle.x, f.ankle.y};
    p.heel = {f.heel.x, f.heel.y};
    p.ball = {f.ball.x, f.ball.y};
    p.toe = {f.toe.x, f.toe.y};
    p.contact = f.contact ? 1 : 0;
  };
  leg(frame.legs[motion::kLeft], out.left);
  leg(frame.legs[motion::kRight], out.right);
  out.heel_strikes = heel_strikes;
}

// The character's 3D body at its clock's frame (the time it was asked to reach), as a crowd poses it.
void pose_3d(fg_character& c) noexcept {
  motion::Frame frame = c.gait.frame(c.state);
  frame.time_s = c.until_s;
  c.body3d.pose(c.state3d, frame, c.pose3d);
}

}  // namespace fuzzygait::capi

extern "C" {

fg_walk_settings fg_default_walk_settings(void) {
  fg_walk_settings s{};
  s.body_height_m = 1.75;
  s.time_step_s = fuzzygait::gait::WalkSettings{}.time_step_s;
  return s;
}

fg_character* fg_character_create(const fg_controller_set* set, const fg_terrain* terrain,
                                  const fg_walk_settings* settings, fg_error* error) {
  using namespace fuzzygait;
  capi::clear_error(error);
  try {
    if (!set || !terrain || !settings) {
      capi::set_error(error, FG_INVALID_ARGUMENT,
                      "fg_character_create: set, terrain and settings must not be NULL");
      return nullptr;
    }
    auto walk = capi::walk_settings(*settings);
    Diagnostics problems = walk ? Diagnostics{} : walk.errors();
    capi::check_start(*settings, *terrain->terrain, problems);
    if (!problems.empty()) {
      capi::set_error(error, FG_INVALID_ARGUMENT, problems);
      return nullptr;
    }
    auto gait = gait::Gait::build(*walk, *terrain->terrain, *set->set);
    if (!gait) {
      capi::set_error(error, FG_INVALID_ARGUMENT, gait.errors());
      return nullptr;
    }
    auto workspace = set->set->make_workspace();
    auto state = gait->start(capi::start_pose(*settings));
    gait::Body3d body3d(gait->body(), set->set->frontal(), gait::body3d_settings_for(*gait));
    auto* character = new fg_character{set->set, terrain->terrain, std::move(gait).value(), std::move(workspace),
                                       state, 0.0, std::move(body3d), {}, {}};
    capi::pose_3d(*character);
    return character;
  } catch (...) {
    capi::set_error_from_exception(error);
    return nullptr;
  }
}

fg_status fg_character_advance(fg_character* character, double seconds) {
  if (!character || !(seconds > 0.0 && seconds <= fuzzygait::capi::kMaxAdvanceS)) return FG_INVALID_ARGUMENT;
  character->until_s += seconds;
  while (character->state.time_s < character->until_s - fuzzygait::gait::kFrameTimeToleranceS)  // as Crowd
    character->gait.step(character->state, character->workspace);
  fuzzygait::capi::pose_3d(*character);
  return FG_OK;
}

fg_status fg_character_pose(const fg_character* character, fg_pose* out_pose) {
  if (!character || !out_pose) return FG_INVALID_ARGUMENT;
  fuzzygait::capi::fill_pose(character->gait.frame(character->state), character->state.steps, *out_pose);
  return FG_OK;
}

void fg_character_destroy(fg_character* character) {
  delete character;
}

}  // extern "C"
