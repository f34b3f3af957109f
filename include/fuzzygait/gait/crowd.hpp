#pragma once
// Many characters stepped together (DESIGN.md, gait): one call per frame advances every character by the
// frame time, each exactly as if it walked alone, so the motion is the same bit for bit whatever the crowd's
// size, order or number of threads.
//
// Layout, hot and cold apart: the stepped CharacterState of every character in one contiguous array; beside
// it, which Gait steps each one (a 32-bit index into the crowd's few Gaits: body, settings, terrain and
// controller set, shared); and the frame's output (joint angles, world positions, contacts) in three more
// arrays written after the step. A CharacterState itself is a plain struct, not split further: the step
// touches most of it.
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <span>
#include <thread>
#include <vector>

#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/gait/body3d.hpp"
#include "fuzzygait/gait/character.hpp"
#include "fuzzygait/motion/clip.hpp"
#include "fuzzygait/motion/motion3d_csv.hpp"

namespace fuzzygait::gait {

// Per character, in this order: trunk pitch, then left then right hip, knee, ankle and ball (degrees).
inline constexpr std::size_t kCrowdAngles = 9;
// Per character, in this order: the root (hip joint centre), then left then right hip, knee, ankle, heel,
// ball and toe; each as x then y, world metres.
inline constexpr std::size_t kCrowdPoints = 13;
// The 3D poses (CrowdDescription::body3d), per character: the skeleton's kSkeletonJoints local rotations
// (motion::skeleton_layout's order, as motion.bvh and motion.glb name them), each a unit quaternion x, y,
// z, w; the Hips' position x, y, z; and motion3d.csv's kBodyPoints3d points, each x, y, z, world metres.
inline constexpr std::size_t kCrowdRotations3d = motion::kSkeletonJoints;
inline constexpr std::size_t kCrowdPoints3d = motion::kBodyPoints3d;
// contacts(): bit 0 while the left foot supports the body, bit 1 the right.
inline constexpr std::uint8_t kLeftContact = 1, kRightContact = 2;

struct CrowdMember {
  std::uint32_t gait = 0;  // index into CrowdDescription::gaits
  StartPose start;
};

// What a crowd is made of. The gaits' terrains and controller sets must outlive the crowd.
struct CrowdDescription {
  std::vector<Gait> gaits;  // one per distinct walk; any number of members share one
  std::vector<CrowdMember> members;
  double frame_time_s = 1.0 / 60.0;
  bool poses = true;  // write the output arrays after every frame (off: the states only)
  // With poses, pose every character's 3D body too (body3d.hpp, from its gait's controller set's
  // frontal.fll and its terrain's cross slope), as `fuzzygait walk` writes motion3d.csv and motion.glb.
  bool body3d = false;
};

// A fixed set of std::thread workers that runs one job over `workers()` parts, the caller's thread doing
// part 0. Parts are fixed by index, so which thread ran what never changes a result.
class CrowdThreads {
 public:
  // `threads` in all, the caller's included (0: one per hardware thread).
  explicit CrowdThreads(unsigned threads = 0);
  ~CrowdThreads();
  CrowdThreads(const CrowdThreads&) = delete;
  CrowdThreads& operator=(const CrowdThreads&) = delete;

  unsigned workers() const { return workers_; }
  using Job = void (*)(void* context, unsigned part, unsigned parts) noexcept;
  // Runs job(context, part, workers()) for every part and returns when all are done. No allocation.
  void run(Job job, void* context) noexcept;

 private:
  void work(unsigned part);

  unsigned workers_ = 1;
  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  Job job_ = nullptr;
  void* context_ = nullptr;
  std::uint64_t generation_ = 0;
  unsigned running_ = 0;
  bool stopping_ = false;
};

class Crowd {
 public:
  // Checks the members' gait indices, their start x (check_start_x) and the frame time, starts every
  // character (Gait::start) and, when poses are on, writes frame 0's poses.
  static Result<Crowd> build(CrowdDescription description);

  // One frame: every character is stepped (Gait::step, its own gait's time_step_s) until its time reaches
  // the next frame's time, frame_index() * frame_time_s; then the poses are written. The first call with a
  // given number of threads allocates their scratch; every later one allocates nothing.
  void step_frame();
  void step_frame(CrowdThreads& threads);

  std::size_t size() const { return states_.size(); }
  std::uint64_t frame_index() const { return frame_; }
  double time_s() const { return static_cast<double>(frame_) * frame_time_; }
  double frame_time_s() const { return frame_time_; }

  std::span<const CharacterState> states() const { return states_; }
  std::span<const std::uint32_t> gait_indices() const { return gait_of_; }
  const Gait& gait_of(std::size_t character) const { return gaits_[gait_of_[character]]; }
  std::span<const Gait> gaits() const { return gaits_; }
  // size() * kCrowdAngles degrees; size() * kCrowdPoints * 2 metres (x, y); size() contact bits.
  std::span<const double> joint_angles_deg() const { return angles_; }
  std::span<const double> positions_m() const { return positions_; }
  std::span<const std::uint8_t> contacts() const { return contacts_; }
  // With body3d: size() * kCrowdRotations3d * 4 (x, y, z, w); size() * 3 metres; size() * kCrowdPoints3d * 3
  // metres. Empty without.
  std::span<const double> rotations_3d() const { return rotations3d_; }
  std::span<const double> roots_3d_m() const { return roots3d_; }
  std::span<const double> positions_3d_m() const { return positions3d_; }
  bool body3d() const { return !body3d_.empty(); }
  // With body3d: the skeleton the 3D rotations are of (the character's gait's body).
  const motion::AnimatedSkeleton& skeleton_3d(std::size_t character) const {
    return body3d_[gait_of_[character]].skeleton();
  }
  // One character's pose as motion.csv has it (made from its state now, poses on or off).
  motion::Frame frame(std::size_t character) const { return gait_of(character).frame(states_[character]); }

  // Bytes per character: the stepped state with its gait index, and the pose output.
  static constexpr std::size_t kStateBytes = sizeof(CharacterState) + sizeof(std::uint32_t);
  static constexpr std::size_t kPoseBytes = (kCrowdAngles + 2 * kCrowdPoints) * sizeof(double) + 1;
  // And with body3d: its state, and the 3D pose output.
  static constexpr std::size_t kState3dBytes = sizeof(Body3dState);
  static constexpr std::size_t kPose3dBytes = (4 * kCrowdRotations3d + 3 + 3 * kCrowdPoints3d) * sizeof(double);

 private:
  // Scratch of one thread: a workspace per controller set in use.
  struct Scratch {
    std::vector<ControllerSet::Workspace> workspaces;
  };
  Crowd() = default;
  Scratch make_scratch() const;
  void ensure_scratch(unsigned parts);
  void step_range(std::size_t begin, std::size_t end, Scratch& scratch) noexcept;
  void write_poses(std::size_t begin, std::size_t end) noexcept;
  void write_pose(std::size_t character, const StepPoints& stepped) noexcept;
  void write_pose_3d(std::size_t character, const StepPoints& stepped) noexcept;
  void write_sagittal(std::size_t character, const motion::Frame& frame) noexcept;
  void prefetch_character(std::size_t character) const noexcept;
  static void run_part(void* context, unsigned part, unsigned parts) noexcept;

  std::vector<Gait> gaits_;
  std::vector<std::uint32_t> workspace_of_gait_;  // which controller set (index into Scratch::workspaces)
  std::vector<const ControllerSet*> sets_;
  std::vector<CharacterState> states_;
  std::vector<std::uint32_t> gait_of_;
  std::vector<double> angles_;
  std::vector<double> positions_;
  std::vector<std::uint8_t> contacts_;
  std::vector<Body3d> body3d_;  // per gait, with body3d
  std::vector<Body3dState> states3d_;
  std::vector<double> rotations3d_, roots3d_, positions3d_;
  std::vector<Scratch> scratch_;
  double frame_time_ = 1.0 / 60.0;
  double target_time_ = 0.0;  // the frame being stepped toward
  std::uint64_t frame_ = 0;
  bool poses_ = true;
};

}  // namespace fuzzygait::gait
