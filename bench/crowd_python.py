"""A crowd of 10,000 stepped from Python against the same crowd stepped in a C++ loop, side by side.

The Python loop calls Crowd.step_frame() once per frame; Crowd.step_frames(n) runs the same frames in C++
(Crowd::step_frame, as bench_gait's crowd_step does). Rounds alternate between the two; the medians and their
ratio are printed. Run with the module built:
    PYTHONPATH=build/python /usr/bin/python3 bench/crowd_python.py [CHARACTERS] [FRAMES] [ROUNDS]
"""
import statistics
import sys
import time

import fuzzygait

characters = int(sys.argv[1]) if len(sys.argv) > 1 else 10000
frames = int(sys.argv[2]) if len(sys.argv) > 2 else 30
rounds = int(sys.argv[3]) if len(sys.argv) > 3 else 5


def crowd():
    # bench_gait's crowd: four bodies 1.55-1.85 m, every fifth from a random pose.
    c = fuzzygait.Crowd(characters, heights=[1.55, 1.65, 1.75, 1.85], random_starts=True)
    c.step_frames(30)  # half a second: the first allocation, steps under way
    return c


from_python, from_cpp = crowd(), crowd()
python_ms, cpp_ms = [], []
for _ in range(rounds):
    start = time.process_time()
    for _ in range(frames):
        from_python.step_frame()
    python_ms.append((time.process_time() - start) / frames * 1e3)
    start = time.process_time()
    from_cpp.step_frames(frames)
    cpp_ms.append((time.process_time() - start) / frames * 1e3)
py, cpp = statistics.median(python_ms), statistics.median(cpp_ms)
print(f"crowd of {characters}, {frames} frames x {rounds} rounds, CPU ms per frame (median):")
print(f"  from Python (step_frame per frame): {py:.2f}")
print(f"  C++ loop (step_frames):             {cpp:.2f}")
print(f"  ratio Python / C++:                 {py / cpp:.3f}")
