#!/usr/bin/env python3
"""Batch collision checks through Python vs the same loop timed in C++, in one run.

    PYTHONPATH=build/python python3 bench/bench_python_batch.py [SCENE] [N] [REPEATS]

N random configurations within the limits (seeded) are checked with Scene.in_collision (numpy in,
numpy out, the GIL released) and with Scene._check_batch_cpp_seconds (the same rows, the same
context, timed in C++ around the loop alone). The ratio is Python's wall clock over C++'s, the
median of REPEATS runs of each; a per-row Python loop is shown for reference.
"""

import pathlib
import statistics
import sys
import time

import numpy as np

import sinergia

ROOT = pathlib.Path(__file__).resolve().parents[1]


def main():
    scene_path = sys.argv[1] if len(sys.argv) > 1 else str(ROOT / "scenes" / "dual_arm" / "scene.yaml")
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 10000
    repeats = int(sys.argv[3]) if len(sys.argv) > 3 else 5
    scene = sinergia.load_scene(scene_path)
    rng = np.random.default_rng(1)
    uniform = rng.uniform(scene.lower, scene.upper, size=(n, scene.dof))
    # near the first named configuration: mostly free, so every pair is checked
    home = next(iter(scene.configurations.values()), (scene.lower + scene.upper) / 2)
    near = np.clip(home + rng.normal(0, 0.05, size=(n, scene.dof)), scene.lower, scene.upper)
    print(f"scene {scene.name}: {n} configurations, {repeats} repeats")
    for label, q in (("uniform in the limits", uniform), ("near " + next(iter(scene.configurations), "mid"), near)):
        measure(scene, label, q, repeats)


def measure(scene, label, q, repeats):
    n = len(q)
    scene.in_collision(q[:100])  # warm-up: first-touch allocations in the context
    python_s, cpp_s = [], []
    for _ in range(repeats):
        begin = time.perf_counter()
        colliding = scene.in_collision(q)
        python_s.append(time.perf_counter() - begin)
        cpp_s.append(scene._check_batch_cpp_seconds(q))
    begin = time.perf_counter()
    rows = [scene.in_collision(row) for row in q[:1000]]
    row_s = (time.perf_counter() - begin) * n / 1000
    assert rows == list(colliding[:1000])

    py_med, cpp_med = statistics.median(python_s), statistics.median(cpp_s)
    print(f"{label}: {int(colliding.sum())} in collision")
    print(f"  python batch  (in_collision(Q))        {py_med * 1e3:9.2f} ms  {py_med / n * 1e6:7.2f} us/check")
    print(f"  c++ loop      (_check_batch_cpp_seconds) {cpp_med * 1e3:7.2f} ms  {cpp_med / n * 1e6:7.2f} us/check")
    print(f"  python per-row loop (est. from 1000)   {row_s * 1e3:9.2f} ms")
    print(f"  ratio python/c++ {py_med / cpp_med:.3f} (target <= 1.2)")


if __name__ == "__main__":
    main()
