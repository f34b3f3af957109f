#pragma once
// A walking style: the key poses and timing shares of a stride that a controller set is tuned for, and the
// artist defaults (tempo, step length, knee lift, toe clearance) a walk uses unless told otherwise.
// Each controller set folder may carry a style.json overriding any of these by name.
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzygait/diagnostics.hpp"

namespace fuzzygait::gait {

struct Style {
  // Artist defaults.
  double tempo_steps_per_min = 110.0;    // cadence; adults walk at about 98-126 (gait_facts.md)
  double step_length_leg_lengths = 0.70; // between Schwartz 2008 slow (0.64) and free (0.76)
  double knee_lift = 1.0;                // scales the swing knee's peak flexion
  double toe_clearance_m = 0.02;         // the lowest foot point stays this high in mid swing

  // Timing, as shares of one step (heel strike to the other foot's heel strike).
  double double_support_share = 0.2;     // 10 % of the stride at each end of single support (Winter)
  double heel_rise_share = 0.6;          // the stance heel leaves the ground (about 30 % of the stride)
  double knee_peak_share = 0.28;         // of the swing: knee peak at about 71 % of the stride (Winter)
  double knee_reach_share = 1.0;         // of the swing: the lift is down, the foot on its way's line (1: at
                                         // the landing; less: the knee unfolds earlier and the toes pass
                                         // lower late in the swing; train checks the clearance it leaves)
  double hip_peak_share = 0.6;           // of the swing: hip peak flexion at about 83 % of the stride
  double ankle_clear_share = 0.65;       // of the swing: the ankle reaches swing_sole_toes_up_deg

  // Key poses (degrees; flexion and dorsiflexion +). Perry's phases, gait_facts.md.
  double knee_loading_deg = 15.0;        // loading response
  double knee_midstance_deg = 5.0;       // mid stance
  double knee_swing_peak_deg = 62.0;     // initial swing: the capture's, as train records it; the walk's
                                         // peak follows from the lift the swing plans (knee_lift scales it)
  double lead_knee_contact_deg = 3.0;    // terminal swing / initial contact
  double heel_strike_knee_deg = 0.0;     // terminal swing: the knee unfolds no further, so the heel strikes
                                         // with it flexed (0: the knee straightens as the foot reaches)
  double trail_knee_contact_deg = 12.0;  // the trailing knee when the other foot strikes
  double heel_strike_ankle_deg = 0.0;    // ankle at initial contact
  double toe_off_heel_rise_deg = 35.0;   // sole against the surface when the trailing foot leaves
  double toe_off_knee_deg = 0.0;         // pre-swing: the trailing knee flexes toward this by toe off,
                                         // the heel rising as far as that takes (0: the knee follows);
                                         // the foot leaves earlier where the heel is as high as it goes
  double max_heel_rise_deg = 58.0;       // beyond this the trailing foot must leave the ground
  double hip_retraction_deg = 4.0;       // terminal swing: the thigh swings back this much before contact
  double swing_sole_toes_up_deg = 4.0;   // the swing ankle's angle after push off, held to mid swing
  double contact_split = 0.5;            // pelvis between trailing ball (0) and leading ankle (1) at contact
  double climb_contact_split = 0.5;      // the same where the foot lands on a stair's tread (up or down) or
                                         // on ground rising more than 2 deg
  double trunk_pitch_deg = 2.0;          // trunk forward lean on level ground
  double trunk_pitch_per_grade = 0.3;    // extra lean per degree of uphill grade
  double stair_ascent_trunk_deg = 6.0;   // extra lean on stairs going up
  double stair_ascent_double_support_share = 0.3;  // double support up stairs: about 66 % of the stride
                                             // in stance (McFadyen & Winter 1988)
  double stair_ascent_contact_knee_deg = 70.0;  // up stairs the leading knee lands this flexed (people:
                                             // about 60-65): the pelvis low between the treads, so the
                                             // trailing foot stays down through double support
  double stair_ascent_swing_ankle_deg = 10.0;  // up stairs the swing ankle's angle after push off, in
                                             // place of swing_sole_toes_up_deg: the toes up over the nosing
};

// A member of Style by name, with the range style.json and style.fll accept for it (inclusive).
struct StyleMember {
  const char* name;
  double Style::*member;
  double min, max;
};
std::span<const StyleMember> style_members();
const StyleMember* find_style_member(std::string_view name);  // null when no member has that name

// Reads style.json: an object whose keys are the members above (each a finite number); unknown keys,
// wrong types and values out of range are reported with file:line:column.
// keys_given (when not null) receives the keys the file names (in alphabetical order).
Result<Style> read_style_json(std::string_view text, const std::string& file_name, const Style& defaults = {},
                              std::vector<std::string>* keys_given = nullptr);
Result<Style> read_style_file(const std::filesystem::path& path, const Style& defaults = {});

// style.json with every member above, in that order, each to full precision (reads back bit for bit).
std::string write_style_json(const Style& style);
// The same with only these members (style.json keys), in Style's order.
std::string write_style_json(const Style& style, std::span<const std::string> keys);

}  // namespace fuzzygait::gait
