/* One character walking up stairs through the C API: where its hip is, its left knee and which feet are down,
 * every quarter of a second for six seconds. */
#include <stdio.h>

#include "fuzzygait/fuzzygait.h"

int main(void) {
  fg_error error;
  fg_controller_set* set = fg_controller_set_builtin("default", &error);
  fg_terrain* stairs = set ? fg_terrain_from_spec("stairs:0.17:0.28:10", &error) : NULL;
  fg_walk_settings walk = fg_default_walk_settings();
  walk.body_height_m = 1.8;
  walk.speed_m_per_s = 1.1; /* the set chooses the step people take at that speed */
  fg_character* c = stairs ? fg_character_create(set, stairs, &walk, &error) : NULL;
  if (!c) {
    fprintf(stderr, "first_walk: %s\n", error.message);
    return 1;
  }
  for (int frame = 1; frame <= 24; ++frame) {
    fg_pose pose;
    fg_character_advance(c, 0.25);
    fg_character_pose(c, &pose);
    printf("%5.2f s  hip at x %.2f m  left knee %5.1f deg  feet down %d %d\n", pose.time_s, pose.root.x_m,
           pose.left.knee_deg, pose.left.contact, pose.right.contact);
  }
  fg_character_destroy(c);
  fg_terrain_destroy(stairs);
  fg_controller_set_destroy(set);
  return 0;
}
