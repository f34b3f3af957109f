/* Walks one character for two seconds through the installed libfuzzygait.so. */
#include <fuzzygait/fuzzygait.h>
#include <stdio.h>

int main(void) {
  fg_error error;
  fg_controller_set* set = fg_controller_set_builtin("default", &error);
  fg_terrain* terrain = fg_terrain_from_spec("flat", &error);
  fg_walk_settings walk = fg_default_walk_settings();
  fg_character* character = set && terrain ? fg_character_create(set, terrain, &walk, &error) : NULL;
  if (!character) {
    fprintf(stderr, "%s\n", error.message);
    return 1;
  }
  fg_character_advance(character, 2.0);
  fg_pose pose;
  fg_character_pose(character, &pose);
  printf("C API walked %u steps\n", (unsigned)pose.heel_strikes);
  fg_character_destroy(character);
  fg_terrain_destroy(terrain);
  fg_controller_set_destroy(set);
  return pose.heel_strikes > 0 ? 0 : 1;
}
