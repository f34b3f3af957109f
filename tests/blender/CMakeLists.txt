# Blender's importers on the walk's motion.bvh and motion.glb; skipped where `blender` is not installed.
fuzzygait_add_test(test_blender SOURCES test_blender_import.cpp LIBS fuzzygait_motion)
