"""load_mesh, generate_mesh, check_mesh against bhydro mesh generate / check."""
import re
import warnings

import numpy as np
import pytest

import bhydro
from conftest import mesh_path


def test_generate_mesh_equals_cli_generator(cli, tmp_path):
    out = tmp_path / "box.obj"
    cli("mesh", "generate", "box", "--set", "length=6", "--set", "beam=3", "--set", "draft=1", "--set",
        "freeboard=0.5", "--out", out)
    mine = bhydro.generate_mesh("box", length=6, beam=3, draft=1, freeboard=0.5)
    mine.save_obj(tmp_path / "mine.obj")
    theirs, again = bhydro.load_mesh(out), bhydro.load_mesh(tmp_path / "mine.obj")
    np.testing.assert_array_equal(theirs.vertices, again.vertices)
    np.testing.assert_array_equal(theirs.triangles, again.triangles)
    # A box barge 6 x 3 x 1.5 encloses 27 m^3 (to round-off).
    assert mine.volume == pytest.approx(27.0, rel=1e-12)


def test_check_mesh_reports_what_the_cli_reports(cli):
    path = mesh_path("sphere_r1.obj")
    text = cli("mesh", "check", path).stdout
    r = bhydro.check_mesh(path)
    assert f"{r['vertices']} vertices, {r['triangles']} triangles" in text
    assert ("closed:             yes" in text) == r["closed"]
    volume = float(re.search(r"enclosed volume:\s+(\S+)", text).group(1))
    assert r["volume"] == pytest.approx(volume, rel=1e-5)  # the CLI prints 6 digits
    assert r["open_edges"] == [] and not r["flipped"]
    # The same report from the Mesh object.
    assert bhydro.check_mesh(bhydro.load_mesh(path))["triangles"] == r["triangles"]


def test_mesh_from_arrays_open_and_inverted():
    tetra = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=float)
    outward = np.array([[0, 2, 1], [0, 1, 3], [1, 2, 3], [0, 3, 2]])
    m = bhydro.Mesh(tetra, outward, "tetra")
    assert m.volume == pytest.approx(1 / 6, rel=1e-14)
    r = bhydro.check_mesh(m)
    assert r["closed"] and not r["flipped"]
    with warnings.catch_warnings(record=True):
        warnings.simplefilter("always")
        flipped = bhydro.check_mesh(bhydro.Mesh(tetra, outward[:, ::-1], "inverted"))
    assert flipped["flipped"] and flipped["volume"] == pytest.approx(1 / 6, rel=1e-14)
    open_report = bhydro.check_mesh(bhydro.Mesh(tetra, outward[:3], "open"))
    assert not open_report["closed"] and len(open_report["open_edges"]) == 3


def test_bad_meshes_raise_bhydro_error(tmp_path):
    with pytest.raises(bhydro.Error, match="nowhere.obj"):
        bhydro.load_mesh(tmp_path / "nowhere.obj")
    with pytest.raises(RuntimeError):
        bhydro.load_mesh(tmp_path / "nowhere.obj")
    with pytest.raises(ValueError):
        bhydro.load_mesh(tmp_path / "nowhere.obj")
    with pytest.raises(bhydro.Error, match="no_such_hull"):
        bhydro.generate_mesh("no_such_hull")
    with pytest.raises(bhydro.Error, match="radius"):
        bhydro.generate_mesh("sphere", radius="big")
    with pytest.raises(bhydro.Error, match="vertex 7"):
        bhydro.Mesh(np.zeros((3, 3)), [[0, 1, 7]])
    tetra = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=float)
    with pytest.raises(bhydro.Error, match="open"):
        bhydro.hydrostatics(bhydro.Mesh(tetra - [0, 0, 0.5], [[0, 2, 1], [0, 1, 3], [1, 2, 3]], "open"))
