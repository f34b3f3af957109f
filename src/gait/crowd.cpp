// Stepping many characters from one structure-of-arrays state.
#include "fuzzygait/gait/crowd.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace fuzzygait::gait {
namespace {

// Asks for the next character's state (and, when poses are written, its pose slots) while this one
// steps: one step touches its state all over, and across a crowd too large for the cache every state
// would otherwise arrive line by line as the step reaches it. A hint only: nothing it does changes a bit.
constexpr std::size_t kCacheLine = 64;
void prefetch(const void* begin, std::size_t bytes, bool for_writing) noexcept {
#if defined(__GNUC__)
  // Every line the bytes touch, from the one holding the first.
  const char* p = static_cast<const char*>(begin);
  const char* end = p + bytes;
  p -= reinterpret_cast<std::uintptr_t>(p) % kCacheLine;
  for (; p < end; p += kCacheLine) {
    if (for_writing) {
      __builtin_prefetch(p, 1);
    } else {
      __builtin_prefetch(p, 0);
    }
  }
#else
  (void)begin, (void)bytes, (void)for_writing;
#endif
}

}  // namespace

Result<Crowd> Crowd::build(CrowdDescription description) {
  Diagnostics problems;
  if (!(std::isfinite(description.frame_time_s) && description.frame_time_s > 0.0)) {
    problems.push_back({"", 0, 0,
                        "frame time: expected a positive number of seconds, got " +
                            std::to_string(description.frame_time_s)});
  }
  if (description.gaits.size() > UINT32_MAX)
    problems.push_back({"", 0, 0, "too many gaits (at most 2^32 - 1)"});
  for (std::size_t i = 0; i < description.members.size(); ++i) {
    if (description.members[i].gait >= description.gaits.size()) {
      problems.push_back({"", 0, 0,
                          "members[" + std::to_string(i) + "].gait: expected an index below " +
                              std::to_string(description.gaits.size()) + " (the number of gaits), got " +
                              std::to_string(description.members[i].gait)});
    } else if (auto wrong = check_start_x(description.members[i].start.x_m,
                                          description.gaits[description.members[i].gait].terrain());
               !wrong.empty()) {
      problems.push_back({"", 0, 0, "members[" + std::to_string(i) + "]." + wrong});
    }
  }
  if (description.body3d && !description.poses)
    problems.push_back({"", 0, 0, "body3d: the 3D poses are written with the poses; expected poses on"});
  if (!problems.empty()) return problems;

  Crowd crowd;
  crowd.gaits_ = std::move(description.gaits);
  crowd.frame_time_ = description.frame_time_s;
  crowd.poses_ = description.poses;
  // Gaits that share a controller set share its workspace, so a thread needs one per set, not per gait.
  for (const auto& gait : crowd.gaits_) {
    const auto* set = &gait.controllers();
    const auto found = std::find(crowd.sets_.begin(), crowd.sets_.end(), set);
    crowd.workspace_of_gait_.push_back(static_cast<std::uint32_t>(found - crowd.sets_.begin()));
    if (found == crowd.sets_.end()) crowd.sets_.push_back(set);
  }
  const std::size_t n = description.members.size();
  crowd.states_.reserve(n);
  crowd.gait_of_.reserve(n);
  for (const auto& member : description.members) {
    crowd.gait_of_.push_back(member.gait);
    crowd.states_.push_back(crowd.gaits_[member.gait].start(member.start));
  }
  if (description.body3d) {
    for (const auto& gait : crowd.gaits_)
      crowd.body3d_.emplace_back(gait.body(), gait.controllers().frontal(), body3d_settings_for(gait));
    crowd.states3d_.resize(n);
    crowd.rotations3d_.resize(n * kCrowdRotations3d * 4);
    crowd.roots3d_.resize(n * 3);
    crowd.positions3d_.resize(n * kCrowdPoints3d * 3);
  }
  if (crowd.poses_) {
    crowd.angles_.resize(n * kCrowdAngles);
    crowd.positions_.resize(n * kCrowdPoints * 2);
    crowd.contacts_.resize(n);
    crowd.write_poses(0, n);
  }
  return crowd;
}

Crowd::Scratch Crowd::make_scratch() const {
  Scratch scratch;
  scratch.workspaces.reserve(sets_.size());
  for (const auto* set : sets_) scratch.workspaces.push_back(set->make_workspace());
  return scratch;
}

void Crowd::ensure_scratch(unsigned parts) {
  while (scratch_.size() < parts) scratch_.push_back(make_scratch());
}

// The same loop a single character's walk runs (walk.cpp): step until the character's own clock reaches the
// frame's time. Each character's arithmetic depends on nothing but its state and its gait.
// The pose is written right after the character's steps, while its state is still in the cache: a second
// pass over every state (8 MB for 10,000) would read them all from memory again.
void Crowd::step_range(std::size_t begin, std::size_t end, Scratch& scratch) noexcept {
  const double until = target_time_;
  for (std::size_t i = begin; i < end; ++i) {
    if (i + 1 < end) prefetch_character(i + 1);
    const std::uint32_t g = gait_of_[i];
    const Gait& gait = gaits_[g];
    auto& workspace = scratch.workspaces[workspace_of_gait_[g]];
    CharacterState& state = states_[i];
    StepPoints points;  // none yet: a frame may take no step (a time step longer than the frame)
    while (state.time_s < until - kFrameTimeToleranceS) gait.step(state, workspace, points);  // as simulate_walk
    if (!body3d_.empty()) {
      write_pose_3d(i, points);
    } else if (poses_) {
      write_pose(i, points);
    }
  }
}

void Crowd::prefetch_character(std::size_t i) const noexcept {
  prefetch(&states_[i], sizeof(CharacterState), false);
  if (!poses_) return;
  prefetch(&angles_[i * kCrowdAngles], kCrowdAngles * sizeof(double), true);
  prefetch(&positions_[i * kCrowdPoints * 2], kCrowdPoints * 2 * sizeof(double), true);
  if (body3d_.empty()) return;
  prefetch(&states3d_[i], sizeof(Body3dState), true);
  prefetch(&rotations3d_[i * kCrowdRotations3d * 4], kCrowdRotations3d * 4 * sizeof(double), true);
  prefetch(&roots3d_[i * 3], 3 * sizeof(double), true);
  prefetch(&positions3d_[i * kCrowdPoints3d * 3], kCrowdPoints3d * 3 * sizeof(double), true);
}

void Crowd::write_poses(std::size_t begin, std::size_t end) noexcept {
  for (std::size_t i = begin; i < end; ++i) {
    if (body3d_.empty()) {
      write_pose(i, StepPoints{});
    } else {
      write_pose_3d(i, StepPoints{});
    }
  }
}

// With body3d: the frame as simulate_walk samples it (its time the frame's, k times the frame time), once
// for both outputs: the sagittal arrays take its values (Gait::frame's conversions of the same state, so
// the same bits as write_pose's), the 3D body poses it.
void Crowd::write_pose_3d(std::size_t i, const StepPoints& stepped) noexcept {
  motion::Frame frame = gaits_[gait_of_[i]].frame(states_[i], stepped);
  frame.time_s = time_s();
  write_sagittal(i, frame);
  motion::SkeletonPose pose;
  const Body3d& body = body3d_[gait_of_[i]];
  body.pose(states3d_[i], frame, pose);
  double* q = &rotations3d_[i * kCrowdRotations3d * 4];
  for (const motion::Quat& r : pose.local) {
    *q++ = r.x;
    *q++ = r.y;
    *q++ = r.z;
    *q++ = r.w;
  }
  double* root = &roots3d_[i * 3];
  root[0] = pose.root_m.x;
  root[1] = pose.root_m.y;
  root[2] = pose.root_m.z;
  motion::SkeletonWorld world;
  motion::skeleton_world(body.skeleton(), pose, world);
  double* p = &positions3d_[i * kCrowdPoints3d * 3];
  for (const motion::Vec3& v : motion::body_points_3d(body.skeleton(), world)) {
    *p++ = v.x;
    *p++ = v.y;
    *p++ = v.z;
  }
}

void Crowd::write_sagittal(std::size_t i, const motion::Frame& frame) noexcept {
  double* angles = &angles_[i * kCrowdAngles];
  double* points = &positions_[i * kCrowdPoints * 2];
  *angles++ = frame.trunk_pitch_deg;
  *points++ = frame.root.x;
  *points++ = frame.root.y;
  std::uint8_t contact = 0;
  for (std::size_t side = 0; side < 2; ++side) {
    const motion::LegFrame& leg = frame.legs[side];
    for (double a : {leg.hip_deg, leg.knee_deg, leg.ankle_deg, leg.ball_deg}) *angles++ = a;
    for (Vec2 q : {leg.hip, leg.knee, leg.ankle, leg.heel, leg.ball, leg.toe}) {
      *points++ = q.x;
      *points++ = q.y;
    }
    if (leg.contact) contact = static_cast<std::uint8_t>(contact | (side == 0 ? kLeftContact : kRightContact));
  }
  contacts_[i] = contact;
}

// `stepped`: what the character's last step left for its pose. The values of Gait::frame (the same
// conversions of the same state), written straight into the arrays: a Frame between them costs its
// zeroing and a copy for every character.
void Crowd::write_pose(std::size_t i, const StepPoints& stepped) noexcept {
  const CharacterState& s = states_[i];
  const auto legs = gait_of(i).leg_points(s, stepped);
  double* angles = &angles_[i * kCrowdAngles];
  double* points = &positions_[i * kCrowdPoints * 2];
  *angles++ = radians_to_degrees(s.trunk_pitch);
  *points++ = s.hip.x;
  *points++ = s.hip.y;
  std::uint8_t contact = 0;
  for (std::size_t side = 0; side < 2; ++side) {
    const auto& leg = s.legs[side];
    for (double a : {leg.angles.hip, leg.angles.knee, leg.angles.ankle, leg.angles.ball}) {
      *angles++ = radians_to_degrees(a);
    }
    const auto& p = legs[side];
    for (Vec2 q : {p.hip, p.knee, p.ankle, p.heel, p.ball, p.toe}) {
      *points++ = q.x;
      *points++ = q.y;
    }
    if (leg.phase != LegPhase::kSwing)
      contact = static_cast<std::uint8_t>(contact | (side == 0 ? kLeftContact : kRightContact));
  }
  contacts_[i] = contact;
}

void Crowd::step_frame() {
  ensure_scratch(1);
  ++frame_;
  target_time_ = time_s();
  step_range(0, size(), scratch_[0]);
}

void Crowd::run_part(void* context, unsigned part, unsigned parts) noexcept {
  auto& crowd = *static_cast<Crowd*>(context);
  const std::size_t n = crowd.size();
  const std::size_t begin = n * part / parts, end = n * (part + 1) / parts;
  crowd.step_range(begin, end, crowd.scratch_[part]);
}

void Crowd::step_frame(CrowdThreads& threads) {
  ensure_scratch(threads.workers());
  ++frame_;
  target_time_ = time_s();
  threads.run(&Crowd::run_part, this);
}

}  // namespace fuzzygait::gait
