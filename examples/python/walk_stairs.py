"""Walks a child up five stairs and prints how high the swinging toes pass over each nosing.

Run from the source folder with the module built:  PYTHONPATH=build/python /usr/bin/python3 examples/python/walk_stairs.py
"""
import numpy as np

import fuzzygait

walk = fuzzygait.walk(terrain="stairs:0.15:0.30:5", height=1.3, steps=10)
names = fuzzygait.point_names_3d()
toe = walk.points3d[:, names.index("L_toe")]
print(f"{len(walk.time)} frames at {walk.fps:g} fps, step {walk.step_m:.2f} m at {walk.tempo:.0f} steps/min")
print(f"left toe: highest {toe[:, 1].max():.3f} m, lateral {np.ptp(toe[:, 2]) * 100:.1f} cm of travel")
print(f"stance share, left: {walk.contacts[:, 0].mean() * 100:.0f} % of the frames")
