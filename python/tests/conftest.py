"""Shared fixtures: the built `bhydro` program (BHYDRO_CLI), the source tree, scenes."""
import json
import os
import subprocess

import pytest

import bhydro

SOURCE_DIR = os.environ.get("BHYDRO_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))


def mesh_path(name):
    return os.path.join(SOURCE_DIR, "meshes", name)


@pytest.fixture(scope="session")
def cli():
    """Runs the bhydro program with the arguments; returns its stdout (fails on a non-zero exit)."""
    program = os.environ.get("BHYDRO_CLI")
    if not program or not os.path.exists(program):
        pytest.skip("BHYDRO_CLI does not name the built bhydro program")

    def run(*args, check=True):
        p = subprocess.run([program, *map(str, args)], capture_output=True, text=True)
        if check and p.returncode != 0:
            raise AssertionError(f"bhydro {' '.join(map(str, args))} failed ({p.returncode}): {p.stderr}")
        return p

    return run


# A cylinder with few panels, in regular waves: cheap for every comparison with the CLI.
def small_scene(duration=0.5, springs=(), waves=None):
    return {
        "water": {"density": 1025.0, "depth": "inf"},
        "waves": waves or {"type": "regular", "amplitude": 0.2, "omega": 2.0, "ramp_s": 0.5},
        "bodies": [{
            "name": "buoy",
            "mesh": {"generator": "cylinder", "radius": 1.0, "draft": 1.0, "freeboard": 0.5,
                     "circumferential": 16, "side_submerged": 3, "side_above": 1, "bottom_rings": 2,
                     "deck_rings": 1},
            "position": [0.0, 0.0, 0.05],
            "mass": 3220.0, "cg": [0.0, 0.0, -0.6], "gyration": [0.55, 0.55, 0.7],
            "springs": list(springs),
        }],
        "dt": 0.01, "duration": duration,
        "render": {"camera": {"mode": "fixed", "position": [-3.0, -8.5, 2.2], "target": [0.0, 0.0, -0.3]}},
    }


@pytest.fixture
def scene_file(tmp_path):
    """Writes a scene dict as a JSON file, returns its path."""
    def write(scene, name="scene.json"):
        path = tmp_path / name
        path.write_text(json.dumps(scene))
        return path
    return write
