# Run inside Blender (by test_blender):
#   blender -b --factory-startup --python-exit-code 1 -P blender_ground.py -- motion.glb ground.obj FPS OUT.csv
# Imports the walk and the ground it stood on with Blender's own importers and their default axes, and writes,
# for every frame of the imported action, where each foot's ball joint (a point on the sole) is as Blender
# evaluates the bones, and how high it is above the imported ground (a ray cast straight down onto it).
import math
import sys

import bpy
from mathutils import Vector

args = sys.argv[sys.argv.index("--") + 1:]
glb_path, obj_path, fps, out_path = args[0], args[1], float(args[2]), args[3]

bpy.ops.wm.read_factory_settings(use_empty=True)
scene = bpy.context.scene
scene.render.fps = int(round(fps))
scene.render.fps_base = scene.render.fps / fps

# Blender 3.4's glTF importer uses numpy.bool, which numpy 1.24 (Debian 12) removed: restore the alias.
import numpy
if "bool" not in numpy.__dict__:
    numpy.bool = bool
bpy.ops.import_scene.gltf(filepath=glb_path)
before = set(scene.objects)
bpy.ops.wm.obj_import(filepath=obj_path)
grounds = [o for o in scene.objects if o not in before and o.type == "MESH"]
if len(grounds) != 1:
    raise SystemExit("expected one ground mesh from %s, found %d" % (obj_path, len(grounds)))
ground = grounds[0]
armatures = [o for o in scene.objects if o.type == "ARMATURE"]
if len(armatures) != 1:
    raise SystemExit("expected one armature, found %d" % len(armatures))
armature = armatures[0]
first, last = (int(round(f)) for f in armature.animation_data.action.frame_range)
to_ground = ground.matrix_world.inverted()


def height_above_ground(point):
    origin = to_ground @ (point + Vector((0.0, 0.0, 3.0)))
    direction = to_ground.to_3x3() @ Vector((0.0, 0.0, -1.0))
    hit, location, _, _ = ground.ray_cast(origin, direction)
    if not hit:
        return math.nan
    return point.z - (ground.matrix_world @ location).z


with open(out_path, "w") as out:
    out.write("frame,L_ball_x,L_ball_y,L_ball_z,L_above_m,R_ball_x,R_ball_y,R_ball_z,R_above_m\n")
    for index, frame in enumerate(range(first, last + 1)):
        scene.frame_set(frame)
        cells = [str(index)]
        for side in ("Left", "Right"):
            ball = armature.matrix_world @ armature.pose.bones[side + "ToeBase"].head
            cells += ["%.6f" % ball.x, "%.6f" % ball.y, "%.6f" % ball.z, "%.6f" % height_above_ground(ball)]
        out.write(",".join(cells) + "\n")
print("fuzzygait: %s on %s: %d frames" % (glb_path, obj_path, last - first + 1))
