"""Python stepping overhead (issue 16): a 1000-triangle floating sphere in regular waves stepped
one substep per Python call, against the same steps in one C++ loop (Simulation.step(n)), and a
whole-scene run from Python (bhydro.run) against the CLI (bhydro run).

    PYTHONPATH=build/python python3 python/bench/step_overhead.py [--cli build/bin/bhydro] [--steps 2000]

Prints the per-step times and the overhead in percent: the minimum over --repeat alternating runs
of the wall time and of the process CPU time (all threads), the least disturbed by other load.
The CLI's is its CPU time less that of the same program on a zero-length run (its start-up).
"""
import argparse
import json
import resource
import os
import subprocess
import tempfile
import time

import bhydro


def scene(duration):
    return {
        "waves": {"type": "regular", "amplitude": 0.3, "omega": 2.0},
        "bodies": [{"name": "sphere", "mesh": {"generator": "sphere", "radius": 1.0, "n_lat": 17, "n_lon": 32},
                    "mass": 2146.0, "cg": [0.0, 0.0, -0.3], "gyration": [0.6, 0.6, 0.6],
                    "springs": [{"dof": "surge", "stiffness": 800.0}]}],
        "dt": 0.01, "duration": duration,
    }


def timed(fn, steps):
    """(wall, cpu) seconds per step of fn(sim, steps) on a fresh simulation."""
    sim = bhydro.Simulation(scene(steps * 0.01))
    w0, c0 = time.perf_counter(), time.process_time()
    fn(sim, steps)
    return (time.perf_counter() - w0) / steps, (time.process_time() - c0) / steps


def per_call(sim, steps):
    step = sim.step
    for _ in range(steps):
        step()


def one_loop(sim, steps):
    sim.step(steps)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=2000)
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--cli", default=None, help="the bhydro program, to time bhydro run against bhydro.run")
    a = parser.parse_args()
    mesh = bhydro.generate_mesh("sphere", radius=1.0, n_lat=17, n_lon=32)
    python_calls, cpp_loop = [], []
    for _ in range(a.repeat):
        python_calls.append(timed(per_call, a.steps))
        cpp_loop.append(timed(one_loop, a.steps))
    print(f"body: {mesh.triangle_count} triangles, {a.steps} steps, best of {a.repeat}")
    for i, what in enumerate(("wall", "CPU")):
        py_t, cpp_t = min(t[i] for t in python_calls), min(t[i] for t in cpp_loop)
        print(f"{what:4s} one sim.step() call per substep : {py_t * 1e6:9.2f} us/step")
        print(f"{what:4s} sim.step(n), the C++ loop        : {cpp_t * 1e6:9.2f} us/step")
        print(f"{what:4s} Python stepping overhead         : {100 * (py_t / cpp_t - 1):+.2f} %")
    # The cost of the call itself: a step of zero substeps (argument conversion, GIL release).
    sim, calls = bhydro.Simulation(scene(1.0)), 200000
    c0 = time.process_time()
    for _ in range(calls):
        sim.step(0)
    call = (time.process_time() - c0) / calls
    print(f"CPU  one sim.step(0) call          : {call * 1e6:9.3f} us ({100 * call / cpp_t:.2f} % of a step)")
    if a.cli:
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "scene.json")
            with open(path, "w") as f:
                json.dump(scene(a.steps * 0.01), f)
            empty = os.path.join(d, "empty.json")
            with open(empty, "w") as f:
                json.dump(scene(0.01), f)  # one step: the start-up and the set-up

            def cli_cpu(scene_path):
                """CPU seconds (all threads) of one bhydro run, start-up included."""
                before = resource.getrusage(resource.RUSAGE_CHILDREN)
                subprocess.run([a.cli, "run", scene_path, "--out", os.path.join(d, "out.csv")], check=True,
                               capture_output=True)
                after = resource.getrusage(resource.RUSAGE_CHILDREN)
                return after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime

            cli_t, run_t = [], []
            for _ in range(a.repeat):
                cli_t.append(cli_cpu(path) - cli_cpu(empty))  # the run without the program's start-up
                c0 = time.process_time()
                bhydro.run(path)
                c1 = time.process_time()
                bhydro.run(empty)
                run_t.append(2 * c1 - c0 - time.process_time())  # likewise less the set-up
            c, r = min(cli_t), min(run_t)
            print(f"CPU  bhydro run (CLI, CSV written) : {c:9.3f} s (its start-up subtracted)")
            print(f"CPU  bhydro.run (Python, array)    : {r:9.3f} s  ({100 * (r / c - 1):+.2f} %, its set-up subtracted)")


if __name__ == "__main__":
    main()
