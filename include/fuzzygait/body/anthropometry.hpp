#pragma once
// Segment lengths from body height or from measured lengths, validated so that any body from a child
// to a cartoon giant is accepted and nonsense is not (DESIGN.md, body).
#include "fuzzygait/body/segments.hpp"
#include "fuzzygait/diagnostics.hpp"

namespace fuzzygait::body {

// Fractions of standing body height H: Drillis & Contini, as tabulated by Winter, Biomechanics and Motor
// Control of Human Movement, Fig. 4.1 (the team's copy: ../shared/reference/anthropometry.csv).
struct AnthropometricRatios {
  double thigh = 0.245;         // hip joint centre to knee
  double shank = 0.246;         // knee to ankle
  double ankle_height = 0.039;  // ankle joint centre above the floor
  double foot_length = 0.152;   // heel to toe tip
  // How the foot length is shared between heel (behind the ankle), ball (ahead of it) and toes. Winter
  // gives only the total; this split is our assumption, close to the usual ankle at about a quarter of the
  // foot from the heel and the metatarsal heads at about three quarters.
  double heel_back_share = 0.25;
  double ball_forward_share = 0.50;
  double toe_share = 0.25;
};

inline constexpr AnthropometricRatios kWinterRatios{};

// The 3D body's proportions. Stature is estimated from the leg as H = L / 0.53 (Winter's hip joint height),
// so a body of measured legs gets arms to match. Shoulder width (between the shoulder joints) 0.26 H, upper
// arm 0.186 H, forearm 0.146 H, hand 0.108 H (Winter, Fig. 4.1); the hip joint centres 0.17 L apart, about
// 0.09 H (Winter's tables put them 0.09-0.10 H apart).
inline constexpr double kHipJointHeightRatio = 0.53;
inline constexpr double kHipWidthLegLengths = 0.17;
inline constexpr double kShoulderWidthRatio = 0.26;
inline constexpr double kUpperArmRatio = 0.186;
inline constexpr double kForearmRatio = 0.146;
inline constexpr double kHandRatio = 0.108;
// What a body gives or the ratios make: each of SegmentLengths' widths and arms, resolved.
struct UpperBody {
  double stature_m = 0.0;  // the estimate, L / 0.53
  double hip_width_m = 0.0, shoulder_width_m = 0.0, upper_arm_m = 0.0, forearm_m = 0.0, hand_m = 0.0;
};
UpperBody upper_body_of(const SegmentLengths& segments);
// A width or arm length given (not 0) must lie in this range, metres: wide enough for what the proportions
// make of any accepted leg (a child's 0.1 m leg to a giant's 6 m).
inline constexpr double kMinWidthM = 0.01;
inline constexpr double kMaxWidthM = 3.0;

// The bodies we accept: a small child to a cartoon giant.
inline constexpr double kMinBodyHeightM = 0.5;
inline constexpr double kMaxBodyHeightM = 3.0;
// The plausible range of one measured segment (thigh, shank, foot).
inline constexpr double kMinSegmentM = 0.05;
inline constexpr double kMaxSegmentM = 2.0;

// Precondition (asserted): height_m is finite and in [kMinBodyHeightM, kMaxBodyHeightM]. For user input
// use build_segments_from_height, which reports instead.
SegmentLengths from_height(double height_m, const AnthropometricRatios& ratios = kWinterRatios);

// from_height with the height checked: "body height: expected 0.5 m to 3 m, got 7 m".
Result<SegmentLengths> build_segments_from_height(double height_m);

// Lengths given one by one: thigh (hip to knee), shank (knee to ankle) and foot (heel to toe tip), each
// finite and in [kMinSegmentM, kMaxSegmentM]. The ankle height and the heel / ball / toe split follow the
// foot by the ratios above. Every problem is reported, e.g. "shank_m: expected 0.05 m to 2 m, got -1 m".
Result<SegmentLengths> build_segments_from_lengths(double thigh_m, double shank_m, double foot_m);

// Checks a complete set (say, one read back from body.json): every length finite and positive, thigh and
// shank in the plausible range, no part of the foot longer than kMaxSegmentM, each width and arm 0 (from
// the proportions) or kMinWidthM to kMaxWidthM. Empty when valid.
Diagnostics check_segments(const SegmentLengths& segments);

}  // namespace fuzzygait::body
