/* Walks a crowd through fuzzygait's C API, as an engine plugin would, and prints a summary.
 *
 *   crowd_walk [characters] [frames] [threads]     (defaults: 100 characters, 120 frames at 60 Hz, 1 thread)
 *
 * The crowd mixes the three built-in controller sets, bodies from 1.2 m to 2.0 m, their own tempos, their own
 * start positions along the terrain (0 to 2.7 m), and two terrains (flat ground, a flight of stairs up). Exit status 0 when every character took a step and moved on
 * at least 0.2 m. */
#include <stdio.h>
#include <stdlib.h>

#include "fuzzygait/fuzzygait.h"

static int parse_count(const char* text, long min, long max, long* out) {
  char* end = NULL;
  const long value = strtol(text, &end, 10);
  if (end == text || *end != '\0' || value < min || value > max) return 0;
  *out = value;
  return 1;
}

static int fail(const char* what, const fg_error* error) {
  fprintf(stderr, "crowd_walk: %s: %s (%s)\n", what, error->message, fg_status_name(error->status));
  return 1;
}

int main(int argc, char** argv) {
  long characters = 100, frames = 120, threads = 1;
  if (argc > 4 || (argc > 1 && !parse_count(argv[1], 1, 1000000, &characters)) ||
      (argc > 2 && !parse_count(argv[2], 1, 100000, &frames)) ||
      (argc > 3 && !parse_count(argv[3], 0, 256, &threads))) {
    fprintf(stderr, "usage: crowd_walk [characters 1..1000000] [frames 1..100000] [threads 0..256]\n");
    return 2;
  }

  fg_error error;
  const char* set_names[3] = {"default", "light", "heavy"};
  fg_controller_set* sets[3] = {NULL, NULL, NULL};
  for (int k = 0; k < 3; ++k) {
    sets[k] = fg_controller_set_builtin(set_names[k], &error);
    if (!sets[k]) return fail(set_names[k], &error);
  }
  fg_terrain* flat = fg_terrain_from_spec("flat", &error);
  if (!flat) return fail("flat", &error);
  fg_terrain* stairs = fg_terrain_from_spec("stairs:0.15:0.30:8", &error);
  if (!stairs) return fail("stairs", &error);

  fg_crowd_member* members = calloc((size_t)characters, sizeof *members);
  if (!members) return 1;
  for (long i = 0; i < characters; ++i) {
    fg_crowd_member m = fg_default_crowd_member();
    m.set = sets[i % 3];
    m.terrain = i % 4 == 3 ? stairs : flat;
    m.walk.body_height_m = 1.2 + 0.2 * (double)(i % 5);         /* 1.2 .. 2.0 m */
    m.walk.tempo_steps_per_min = 100.0 + 5.0 * (double)(i % 7); /* 100 .. 130 steps/min */
    m.walk.start_x_m = 0.3 * (double)(i % 10);                  /* spread out: 0 .. 2.7 m along */
    members[i] = m;
  }
  fg_crowd_settings settings = fg_default_crowd_settings();
  settings.threads = (unsigned)threads;
  settings.write_poses_3d = 1; /* the 3D body too: joint rotations and world points */
  fg_crowd* crowd = fg_crowd_create(&settings, members, (size_t)characters, &error);
  free(members);
  /* The crowd keeps what it needs: the sets and terrains can go now. */
  for (int k = 0; k < 3; ++k) fg_controller_set_destroy(sets[k]);
  fg_terrain_destroy(flat);
  fg_terrain_destroy(stairs);
  if (!crowd) return fail("crowd", &error);

  const size_t n = fg_crowd_size(crowd);
  double* start_x = malloc(n * sizeof *start_x);
  if (!start_x) return 1;
  double start_x_sum = 0.0;
  for (size_t i = 0; i < n; ++i) {
    start_x[i] = fg_crowd_positions_m(crowd)[i * FG_POSE_POINTS * 2];
    start_x_sum += start_x[i];
  }
  for (long f = 0; f < frames; ++f) {
    if (fg_crowd_step(crowd) != FG_OK) {
      fprintf(stderr, "crowd_walk: a frame failed\n");
      return 1;
    }
  }

  /* Read the frame's arrays as a renderer would; one pose in full through fg_crowd_pose. */
  const double* positions = fg_crowd_positions_m(crowd);
  const uint8_t* contacts = fg_crowd_contacts(crowd);
  double x_sum = 0.0, x_min = 1e300, x_max = -1e300;
  unsigned long heel_strikes = 0, supported = 0;
  size_t walked = 0;
  for (size_t i = 0; i < n; ++i) {
    const double x = positions[i * FG_POSE_POINTS * 2];
    fg_pose pose;
    fg_crowd_pose(crowd, i, &pose);
    x_sum += x;
    x_min = x < x_min ? x : x_min;
    x_max = x > x_max ? x : x_max;
    heel_strikes += pose.heel_strikes;
    if (contacts[i] != 0) ++supported;
    if (pose.heel_strikes >= 1 && x > start_x[i] + 0.2) ++walked; /* stepped and moved on */
  }
  fg_pose first;
  fg_crowd_pose(crowd, 0, &first);
  printf("fuzzygait %s: %zu characters, %ld frames, %.3f s\n", fg_version(), n, frames,
         fg_crowd_time_s(crowd));
  printf("root x: mean %.3f m (from %.3f m), min %.3f m, max %.3f m\n", x_sum / (double)n,
         start_x_sum / (double)n, x_min, x_max);
  printf("heel strikes: %lu in all, %.2f per character\n", heel_strikes, (double)heel_strikes / (double)n);
  printf("feet on the ground now: %lu of %zu characters\n", supported, n);
  printf("character 0: hip %.1f deg, knee %.1f deg, ankle %.1f deg (left), root (%.3f, %.3f) m\n",
         first.left.hip_deg, first.left.knee_deg, first.left.ankle_deg, first.root.x_m, first.root.y_m);
  /* The 3D body: the pelvis sways over the supporting foot, the feet stand apart on their own lines. */
  fg_pose3d body;
  fg_crowd_pose_3d(crowd, 0, &body);
  printf("character 0 in 3D: pelvis (%.3f, %.3f, %.3f) m, heels %.3f m apart across, %s rotation (%.3f, %.3f, %.3f, %.3f)\n",
         body.points[0].x_m, body.points[0].y_m, body.points[0].z_m, body.points[10].z_m - body.points[4].z_m,
         fg_joint_name_3d(0), body.rotation[0].x, body.rotation[0].y, body.rotation[0].z, body.rotation[0].w);
  printf("walked: %zu of %zu\n", walked, n);
  fg_crowd_destroy(crowd);
  free(start_x);
  return walked == n ? 0 : 1;
}
