// Planning the double-support pose at a landing.
#include "fuzzygait/gait/contact_pose.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace fuzzygait::gait {
namespace {

// Hip-to-ankle distance of a leg with the knee flexed by `knee`.
double leg_span(const body::SegmentLengths& b, double knee) {
  return std::sqrt(b.thigh_m * b.thigh_m + b.shank_m * b.shank_m + 2.0 * b.thigh_m * b.shank_m * std::cos(knee));
}

// The highest hip above `ankle` at horizontal position hip_x for a leg span; -inf when out of reach.
double reach_height(Vec2 ankle, double hip_x, double span) {
  const double dx = hip_x - ankle.x;
  if (std::abs(dx) >= span) return -1e9;
  return ankle.y + std::sqrt(span * span - dx * dx);
}

Vec2 landing_ankle(const body::SegmentLengths& b, const Footstep& step, double pitch) {
  return step.landing == LandingPoint::kHeel ? body::ankle_from_heel(b, step.point, pitch)
                                             : body::ankle_from_ball(b, step.point, pitch);
}

}  // namespace

double landing_sole_pitch(const Style& style, const Footstep& step, double lead_shank_angle, bool descending) {
  const double surface = step.surface_angle_rad;
  if (step.landing == LandingPoint::kBall) {
    // Forefoot contact on stairs: nearly flat going up, toes well down going down (Riener 2002).
    return surface - degrees_to_radians(descending ? 18.0 : 5.0);
  }
  const double pitch = lead_shank_angle + degrees_to_radians(style.heel_strike_ankle_deg);
  return std::clamp(pitch, surface + degrees_to_radians(6.0), surface + degrees_to_radians(35.0));
}

// The trailing ankle at each sampled heel rise: the same in both passes of solve_contact_pose (only the
// hip moves), so each is computed the first time a pass asks for it.
class RiseSamples {
 public:
  static constexpr int kCount = 48;
  explicit RiseSamples(const body::SegmentLengths& b, const ContactPoseRequest& r) : b_(b), r_(r) {}
  double rise(int i) const { return r_.max_heel_rise * i / kCount; }
  Vec2 ankle(int i) {
    for (; known_ <= i; ++known_) {
      ankles_[static_cast<std::size_t>(known_)] =
          body::ankle_from_ball(b_, r_.trail_ball, r_.trail_surface_angle - rise(known_));
    }
    return ankles_[static_cast<std::size_t>(i)];
  }

 private:
  const body::SegmentLengths& b_;
  const ContactPoseRequest& r_;
  std::array<Vec2, kCount + 1> ankles_;
  int known_ = 0;
};

ContactPose solve_contact_pose(const body::SegmentLengths& b, const Style& style, const ContactPoseRequest& r) {
  const bool descending = r.lead.point.y < r.trail_ball.y - 0.05;
  double pitch = landing_sole_pitch(style, r.lead, degrees_to_radians(18.0), descending);
  if (r.lead.landing == LandingPoint::kBall) pitch = std::min(pitch, r.lead_pitch_max);
  ContactPose pose;
  const double lead_span = leg_span(b, r.lead_knee);
  const double trail_span = leg_span(b, r.trail_knee);
  RiseSamples samples(b, r);
  for (int pass = 0; pass < 2; ++pass) {
    const Vec2 ankle_b = landing_ankle(b, r.lead, pitch);
    // Back toward the trailing foot, the pelvis leaves that leg reach for a longer double support on level
    // ground and downhill; over a riser it would surge forward as the foot lands, and uphill the shorter swing
    // would fold the knee in a snap.
    const double split = r.climbing ? style.climb_contact_split : style.contact_split;
    double hip_x = r.trail_ball.x + split * (ankle_b.x - r.trail_ball.x);
    hip_x = std::max(hip_x, ankle_b.x - 0.97 * lead_span);
    const double lead_y = reach_height(ankle_b, hip_x, lead_span);

    // The least heel rise that lets the trailing leg reach that high with its knee at trail_knee.
    double rise = r.max_heel_rise;
    double best_y = -1e9, best_rise = 0.0;
    int rise_sample = -1, best_sample = -1;  // the samples they are, if any: their ankles are known
    for (int i = 0; i <= RiseSamples::kCount; ++i) {
      const double candidate = samples.rise(i);
      const double y = reach_height(samples.ankle(i), hip_x, trail_span);
      if (y > best_y) {
        best_y = y;
        best_rise = candidate;
        best_sample = i;
      }
      if (y >= lead_y) {
        rise = candidate;
        rise_sample = i;
        break;
      }
      rise = -1.0;
    }
    if (rise < 0.0) {
      rise = best_rise;
      rise_sample = best_sample;
    }
    const double hip_y = std::min(lead_y, best_y > lead_y ? lead_y : best_y);
    pose.hip = {hip_x, hip_y};
    pose.reachable = best_y >= lead_y;

    // The trailing ankle must stay within its dorsiflexion limit: raise the heel further if needed.
    for (int i = 0; i < 24; ++i) {
      const double trail_pitch = r.trail_surface_angle - rise;
      const Vec2 ankle_a = i == 0 && rise_sample >= 0 ? samples.ankle(rise_sample)
                                                      : body::ankle_from_ball(b, r.trail_ball, trail_pitch);
      const auto trail = body::solve_leg_ik(b, pose.hip, r.trunk_pitch, ankle_a, trail_pitch, rise);
      pose.trail = trail.angles;
      pose.trail_sole_pitch = trail_pitch;
      if (trail.angles.ankle <= r.ankle_dorsiflexion_max || rise >= r.max_heel_rise) break;
      rise = std::min(r.max_heel_rise, rise + degrees_to_radians(2.0));
    }
    const auto lead = body::solve_leg_ik(b, pose.hip, r.trunk_pitch, ankle_b, pitch,
                                         r.lead.landing == LandingPoint::kBall ? r.lead.surface_angle_rad - pitch : 0.0);
    pose.lead = lead.angles;
    pose.lead_sole_pitch = pitch;
    pose.reachable = pose.reachable && lead.reachable;
    if (r.lead.landing == LandingPoint::kBall) break;
    pitch = landing_sole_pitch(style, r.lead, body::shank_angle(r.trunk_pitch, pose.lead), descending);
  }
  return pose;
}

}  // namespace fuzzygait::gait
