#pragma once
// One walking character: its state (a small plain struct, < 1 KiB) and the immutable Gait that steps it.
//
// Who decides what (DESIGN.md, gait): the controllers decide how fast each joint moves toward where it is
// going; geometry decides contacts. The supporting foot rolls over heel, then flat, then ball, each pivot
// fixed in the world while it bears the weight, and the pelvis is placed from it up the stance leg. The
// trailing leg in double support is solved from the pelvis to its planted ball. The swinging leg hangs from
// the hip, its angles integrated from controller speeds at a fixed step, clamped to the joint limits, and
// it lands when its lowest foot point reaches the surface. Events fall inside the fixed step, not at its
// end: a stage begins at the step's start, toe off and the landing split the step and integrate its rest,
// so a coarse step (1/60 s) times the walk as a fine one does.
#include <array>
#include <cstdint>
#include <string>

#include "fuzzygait/body/joint_limits.hpp"
#include "fuzzygait/body/kinematics.hpp"
#include "fuzzygait/diagnostics.hpp"
#include "fuzzygait/gait/contact_pose.hpp"
#include "fuzzygait/gait/controller_set.hpp"
#include "fuzzygait/gait/footstep_planner.hpp"
#include "fuzzygait/motion/clip.hpp"
#include "fuzzygait/world/terrain.hpp"

namespace fuzzygait::gait {

// The swing aims its landing this far below the surface, so the foot meets it on the way down.
inline constexpr double kLandingAimM = 0.0005;
// Ground this much higher or lower than a footstep is another level (a stair edge), not the footstep.
inline constexpr double kStepEdgeM = 0.04;
// A forefoot landing down onto a short tread points its toes this much further down than the pitch at
// which its heel would touch the riser behind (Gait::resting_pitch).
inline constexpr double kHeelClearRad = 0.05;
// A frame at time t is due once a character's clock is this near t: the clock sums internal steps (and the
// shares of a step an event splits it into), so it reaches k / fps a rounding short; without the margin
// that frame waits for the next step and two frames show one state (at a step as long as the frame).
// simulate_walk and Crowd both use it, so a crowd member stays bit for bit the single character.
inline constexpr double kFrameTimeToleranceS = 1e-9;

// What an animator sets for one walk. Zero means "the controller set's style default".
struct WalkSettings {
  body::SegmentLengths body;
  double step_length_m = 0.0;
  double tempo_steps_per_min = 0.0;
  // The walking speed asked for: the set's style controller chooses the step length people take at it for
  // this leg length (Schwartz 2008), the tempo follows (v = step x cadence). With a step length or a tempo
  // given as well, the other follows from the speed; all three at once is an error.
  double speed_m_per_s = 0.0;
  double knee_lift = 0.0;        // scales the swing knee's peak flexion (1 = the style's)
  double toe_clearance_m = 0.0;  // lowest foot point above the ground in mid swing
  double time_step_s = 1.0 / 480.0;  // internal fixed step, independent of the output frame rate
  body::JointLimitsDeg limits;
};

enum class LegPhase : std::uint8_t { kStance, kPreSwing, kSwing };
enum class Pivot : std::uint8_t { kHeel, kBall };

// One degree of freedom on its way from one key value to the next under one controller.
struct Move {
  double from = 0.0, to = 0.0;  // radians
  double rate = 0.0;            // rad/s at normalized speed 1
  double split = 0.0;           // delta metric: the angle where delta is 0 (trunk aligned); NaN: linear
  double key_time = 0.0;        // step time by which it should arrive
  ControllerId controller = ControllerId::kHipSwing;
  std::uint8_t stage = 0;
  // Named padding, zeroed, so a state's bytes are all defined: two runs of the same walk compare equal
  // byte for byte (Character.SameInputsSameBits), whatever copies and assignments left in the gaps.
  std::uint8_t padding_[6]{};
};

// The progress metric a move's controller reads at `value` (the FLL file's one input): delta for the swing
// hip's controller (-1 start, 0 where the split lies between the ends, +1 arrival), else alpha (1 start,
// 0 arrival). The normalized speed is then ControllerSet::speed(m.controller, metric) and the velocity
// speed * m.rate toward m.to: the same functions the walk steps with, for fitting controllers to captures.
double move_metric(const Move& m, double value) noexcept;

struct LegState {
  body::LegAngles angles;       // radians
  double sole_pitch = 0.0;      // world pitch of the sole, radians (toes up +)
  Vec2 pivot;                   // stance / pre-swing: the point bearing weight, fixed in the world
  LegPhase phase = LegPhase::kSwing;
  Pivot pivot_kind = Pivot::kHeel;
  std::uint8_t padding_[6]{};  // named and zeroed, as Move's
};

enum StanceDof : std::uint8_t { kSolePitch = 0, kStanceAnkle = 1, kStanceKnee = 2 };
// The swing foot travels a path from where it left the ground to its footstep: progress along it (the hip
// controller), a lift above the straight line (knee lift up, knee reach down), the ankle and the toes.
enum SwingDof : std::uint8_t { kSwingProgress = 0, kSwingLift = 1, kSwingAnkle = 2, kSwingBall = 3 };

struct CharacterState {
  double time_s = 0.0;
  double step_time_s = 0.0;    // since the last heel strike (the step's start)
  double toe_off_time_s = 0.0; // step time of this step's toe off
  double trunk_pitch = 0.0;    // radians, forward +
  double trunk_target = 0.0;
  Vec2 hip;                    // hip joint centre
  std::array<LegState, 2> legs;
  std::uint8_t lead = 0;       // the supporting leg (the last to strike)
  std::uint8_t stance_stage = 0;  // 0 loading response, 1 mid stance, 2 terminal stance
  std::uint8_t landed = 0;     // set on the step that resolves a heel strike
  std::uint8_t stalled = 0;    // the swing foot never found the ground (a landing was forced)
  std::uint32_t steps = 0;     // heel strikes so far
  Footstep target;             // the swinging foot's footstep
  ContactPose plan;            // the pose at its landing
  std::array<double, 4> stance_keys{};  // ankle, knee at the end of loading; ankle, knee at heel rise
  // The pelvis's pace over this stance: hip x from where the stance began to where the landing needs it, a
  // move under the stance ankle's controller (its timing; the stance ankle then realizes it, paced_ankle);
  // on at the mean speed once the step runs past its time.
  Move pace;
  double pace_x = 0.0, pace_speed = 0.0;
  std::array<Move, 3> stance;  // StanceDof
  std::array<Move, 4> swing;   // SwingDof
  std::array<double, 3> swing_value{};  // progress (0..1), lift (m), ankle (rad)
  Vec2 swing_from, swing_to;   // the swing ankle's path ends, world
  double swing_lift_peak = 0.0;  // m: the lift that keeps toe_clearance over the ground on the way
  double swing_drop_at = -1.0;   // stepping down to ground well below: the progress where the foot starts
                                 // down, past the last edge (negative: a straight path)
  double swing_edge_y = 0.0;     // with it: the ankle's height as it passes over that edge
  Move trail_rise;             // pre-swing: the trailing heel rises toward toe off
  Move trail_knee;             // pre-swing: the trailing knee flexes toward toe off (style toe_off_knee)
  double trail_knee_aim = 0.0; // its value now: the heel rises until the leg reaches with this knee
  // The pelvis's vertical velocity carried through the stance's events (pelvis_height.cpp): the hip's
  // vertical speed over the last step, m/s; the extra stance knee flexion this step, rad; the offset of the
  // hip's height from where the stance leg's moves put it, (c0 + c1 u) (1 - u / window)^2 for u = step time
  // - jolt_from in [0, window] (c1 NaN: measured on the next step).
  double hip_vy = 0.0, knee_bump = 0.0;
  double jolt_c0 = 0.0, jolt_c1 = 0.0, jolt_from = 0.0, jolt_window = 0.0;
};
static_assert(sizeof(CharacterState) < 1024, "a character's state stays a small plain struct");

// How a walk starts: standing on both feet, or random joint angles within the limits; and where along the
// terrain. The feet stand just behind x_m (their front 2 cm short of it, as they stand behind x = 0 by
// default), the supporting foot, as it lies and once rolled flat, moved back to end 2 cm short (less on a
// tread barely longer than the foot) of a riser, a stair's edge or a change of slope it would cross; and
// on the ground there: a standing foot flat along the surface (the shank stays vertical, the ankle turns),
// a random one with its lowest point on the ground and no point of either foot below it.
struct StartPose {
  bool random = false;
  std::uint64_t seed = 0;
  double x_m = 0.0;  // from 0 to start_x_limit_m(terrain); checked by Crowd::build and the C API
};

// The farthest start the terrain allows: the end of its last segment, or for level ground without
// segments kLevelStartLimitM (far enough for any crowd, near enough that the step keeps its precision).
inline constexpr double kLevelStartLimitM = 10000.0;
double start_x_limit_m(const world::Terrain& terrain) noexcept;
// Empty when x is a start the terrain allows, else what is wrong with it ("start x: expected ...").
std::string check_start_x(double x_m, const world::Terrain& terrain);

// What a step computed of the pose it leaves, for frame() right after it (Crowd writes every pose so): the
// swing leg's points where the step last placed it, which are the leg_points frame() computes from the
// state, bit for bit. Only for the state that step left: another step, or none, makes it stale.
struct StepPoints {
  body::LegPoints swing;
  bool swing_placed = false;  // false: the step ended otherwise (a landing, double support)
};

class Gait {
 public:
  // The terrain and controller set must outlive the Gait; both are shared, never copied.
  static Result<Gait> build(const WalkSettings& settings, const world::Terrain& terrain,
                            const ControllerSet& controllers);

  CharacterState start(const StartPose& pose) const;
  // One internal step of time_step_s: all controllers, kinematics and contacts. No allocation.
  void step(CharacterState& state, ControllerSet::Workspace& workspace) const noexcept;
  // The same step, leaving in `points` what frame(state, points) may reuse (no allocation).
  void step(CharacterState& state, ControllerSet::Workspace& workspace, StepPoints& points) const noexcept;
  // The pose as motion.csv describes it (degrees, world positions, contacts).
  motion::Frame frame(const CharacterState& state) const noexcept;
  // The same pose, with the points the step that left `state` already computed (StepPoints).
  motion::Frame frame(const CharacterState& state, const StepPoints& points) const noexcept;
  // Both legs' points (left, right) of that pose, as frame() gives them.
  std::array<body::LegPoints, 2> leg_points(const CharacterState& state, const StepPoints& points) const noexcept;

  const body::SegmentLengths& body() const { return body_; }
  double step_period_s() const { return step_period_; }
  // v / sqrt(g L) of the step length and tempo: the speed the style's key poses were chosen for.
  double dimensionless_speed() const { return speed_; }
  const Style& style() const { return style_; }
  double time_step_s() const { return dt_; }
  double step_length_m() const { return step_length_; }
  const world::Terrain& terrain() const { return *terrain_; }
  const ControllerSet& controllers() const { return *controllers_; }

 private:
  // The swing foot as last placed within one step: its points and the ground under its heel, ball and
  // toe. The clearance reflex, the ground check and the landing test of one step all read the same
  // placement, so it is computed once per placement (in the step's local context, not in the state).
  // The ground over a short span of x from two lookups: where one piece of ground holds the whole span
  // (Terrain::feature_index_at never decreases with x), every height in it is that piece's line's.
  struct GroundSpan {
    const world::Feature* piece = nullptr;  // null: the span crosses pieces, and each x is looked up
    double lo = 0.0, hi = 0.0;
  };
  struct SwingFoot {
    body::LegPoints points;
    std::array<double, 3> ground{};  // terrain height under heel, ball, toe
    GroundSpan around;               // heel, ball, toe and ankle, give or take kSwingLookM
  };

  Gait() = default;
  // character.cpp: the step's events. `swung` (when given) receives the swing foot as placed, when the
  // step swings the swing leg; `points` (when given) its points, or that it did not swing.
  void step(CharacterState& s, ControllerSet::Workspace& ws, StepPoints* points) const noexcept;
  void integrate(CharacterState& s, ControllerSet::Workspace& ws, double dt, SwingFoot* swung = nullptr,
                 StepPoints* points = nullptr) const noexcept;
  void land(CharacterState& s) const noexcept;
  bool near_footstep(const CharacterState& s, const SwingFoot& foot) const noexcept;
  void toe_off(CharacterState& s) const noexcept;
  void advance(CharacterState& s, ControllerSet::Workspace& ws, double dt, StepPoints* points) const noexcept;
  void advance_double_support(CharacterState& s, ControllerSet::Workspace& ws, double dt,
                              StepPoints* points) const noexcept;
  double trail_overreach(const CharacterState& s) const noexcept;
  void plan_step(CharacterState& s) const noexcept;
  // step_down.cpp
  void plan_shorter_step_down(CharacterState& s, const ContactPoseRequest& request, double heel_x, Vec2 ball) const noexcept;
  // stance.cpp
  void begin_stance_stage(CharacterState& s, int stage, double now) const noexcept;
  // Returns the stance ankle's point after the step (stance_ankle), for place_pelvis.
  Vec2 advance_stance(CharacterState& s, ControllerSet::Workspace& ws, double dt) const noexcept;
  Vec2 stance_ankle(const LegState& leg) const noexcept;
  void place_pelvis(CharacterState& s) const noexcept;
  void place_pelvis(CharacterState& s, Vec2 ankle) const noexcept;
  void solve_trail(CharacterState& s) const noexcept;
  double trail_reach_sq(const CharacterState& s) const noexcept;
  double trail_aim_holding(double knee) const noexcept;
  double resting_pitch(Vec2 ball, double surface) const noexcept;
  double resting_pitch_on(std::size_t feature, Vec2 ball, double surface) const noexcept;
  double ankle_for_hip_x(Vec2 ankle, double surface, double knee, double hip_x, double trunk) const noexcept;
  double paced_ankle(const CharacterState& s, Vec2 ankle) const noexcept;
  double moves_dt(const CharacterState& s, double dt) const noexcept;
  double initiation_pace_x(const CharacterState& s, ControllerSet::Workspace& ws, double dt) const noexcept;
  // pelvis_height.cpp
  void begin_jolt(CharacterState& s, double now, double window, bool carry) const noexcept;
  void absorb_jolt(CharacterState& s, Vec2 ankle, double hip_y_before, double dt) const noexcept;
  bool raise_hip_by_knee(CharacterState& s, Vec2 ankle, double offset) const noexcept;
  bool hip_raise_fits(const CharacterState& s, Vec2 ankle, double offset,
                      body::LegAngles* solved) const noexcept;
  void take_hip_raise(CharacterState& s, Vec2 ankle, const body::LegAngles& solved) const noexcept;
  double hip_x_at_pitch(const CharacterState& s, double pitch) const noexcept;
  double heel_up_for_pace(const CharacterState& s, double surface) const noexcept;
  // swing.cpp
  void begin_swing_stage(CharacterState& s, int dof, int stage, double now) const noexcept;
  void begin_swing(CharacterState& s) const noexcept;
  SwingFoot advance_swing(CharacterState& s, ControllerSet::Workspace& ws, double dt) const noexcept;
  void guard_clearance(CharacterState& s, double dt, SwingFoot& foot) const noexcept;
  void keep_out_of_ground(CharacterState& s, SwingFoot& foot) const noexcept;
  void reach_for_ground(CharacterState& s, double dt) const noexcept;
  SwingFoot place_swing_leg(CharacterState& s) const noexcept;
  SwingFoot swing_foot(const CharacterState& s) const noexcept;
  GroundSpan ground_span(double lo, double hi) const noexcept;
  // height_at(x), from the span's piece when x lies in the span (a NaN never does): inline, since the
  // swing asks it a dozen times a step, and the lookup elsewhere out of line.
  double ground_in(const GroundSpan& span, double x) const noexcept {
    const bool inside = span.piece != nullptr && x >= span.lo && x <= span.hi;
    return inside ? world::Terrain::height_on(*span.piece, x) : ground_off_span(x);
  }
  double ground_off_span(double x) const noexcept;
  double footstep_ground(const CharacterState& s, double x) const noexcept;
  struct PathSample;
  double lift_for_clearance(const CharacterState& s) const noexcept;
  double lift_needed_at(const CharacterState& s, const PathSample& sample, double lift) const noexcept;
  Vec2 swing_path(const CharacterState& s, double progress) const noexcept;
  bool swings_up_stairs(const CharacterState& s) const noexcept;
  double swing_ankle_aim(const CharacterState& s) const noexcept;
  double swing_clearance(const SwingFoot& foot, double lookahead, double lookbehind) const noexcept;
  double landing_depth(const SwingFoot& foot, int* point) const noexcept;
  // moves
  Move make_move(ControllerId id, double from, double to, double now, double key_time, double split) const noexcept;
  double advance_move(const Move& m, double angle, ControllerSet::Workspace& ws, double dt) const noexcept;

  body::SegmentLengths body_;
  body::JointLimits limits_;
  const world::Terrain* terrain_ = nullptr;
  const ControllerSet* controllers_ = nullptr;
  Style style_;
  double step_length_ = 0.7;
  double step_period_ = 0.5;
  double knee_lift_ = 1.0;
  double toe_clearance_ = 0.02;
  double speed_ = 0.0;
  double dt_ = 1.0 / 480.0;
};

}  // namespace fuzzygait::gait
