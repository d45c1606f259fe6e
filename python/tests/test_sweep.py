"""bhydro.sweep against bhydro sweep: the same file contents; a failed case; a resumed file."""
import json

import numpy as np
import pytest

import bhydro
from conftest import small_scene


def sweep_def():
    return {"scene": "scene.json", "vary": {"/waves/amplitude": [0.1, 0.2], "/bodies/0/mass": [3220.0, -1.0]},
            "outputs": [{"column": "buoy.z", "stats": ["mean", "significant", "series"]},
                        {"column": "buoy.froude_krylov.fz", "stats": ["spectrum"]}]}


def assert_same(a, b):
    assert a["status"] == b["status"] and a["errors"] == b["errors"]
    for p in a["cases"]:
        np.testing.assert_array_equal(a["cases"][p], b["cases"][p])
    for column, stats in a["stats"].items():
        for stat, values in stats.items():
            np.testing.assert_array_equal(values, b["stats"][column][stat], err_msg=column + stat)


def test_sweep_equals_cli(cli, tmp_path):
    (tmp_path / "scene.json").write_text(json.dumps(small_scene(duration=0.2)))
    (tmp_path / "sweep.json").write_text(json.dumps(sweep_def()))
    cli("sweep", tmp_path / "sweep.json", "--out", tmp_path / "cli.h5", "--threads", 2, "--quiet")
    mine = bhydro.sweep(sweep_def(), tmp_path / "py.h5", threads=1, base_dir=str(tmp_path))
    assert mine["status"] == [0, 1, 0, 1]
    assert "mass" in mine["errors"][1] and mine["errors"][0] == ""
    assert np.isnan(mine["stats"]["buoy.z"]["mean"][1])
    assert mine["stats"]["buoy.z"]["series"].shape == (4, 20)
    # Opening the CLI's file with the same sweep finds every case done: its contents come back.
    theirs = bhydro.sweep(tmp_path / "sweep.json", tmp_path / "cli.h5", max_cases=0)
    assert_same(mine, theirs)
    with pytest.raises(bhydro.Error, match="unknown key 'vari'"):
        bhydro.sweep({"scene": "scene.json", "vari": {}}, tmp_path / "x.h5")
