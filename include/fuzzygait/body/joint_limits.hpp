#pragma once
// Joint ranges of motion. Degrees in the editable description, radians in the compiled form that the
// integrator clamps against each frame (DESIGN.md: degrees at the interfaces, radians inside).
#include "fuzzygait/body/kinematics.hpp"
#include "fuzzygait/diagnostics.hpp"

namespace fuzzygait::body {

struct JointRangeDeg {
  double min_deg = 0.0;
  double max_deg = 0.0;
};

// Defaults are typical clinical ranges of motion (AAOS normal values, rounded; sign conventions of
// DESIGN.md): hip flexion 120 / extension 30, knee flexion 140, ankle dorsiflexion 30 / plantarflexion 45,
// toe (metatarsophalangeal) extension 60 / flexion 10. Walking uses far less (gait_facts.md).
struct JointLimitsDeg {
  JointRangeDeg hip{-30.0, 120.0};
  JointRangeDeg knee{0.0, 140.0};
  JointRangeDeg ankle{-45.0, 30.0};
  JointRangeDeg ball{-10.0, 60.0};
};

// The compiled form: per joint bounds in radians, laid out as LegAngles.
struct JointLimits {
  LegAngles min;
  LegAngles max;
};

// Each range finite, min <= max, and within -180..180 degrees; every problem reported ("knee: ...").
Result<JointLimits> build_joint_limits(const JointLimitsDeg& description = {});

// No allocation, no branch on strings: safe per frame.
inline double clamp_angle(double value, double lo, double hi) {
  return value < lo ? lo : (value > hi ? hi : value);
}
inline LegAngles clamp_to_limits(const LegAngles& angles, const JointLimits& limits) {
  return {clamp_angle(angles.hip, limits.min.hip, limits.max.hip),
          clamp_angle(angles.knee, limits.min.knee, limits.max.knee),
          clamp_angle(angles.ankle, limits.min.ankle, limits.max.ankle),
          clamp_angle(angles.ball, limits.min.ball, limits.max.ball)};
}
inline bool within_limits(const LegAngles& angles, const JointLimits& limits) {
  return angles.hip >= limits.min.hip && angles.hip <= limits.max.hip && angles.knee >= limits.min.knee &&
         angles.knee <= limits.max.knee && angles.ankle >= limits.min.ankle &&
         angles.ankle <= limits.max.ankle && angles.ball >= limits.min.ball && angles.ball <= limits.max.ball;
}

}  // namespace fuzzygait::body
