/* fuzzygait's C API: walking characters and crowds for engine plugins (Unity, Unreal, Godot).
 *
 * Plain C99. Every object is an opaque handle made by a *_create / *_load function and released by its
 * *_destroy; characters and crowds keep what they were made from alive, so handles may be destroyed in any
 * order. Settings are structs with defaults from fg_default_*() (change the fields you care about); units
 * are in the field names. No global state: two crowds, two threads or two plugins never interfere, as long
 * as one handle is used by one thread at a time.
 *
 * Errors: functions that can fail on user input take an `fg_error*` (may be NULL) that receives a status
 * and a message naming the file, line and column where that applies; they return NULL or a status code.
 *
 * Coordinates: the sagittal plane of the walk, x forward along the terrain, y up, metres; angles in degrees
 * with clinical conventions (hip flexion +, knee flexion +, ankle dorsiflexion +, ball extension +, trunk
 * pitch forward +). An engine places each character's plane in its world itself. */
#ifndef FUZZYGAIT_H
#define FUZZYGAIT_H

#include <stddef.h>
#include <stdint.h>

/* libfuzzygait.so exports only what this header declares. */
#if defined(__GNUC__)
#define FG_API __attribute__((visibility("default")))
#else
#define FG_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

typedef enum fg_status {
  FG_OK = 0,
  FG_INVALID_ARGUMENT = 1, /* a NULL handle or pointer, an index out of range, a setting out of its range */
  FG_NOT_FOUND = 2,        /* no such file, folder or built-in name */
  FG_MALFORMED_INPUT = 3,  /* a file that is not what it should be; the message says where and why */
  FG_OUT_OF_MEMORY = 4,
  FG_INTERNAL_ERROR = 5
} fg_status;

#define FG_ERROR_MESSAGE_BYTES 1024
typedef struct fg_error {
  fg_status status;
  char message[FG_ERROR_MESSAGE_BYTES]; /* NUL-terminated; every problem found, one per line */
} fg_error;

FG_API const char* fg_status_name(fg_status status); /* "FG_OK", "FG_NOT_FOUND", ... */
FG_API const char* fg_version(void);                 /* "0.1.0" */

typedef struct fg_controller_set fg_controller_set;
typedef struct fg_terrain fg_terrain;
typedef struct fg_character fg_character;
typedef struct fg_crowd fg_crowd;

/* ---- controller sets: one FLL file per joint controller (data/controllers/<set>/) ---- */
FG_API fg_controller_set* fg_controller_set_load(const char* folder, fg_error* error);
/* The sets compiled into the library: "default", "light", "heavy". */
FG_API fg_controller_set* fg_controller_set_builtin(const char* name, fg_error* error);
FG_API void fg_controller_set_destroy(fg_controller_set* set);

/* ---- terrain: a profile y = h(x) ---- */
/* "flat", "slope:DEG" (2 m flat, then DEG degrees, + up) or "stairs:RISE:RUN:COUNT" (metres; - rise goes
 * down). */
FG_API fg_terrain* fg_terrain_from_spec(const char* spec, fg_error* error);
/* A scene file: {"segments": [{"type": "flat", "length": 2}, {"type": "stairs", ...}, ...]}; over level ground it
 * may give a "path" of waypoints, which the 3D poses (fg_character_pose_3d, the crowd's 3D arrays) follow
 * (docs/scenes.md); the sagittal pose keeps the distance walked along it as x. */
FG_API fg_terrain* fg_terrain_load_scene(const char* path, fg_error* error);
/* NaN for a NULL terrain or a non-finite x. */
FG_API double fg_terrain_height_at(const fg_terrain* terrain, double x_m);
FG_API void fg_terrain_destroy(fg_terrain* terrain);

/* ---- one walk's settings ---- */
typedef struct fg_walk_settings {
  double body_height_m;            /* segment lengths from height by Winter's ratios (0.5 .. 3 m) */
  double thigh_m, shank_m, foot_m; /* any nonzero: all three measured (0.05 .. 2 m each), not from height */
  double step_length_m;            /* 0: the controller set's style */
  double tempo_steps_per_min;      /* 0: the controller set's style */
  double knee_lift;                /* scales the swing knee's peak flexion; 0: the style's */
  double toe_clearance_m;          /* lowest foot point above the ground in mid swing; 0: the style's */
  double time_step_s;              /* the fixed internal step (1/480 s; 1/10000 .. 1/30 s) */
  int random_start;                /* 0: standing on both feet; 1: random joint angles within the limits */
  uint64_t random_seed;
  double start_x_m; /* where along the terrain the walk starts (0: at its start, x = 0): the feet stand just
                     * behind it on the ground there, moved back off a riser, a stair's edge or a change of
                     * slope; from 0 to the end of the terrain's last segment (10 km on level ground) */
  double speed_m_per_s; /* 0: from the step length and tempo; else the walking speed (0.1 .. 3 m/s): the set's
                         * style chooses the step people take at it (and, with step_length_m or
                         * tempo_steps_per_min given, the other follows; all three is an error) */
} fg_walk_settings;
FG_API fg_walk_settings fg_default_walk_settings(void);

/* ---- poses ---- */
typedef struct fg_point {
  double x_m, y_m;
} fg_point;

typedef struct fg_leg_pose {
  double hip_deg, knee_deg, ankle_deg, ball_deg;
  fg_point hip, knee, ankle, heel, ball, toe;
  int contact; /* 1 while this foot supports the body */
} fg_leg_pose;

typedef struct fg_pose {
  double time_s; /* the character's clock */
  fg_point root; /* hip joint centre */
  double trunk_pitch_deg;
  fg_leg_pose left, right;
  uint32_t heel_strikes; /* steps taken so far */
} fg_pose;

/* ---- the 3D body: the skeleton motion.bvh and motion.glb carry (x forward at the start, y up, z right) ---- */
#define FG_JOINTS_3D 20 /* Hips; left then right UpLeg, Leg, Foot, ToeBase; Spine, Neck, Head; left then
                         * right Shoulder, Arm, ForeArm, Hand */
#define FG_POINTS_3D 22 /* motion3d.csv's points: pelvis; left then right hip, knee, ankle, heel, ball, toe;
                         * chest, neck, head; left then right shoulder, elbow, wrist */
FG_API const char* fg_joint_name_3d(size_t joint); /* "Hips", "LeftUpLeg", ...; NULL past the last */
FG_API int fg_joint_parent_3d(size_t joint);       /* an earlier joint's index; -1 for the Hips and past the last */
FG_API const char* fg_point_name_3d(size_t point); /* "pelvis", "L_hip", ...; NULL past the last */

typedef struct fg_vec3 {
  double x_m, y_m, z_m;
} fg_vec3;
typedef struct fg_quat {
  double x, y, z, w; /* unit; as glTF stores a rotation */
} fg_quat;
typedef struct fg_pose3d {
  double time_s;
  fg_vec3 root;                     /* the Hips joint, world */
  fg_quat rotation[FG_JOINTS_3D];   /* each joint's turn from its rest frame, in its parent's (as motion.glb) */
  fg_vec3 points[FG_POINTS_3D];     /* world */
  int left_contact, right_contact;  /* 1 while that foot supports the body */
} fg_pose3d;

/* ---- one character ---- */
/* The set and terrain are kept alive by the character. */
FG_API fg_character* fg_character_create(const fg_controller_set* set, const fg_terrain* terrain,
                                         const fg_walk_settings* settings, fg_error* error);
/* Advances the character's clock by `seconds` (> 0, at most 60) in internal steps; no allocation. */
FG_API fg_status fg_character_advance(fg_character* character, double seconds);
FG_API fg_status fg_character_pose(const fg_character* character, fg_pose* out_pose);
/* The 3D pose at the end of the last fg_character_advance (or at the start, before any): the frontal and
 * transverse motion of the set's frontal.fll and the terrain's cross slope around the walk above, each
 * advance one frame of it, as `fuzzygait walk` writes motion.glb frame by frame. */
FG_API fg_status fg_character_pose_3d(const fg_character* character, fg_pose3d* out_pose);
/* The character's skeleton at rest (its body's proportions): each joint's offset from its parent, metres,
 * in the parent's rest frame (facing +z, the left at +x); out holds FG_JOINTS_3D. */
FG_API fg_status fg_character_rest_offsets_3d(const fg_character* character, fg_vec3* out_offsets);
FG_API void fg_character_destroy(fg_character* character);

/* ---- a crowd: many characters stepped together, each exactly as it would walk alone ---- */
typedef struct fg_crowd_member {
  const fg_controller_set* set; /* shared by any number of members */
  const fg_terrain* terrain;
  fg_walk_settings walk; /* members with equal settings, set and terrain share one gait */
} fg_crowd_member;
FG_API fg_crowd_member fg_default_crowd_member(void); /* set and terrain NULL, default walk */

typedef struct fg_crowd_settings {
  double frame_time_s; /* how far one fg_crowd_step advances every character (1/60 s; at most 1 s) */
  unsigned threads;    /* threads that share a frame, the caller's included (1; 0: all hardware threads) */
  int write_poses;     /* 1: fill the pose arrays every frame; 0: states only (fg_crowd_pose still works) */
  int write_poses_3d;  /* 1: pose every character in 3D too, and fill the 3D arrays (needs write_poses) */
} fg_crowd_settings;
FG_API fg_crowd_settings fg_default_crowd_settings(void);

FG_API fg_crowd* fg_crowd_create(const fg_crowd_settings* settings, const fg_crowd_member* members,
                                 size_t count, fg_error* error);
/* One frame: every character advanced by frame_time_s, then the pose arrays written. No allocation after
 * the first call. */
FG_API fg_status fg_crowd_step(fg_crowd* crowd);
FG_API size_t fg_crowd_size(const fg_crowd* crowd);
FG_API double fg_crowd_time_s(const fg_crowd* crowd);
FG_API fg_status fg_crowd_pose(const fg_crowd* crowd, size_t character, fg_pose* out_pose);

/* The frame's poses of all characters, contiguous, valid until the next fg_crowd_step or fg_crowd_destroy;
 * NULL when write_poses is 0 or the crowd is empty. */
#define FG_POSE_ANGLES 9  /* trunk pitch, then left then right hip, knee, ankle, ball (degrees) */
#define FG_POSE_POINTS 13 /* root, then left then right hip, knee, ankle, heel, ball, toe; x then y (m) */
FG_API const double* fg_crowd_joint_angles_deg(const fg_crowd* crowd); /* size * FG_POSE_ANGLES */
FG_API const double* fg_crowd_positions_m(const fg_crowd* crowd);      /* size * FG_POSE_POINTS * 2 */
FG_API const uint8_t* fg_crowd_contacts(const fg_crowd* crowd);        /* size; bit 0 left, bit 1 right */
/* With write_poses_3d, the frame's 3D poses, each character's as fg_character_pose_3d gives a character
 * advanced by frame_time_s per frame; NULL without. */
FG_API const double* fg_crowd_rotations_3d(const fg_crowd* crowd);   /* size * FG_JOINTS_3D * 4: x, y, z, w */
FG_API const double* fg_crowd_roots_3d_m(const fg_crowd* crowd);     /* size * 3: the Hips, x, y, z */
FG_API const double* fg_crowd_positions_3d_m(const fg_crowd* crowd); /* size * FG_POINTS_3D * 3 */
/* One character's 3D pose from those arrays; FG_INVALID_ARGUMENT without write_poses_3d. */
FG_API fg_status fg_crowd_pose_3d(const fg_crowd* crowd, size_t character, fg_pose3d* out_pose);
FG_API fg_status fg_crowd_rest_offsets_3d(const fg_crowd* crowd, size_t character, fg_vec3* out_offsets);
FG_API void fg_crowd_destroy(fg_crowd* crowd);

#ifdef __cplusplus
}
#endif

#endif /* FUZZYGAIT_H */
