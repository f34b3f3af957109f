// Crowds through the C API: members with equal walks share one Gait.
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <tuple>

#include "handles.hpp"

namespace {

using namespace fuzzygait;

constexpr unsigned kMaxThreads = 256;
constexpr double kMaxFrameTimeS = 1.0;

// Members walk the same Gait when their set, terrain and every walk setting but the start are equal.
using GaitKey = std::tuple<const void*, const void*, std::array<double, 10>>;

// Only for settings walk_settings() accepted (all finite), so the map's ordering is a strict weak one.
GaitKey key_of(const fg_crowd_member& m) {
  const auto& w = m.walk;
  const bool measured = w.thigh_m != 0.0 || w.shank_m != 0.0 || w.foot_m != 0.0;
  return {m.set,
          m.terrain,
          {measured ? 0.0 : w.body_height_m, w.thigh_m, w.shank_m, w.foot_m, w.step_length_m,
           w.tempo_steps_per_min, w.knee_lift, w.toe_clearance_m, w.time_step_s, w.speed_m_per_s}};
}

void add_problems(Diagnostics& all, const Diagnostics& found, std::size_t member) {
  for (auto d : found) {
    d.message = "members[" + std::to_string(member) + "]: " + d.message;
    all.push_back(std::move(d));
  }
}

// The crowd's Gaits and members from the C description; every bad member reported.
Result<gait::CrowdDescription> describe(fg_crowd& out, const fg_crowd_member* members, std::size_t count) {
  Diagnostics problems;
  gait::CrowdDescription d;
  std::map<GaitKey, std::uint32_t> gait_of_key;
  d.members.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const auto& m = members[i];
    if (!m.set || !m.terrain) {
      problems.push_back({"", 0, 0, "members[" + std::to_string(i) + "]: set and terrain must not be NULL"});
      continue;
    }
    auto walk = capi::walk_settings(m.walk);
    Diagnostics wrong = walk ? Diagnostics{} : walk.errors();
    capi::check_start(m.walk, *m.terrain->terrain, wrong);
    if (!wrong.empty()) {
      add_problems(problems, wrong, i);
      continue;
    }
    const auto key = key_of(m);
    auto found = gait_of_key.find(key);
    if (found == gait_of_key.end()) {
      auto gait = gait::Gait::build(*walk, *m.terrain->terrain, *m.set->set);
      if (!gait) {
        add_problems(problems, gait.errors(), i);
        continue;
      }
      found = gait_of_key.emplace(key, static_cast<std::uint32_t>(d.gaits.size())).first;
      d.gaits.push_back(std::move(gait).value());
      out.sets.push_back(m.set->set);
      out.terrains.push_back(m.terrain->terrain);
    }
    d.members.push_back({found->second, capi::start_pose(m.walk)});
  }
  if (!problems.empty()) return problems;
  return d;
}

}  // namespace

extern "C" {

fg_crowd_member fg_default_crowd_member(void) {
  fg_crowd_member m{};
  m.walk = fg_default_walk_settings();
  return m;
}

fg_crowd_settings fg_default_crowd_settings(void) {
  fg_crowd_settings s{};
  s.frame_time_s = 1.0 / 60.0;
  s.threads = 1;
  s.write_poses = 1;
  s.write_poses_3d = 0;
  return s;
}

fg_crowd* fg_crowd_create(const fg_crowd_settings* settings, const fg_crowd_member* members, size_t count,
                          fg_error* error) {
  capi::clear_error(error);
  try {
    if (!settings || (!members && count > 0)) {
      capi::set_error(error, FG_INVALID_ARGUMENT, "fg_crowd_create: settings and members must not be NULL");
      return nullptr;
    }
    Diagnostics problems;
    if (!(settings->frame_time_s > 0.0 && settings->frame_time_s <= kMaxFrameTimeS)) {
      problems.push_back({"", 0, 0,
                          "frame_time_s: expected more than 0 and at most 1 s, got " +
                              std::to_string(settings->frame_time_s)});
    }
    if (settings->threads > kMaxThreads) {
      problems.push_back(
          {"", 0, 0,
           "threads: expected 0 (all hardware threads) to 256, got " + std::to_string(settings->threads)});
    }
    if (settings->write_poses_3d != 0 && settings->write_poses == 0)
      problems.push_back({"", 0, 0, "write_poses_3d: the 3D poses are written with the poses; expected write_poses 1"});
    auto out = std::make_unique<fg_crowd>();
    auto description = describe(*out, members, count);
    if (!description)
      problems.insert(problems.end(), description.errors().begin(), description.errors().end());
    if (!problems.empty()) {
      capi::set_error(error, FG_INVALID_ARGUMENT, problems);
      return nullptr;
    }
    description->frame_time_s = settings->frame_time_s;
    description->poses = settings->write_poses != 0;
    description->body3d = settings->write_poses_3d != 0;
    auto crowd = gait::Crowd::build(std::move(description).value());
    if (!crowd) {
      capi::set_error(error, FG_INVALID_ARGUMENT, crowd.errors());
      return nullptr;
    }
    out->crowd.emplace(std::move(crowd).value());
    if (settings->threads != 1) out->threads = std::make_unique<gait::CrowdThreads>(settings->threads);
    return out.release();
  } catch (...) {
    capi::set_error_from_exception(error);
    return nullptr;
  }
}

fg_status fg_crowd_step(fg_crowd* crowd) {
  if (!crowd) return FG_INVALID_ARGUMENT;
  try {
    if (crowd->threads) {
      crowd->crowd->step_frame(*crowd->threads);
    } else {
      crowd->crowd->step_frame();
    }
  } catch (...) {
    return FG_OUT_OF_MEMORY;  // only the first frame allocates (the threads' scratch)
  }
  return FG_OK;
}

size_t fg_crowd_size(const fg_crowd* crowd) {
  return crowd ? crowd->crowd->size() : 0;
}

double fg_crowd_time_s(const fg_crowd* crowd) {
  return crowd ? crowd->crowd->time_s() : 0.0;
}

fg_status fg_crowd_pose(const fg_crowd* crowd, size_t character, fg_pose* out_pose) {
  if (!crowd || !out_pose || character >= crowd->crowd->size()) return FG_INVALID_ARGUMENT;
  capi::fill_pose(crowd->crowd->frame(character), crowd->crowd->states()[character].steps, *out_pose);
  return FG_OK;
}

const double* fg_crowd_joint_angles_deg(const fg_crowd* crowd) {
  return crowd && !crowd->crowd->joint_angles_deg().empty() ? crowd->crowd->joint_angles_deg().data()
                                                            : nullptr;
}

const double* fg_crowd_positions_m(const fg_crowd* crowd) {
  return crowd && !crowd->crowd->positions_m().empty() ? crowd->crowd->positions_m().data() : nullptr;
}

const uint8_t* fg_crowd_contacts(const fg_crowd* crowd) {
  return crowd && !crowd->crowd->contacts().empty() ? crowd->crowd->contacts().data() : nullptr;
}

void fg_crowd_destroy(fg_crowd* crowd) {
  delete crowd;
}

}  // extern "C"
