# Run inside Blender (by test_blender):
#   blender -b --factory-startup --python-exit-code 1 -P blender_knees.py -- FILE.bvh|FILE.glb FPS OUT.csv
# Imports the file with Blender's own importer and writes, for every frame of the imported action, the knee
# flexion of both legs measured on the imported armature: the angle between thigh (hip -> knee joint) and
# shank (knee -> ankle joint), positive when the shank swings behind the thigh.
import builtins
import math
import sys

import bpy

args = sys.argv[sys.argv.index("--") + 1:]
path, fps, out_path = args[0], float(args[1]), args[2]

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.fps = int(round(fps))
scene.render.fps_base = scene.render.fps / fps

if path.lower().endswith(".bvh"):
    # Blender 3.4's BVH importer opens its file with mode 'rU', which Python 3.11 refuses: drop the 'U'.
    real_open = builtins.open

    def open_without_universal_newlines(file, mode="r", *rest, **named):
        return real_open(file, mode.replace("U", ""), *rest, **named)

    builtins.open = open_without_universal_newlines
    try:
        bpy.ops.import_anim.bvh(filepath=path, use_fps_scale=False, update_scene_fps=False,
                                update_scene_duration=True, frame_start=1, rotate_mode="NATIVE")
    finally:
        builtins.open = real_open
else:
    # Blender 3.4's glTF importer uses numpy.bool, which numpy 1.24 (Debian 12) removed: restore the alias.
    import numpy
    if "bool" not in numpy.__dict__:
        numpy.bool = bool
    bpy.ops.import_scene.gltf(filepath=path)

armatures = [o for o in scene.objects if o.type == "ARMATURE"]
if len(armatures) != 1:
    raise SystemExit("expected one armature, found %d" % len(armatures))
armature = armatures[0]
action = armature.animation_data.action
first, last = (int(round(f)) for f in action.frame_range)


def head(name):
    return armature.matrix_world @ armature.pose.bones[name].head


with open(out_path, "w") as out:
    out.write("frame,L_knee_deg,R_knee_deg\n")
    for index, frame in enumerate(range(first, last + 1)):
        scene.frame_set(frame)
        left = (head("LeftUpLeg") - head("RightUpLeg")).normalized()  # the character's left
        knees = []
        for side in ("Left", "Right"):
            hip, knee, ankle = head(side + "UpLeg"), head(side + "Leg"), head(side + "Foot")
            thigh, shank = (knee - hip).normalized(), (ankle - knee).normalized()
            angle = math.degrees(thigh.angle(shank))
            # Flexion turns the shank back: thigh x shank points to the character's left.
            knees.append(angle if thigh.cross(shank).dot(left) >= 0 else -angle)
        out.write("%d,%.6f,%.6f\n" % (index, knees[0], knees[1]))
print("fuzzygait: %s: %d frames" % (path, last - first + 1))
