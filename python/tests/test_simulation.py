"""Simulation, run and rao against bhydro run / bhydro rao; a Python force model against C++."""
import csv
import json

import numpy as np
import pytest

import bhydro
from conftest import small_scene


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def test_run_equals_cli_csv(cli, scene_file, tmp_path):
    scene = small_scene(duration=0.5, springs=[{"dof": "surge", "stiffness": 800.0}])
    scene["output_interval"] = 0.05
    path = scene_file(scene)
    cli("run", path, "--out", tmp_path / "run.csv")
    header, rows = read_csv(tmp_path / "run.csv")
    mine = bhydro.run(path)
    assert list(mine.dtype.names) == header
    assert len(mine) == len(rows) == 10
    # The CLI prints %.17g (every double reads back to itself): the same digits, every column.
    for r_mine, r_cli in zip(mine, rows):
        assert ["%.17g" % v for v in r_mine] == r_cli
    # A dict and JSON text are the same scene.
    np.testing.assert_array_equal(bhydro.run(scene)["buoy.z"], mine["buoy.z"])
    np.testing.assert_array_equal(bhydro.run(json.dumps(scene))["buoy.z"], mine["buoy.z"])


def test_step_state_and_wrenches():
    sim = bhydro.Simulation(small_scene(duration=1.0))
    assert sim.bodies == ["buoy"] and sim.dt == 0.01
    s0 = sim.state("buoy")
    np.testing.assert_allclose(s0.position, [0, 0, 0.05 - 0.6], atol=1e-12)
    np.testing.assert_allclose(s0.orientation, [1, 0, 0, 0], atol=1e-12)
    sim.step(10)
    assert sim.time == pytest.approx(0.1, abs=1e-12)
    w = sim.wrenches("buoy")
    assert set(w) == set(sim.force_models("buoy")) and w["froude_krylov"].shape == (6,)
    # The last row of columns is the state and the wrenches just read.
    row = dict(zip(sim.columns, sim.row()))
    assert row["buoy.z"] == sim.state(0).position[2]
    assert row["buoy.froude_krylov.fz"] == w["froude_krylov"][2]
    # The hull floats: the buoyancy is of the order of the weight.
    assert w["froude_krylov"][2] == pytest.approx(3220 * 9.81, rel=0.3)


def test_python_spring_equals_cpp_spring():
    k, z_rest = 2.0e4, -0.6
    cpp = bhydro.run(small_scene(duration=0.5, springs=[{"dof": "heave", "stiffness": k, "rest": z_rest}]))
    sim = bhydro.Simulation(small_scene(duration=0.5))
    calls = []

    def spring(t, state):  # DofSpringModel on heave: F_z = -k (z - z0)
        calls.append(t)
        return (0.0, 0.0, -k * (state.position[2] - z_rest)), (0.0, 0.0, 0.0)

    sim.add_force_model("buoy", spring, "spring")
    py = sim.run()
    assert py.dtype.names == cpp.dtype.names
    assert len(calls) == 50 and calls[0] == 0.0
    for name in py.dtype.names:
        np.testing.assert_array_equal(py[name], cpp[name], err_msg=name)
    # The spring did something: without it the heave differs.
    free = bhydro.run(small_scene(duration=0.5))
    assert np.abs(free["buoy.z"] - py["buoy.z"]).max() > 1e-4


def test_six_number_wrench_and_errors():
    sim = bhydro.Simulation(small_scene())
    sim.add_force_model(0, lambda t, s: [0, 0, 10.0, 0, 0, 0], "push")
    sim.step()
    np.testing.assert_array_equal(sim.wrenches("buoy")["push"], [0, 0, 10, 0, 0, 0])

    def broken(t, s):
        raise ZeroDivisionError("the model divided by zero")

    sim = bhydro.Simulation(small_scene())
    sim.add_force_model("buoy", broken, "broken")
    with pytest.raises(bhydro.Error, match="broken.*divided by zero"):
        sim.step()
    sim = bhydro.Simulation(small_scene())
    sim.add_force_model("buoy", lambda t, s: "north", "vague")
    with pytest.raises(bhydro.Error, match="vague.*expected"):
        sim.step()
    with pytest.raises(bhydro.Error, match="no body 'ship'.*buoy"):
        bhydro.Simulation(small_scene()).state("ship")
    with pytest.raises(bhydro.Error, match="no body 3"):
        bhydro.Simulation(small_scene()).state(3)
    with pytest.raises(bhydro.Error, match="spaces"):
        bhydro.Simulation(small_scene()).add_force_model("buoy", broken, "a.b")


def test_bad_scenes_name_the_field(tmp_path):
    scene = small_scene()
    scene["bodies"][0]["mass"] = -3.0
    with pytest.raises(bhydro.Error, match="mass"):
        bhydro.Simulation(scene)
    scene = small_scene()
    scene["bodies"][0]["colour"] = [1, 0, 0]
    with pytest.raises(bhydro.Error, match="colour"):
        bhydro.Simulation(scene)
    with pytest.raises(bhydro.Error, match="missing_scene.json"):
        bhydro.Simulation(str(tmp_path / "missing_scene.json"))
    with pytest.raises(bhydro.Error):
        bhydro.Simulation("{not json")


def test_rao_equals_cli(cli, scene_file, tmp_path):
    scene = small_scene(springs=[{"dof": "surge", "stiffness": 800.0}, {"dof": "sway", "stiffness": 800.0}])
    path = scene_file(scene)
    args = dict(periods=2, ramp_periods=1, settle_periods=1, threads=2)
    cli("rao", path, "--omega", "1.5,2.5", "--periods", 2, "--ramp-periods", 1, "--settle-periods", 1,
        "--threads", 2, "--out", tmp_path / "rao.json")
    theirs = json.loads((tmp_path / "rao.json").read_text())
    mine = bhydro.rao(path, omega=[1.5, 2.5], **args)
    assert set(mine) == set(theirs)
    np.testing.assert_array_equal(mine["omega"], theirs["omega"])
    np.testing.assert_array_equal(mine["wave_amplitude"], theirs["wave_amplitude"])
    body, cli_body = mine["bodies"]["buoy"], theirs["bodies"]["buoy"]
    assert set(body["forces"]) == set(cli_body["forces"])
    for key, table in cli_body["motion"].items():
        np.testing.assert_array_equal(body["motion"][key], np.array(table), err_msg=key)
    for comp, tables in cli_body["forces"].items():
        for key, table in tables.items():
            np.testing.assert_array_equal(body["forces"][comp][key], np.array(table), err_msg=comp + key)
    with pytest.raises(bhydro.Error, match="exactly one"):
        bhydro.rao(path)
