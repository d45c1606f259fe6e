"""hydrostatics() against bhydro hydrostatics --json: the same numbers (JSON prints doubles exactly)."""
import json
import math

import numpy as np
import pytest

import bhydro
from conftest import mesh_path


def assert_same(mine, theirs):
    assert set(mine) == set(theirs)
    for key, value in theirs.items():
        if key == "equilibrium":
            assert mine[key] == value
        elif key == "mesh":
            continue
        else:
            np.testing.assert_array_equal(np.asarray(mine[key]), np.asarray(value), err_msg=key)


@pytest.mark.parametrize("mass", [None, 3199.5])
def test_hydrostatics_equals_cli(cli, mass):
    path = mesh_path("seed_cylinder_1.obj")
    args = ["hydrostatics", path, "--cg", "0,0,-0.515", "--json"] + ([] if mass is None else ["--mass", mass])
    theirs = json.loads(cli(*args).stdout)
    assert_same(bhydro.hydrostatics(path, mass=mass, cg=(0, 0, -0.515)), theirs)
    # A Mesh object gives the same as its file.
    assert_same(bhydro.hydrostatics(bhydro.load_mesh(path), mass=mass, cg=(0, 0, -0.515)), theirs)


def test_hydrostatics_of_a_box_is_analytic():
    # Box L x B x T: V = L B T, C33 = rho g L B, BM_T = B^2 / (12 T).
    L, B, T = 8.0, 4.0, 1.5
    h = bhydro.hydrostatics(bhydro.generate_mesh("box", length=L, beam=B, draft=T, freeboard=1.0), cg=(0, 0, -0.2))
    assert h["volume"] == pytest.approx(L * B * T, rel=1e-12)
    assert h["stiffness"][2, 2] == pytest.approx(1025.0 * 9.81 * L * B, rel=1e-12)
    assert h["bm_transverse"] == pytest.approx(B * B / (12 * T), rel=1e-12)
    assert h["stiffness"].shape == (6, 6) and h["center_of_buoyancy"].shape == (3,)


def test_hydrostatics_bad_input():
    hull = bhydro.load_mesh(mesh_path("seed_cylinder_1.obj"))
    with pytest.raises(bhydro.Error, match="mass must be positive"):
        bhydro.hydrostatics(hull, mass=-1.0)
    with pytest.raises(bhydro.Error):
        bhydro.hydrostatics(hull, mass=1e9)  # sinks
    with pytest.raises(bhydro.Error):
        bhydro.hydrostatics(hull.translated((0, 0, 10)))  # entirely above water
    assert math.isfinite(bhydro.hydrostatics(hull)["gm_transverse"])
