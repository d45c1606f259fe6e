"""Python stepping overhead (issue 16): a 1000-triangle floating sphere in regular waves stepped
one substep per Python call, against the same steps in one C++ loop (Simulation.step(n)), and a
whole-scene run from Python (bhydro.run) against the CLI (bhydro run).

    PYTHONPATH=build/python python3 python/bench/step_overhead.py [--cli build/bin/bhydro] [--steps 2000]

Prints the per-step times and the overhead in percent; median of --repeat alternating runs.
"""
import argparse
import json
import os
import statistics
import subprocess
import tempfile
import time

import bhydro


def scene(duration):
    return {
        "waves": {"type": "regular", "amplitude": 0.3, "omega": 2.0},
        "bodies": [{"name": "sphere", "mesh": {"generator": "sphere", "radius": 1.0, "n_lat": 17, "n_lon": 32},
                    "mass": 2146.0, "gyration": [0.6, 0.6, 0.6],
                    "springs": [{"dof": "surge", "stiffness": 800.0}]}],
        "dt": 0.01, "duration": duration,
    }


def per_call(steps):
    sim = bhydro.Simulation(scene(steps * 0.01))
    step = sim.step
    t0 = time.perf_counter()
    for _ in range(steps):
        step()
    return (time.perf_counter() - t0) / steps


def one_loop(steps):
    sim = bhydro.Simulation(scene(steps * 0.01))
    t0 = time.perf_counter()
    sim.step(steps)
    return (time.perf_counter() - t0) / steps


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=2000)
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--cli", default=None, help="the bhydro program, to time bhydro run against bhydro.run")
    a = parser.parse_args()
    mesh = bhydro.generate_mesh("sphere", radius=1.0, n_lat=17, n_lon=32)
    python_calls, cpp_loop = [], []
    for _ in range(a.repeat):
        python_calls.append(per_call(a.steps))
        cpp_loop.append(one_loop(a.steps))
    py_t, cpp_t = statistics.median(python_calls), statistics.median(cpp_loop)
    print(f"body: {mesh.triangle_count} triangles, {a.steps} steps, median of {a.repeat}")
    print(f"one sim.step() call per substep : {py_t * 1e6:9.2f} us/step")
    print(f"sim.step(n), the C++ loop        : {cpp_t * 1e6:9.2f} us/step")
    print(f"Python stepping overhead         : {100 * (py_t / cpp_t - 1):+.2f} %")
    if a.cli:
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "scene.json")
            with open(path, "w") as f:
                json.dump(scene(a.steps * 0.01), f)
            cli_t, run_t = [], []
            for _ in range(a.repeat):
                t0 = time.perf_counter()
                subprocess.run([a.cli, "run", path, "--out", os.path.join(d, "out.csv")], check=True,
                               capture_output=True)
                cli_t.append(time.perf_counter() - t0)
                t0 = time.perf_counter()
                bhydro.run(path)
                run_t.append(time.perf_counter() - t0)
            c, r = statistics.median(cli_t), statistics.median(run_t)
            print(f"bhydro run (CLI, with CSV)       : {c:9.3f} s")
            print(f"bhydro.run (Python, array)       : {r:9.3f} s  ({100 * (r / c - 1):+.2f} %)")


if __name__ == "__main__":
    main()
