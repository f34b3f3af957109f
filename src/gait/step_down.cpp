// A step down that the supporting leg cannot lower the body far enough for (short shanks, a long step off
// the stairs): the landing pose would bend the supporting ankle past its limit, so the walk would hang with
// the swing leg straight and the toes pointed, short of the ground. Walkers step to the edge first, or take
// a shorter step down.
#include "fuzzygait/gait/character.hpp"

namespace fuzzygait::gait {

void Gait::plan_shorter_step_down(CharacterState& s, const ContactPoseRequest& request, double heel_x,
                                  Vec2 ball) const noexcept {
  // A footstep replaces the planned one when its landing bends the ankle less; it is enough once within
  // the limit.
  auto try_step = [&](const Footstep& step) {
    ContactPoseRequest shorter = request;
    shorter.lead = step;
    shorter.lead.point.y -= kLandingAimM;
    shorter.lead_pitch_max = resting_pitch(step.point, step.surface_angle_rad) - kHeelClearRad;
    const auto pose = solve_contact_pose(body_, style_, shorter);
    if (pose.trail.ankle >= s.plan.trail.ankle) return false;
    s.target = step;
    s.plan = pose;
    return pose.trail.ankle <= limits_.max.ankle;
  };
  const auto features = terrain_->features();
  // The edge of this level first, if that is a step at all (not from a tread: one step per tread).
  FootstepRules rules;
  rules.stay_above_drop = true;
  const auto edge = plan_footstep(*terrain_, body_, heel_x, step_length_, rules);
  const bool on_tread = terrain_->feature_at(ball.x).type == world::FeatureType::kTread;
  const bool edge_is_a_step = !on_tread && edge.point.y >= ball.y - kStepEdgeM &&
                              edge.heel_x >= heel_x + rules.min_step_share * step_length_;
  if (edge_is_a_step && try_step(edge)) return;
  // Else a shorter step, only off the stairs (no drop ahead of the footstep: onto a tread the step is its
  // middle anyway), the heel clear of the last riser.
  for (const double share : {0.8, 0.65, 0.5}) {
    const auto down = plan_footstep(*terrain_, body_, heel_x, share * step_length_);
    const bool off_stairs = down.feature + 1 >= features.size() ||
                            features[down.feature + 1].y_begin >= features[down.feature].y_end - kStepEdgeM;
    const bool clear_of_riser = down.heel_x >= features[down.feature].x_begin + FootstepRules{}.edge_margin_m;
    if (off_stairs && clear_of_riser && down.point.y < ball.y - kStepEdgeM && try_step(down)) return;
  }
}

}  // namespace fuzzygait::gait
