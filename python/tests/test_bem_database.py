"""bem() against bhydro bem, database files (JSON, BEMIO h5) and the xarray layout."""
import json
import math

import numpy as np
import pytest

import bhydro

# A coarse cylinder: 2 frequencies x 2 headings solve in well under a second.
HULL = dict(radius=1.0, draft=1.0, freeboard=0.5, circumferential=16, side_submerged=3, side_above=1,
            bottom_rings=2, deck_rings=1)
CG = (0.0, 0.0, -0.5)


@pytest.fixture(scope="module")
def hull_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("bem") / "hull.obj"
    bhydro.generate_mesh("cylinder", **HULL).save_obj(path)
    return path


@pytest.fixture(scope="module")
def cli_database(hull_file, cli):
    out = hull_file.parent / "cli.json"
    cli("bem", hull_file, "--cg", "0,0,-0.5", "--omega", "1.0:2.0:2", "--heading", "0,90", "--mass", "3000",
        "--gyration", "0.5,0.5,0.6", "--quiet", "--out", out)
    return out


def assert_same_database(mine, theirs):
    assert set(mine) == set(theirs)
    for key, value in theirs.items():
        if isinstance(value, dict):
            assert_same_database(mine[key], value)
        elif isinstance(value, np.ndarray):
            assert mine[key].shape == value.shape, key
            np.testing.assert_array_equal(mine[key], value, err_msg=key)
        else:
            assert mine[key] == value, key


def test_bem_equals_cli(hull_file, cli_database):
    theirs = bhydro.load_database(cli_database)
    mine = bhydro.bem(hull_file, CG, omega=theirs["omega"], headings=(0, 90), mass=3000, gyration=(0.5, 0.5, 0.6))
    assert mine["added_mass"].shape == (2, 6, 6)
    assert mine["excitation"].shape == (2, 2, 6) and mine["excitation"].dtype == complex
    assert mine["rao"].shape == (2, 2, 6)
    assert_same_database(mine, theirs)
    # The raw JSON keys are the dict's keys.
    assert set(json.loads(cli_database.read_text())) == set(mine)


def test_bem_physics_invariants(hull_file):
    db = bhydro.bem(hull_file, CG, omega=[1.0, 2.0], headings=(0, 90))
    # Axisymmetric hull: A11 = A22 and a heave excitation independent of the heading, to the
    # discretisation (16 panels around, triangulated: 0.4 % apart); the total excitation is
    # Froude-Krylov + diffraction to round-off.
    np.testing.assert_allclose(db["added_mass"][:, 0, 0], db["added_mass"][:, 1, 1], rtol=1e-2)
    np.testing.assert_allclose(db["excitation"][0, :, 2], db["excitation"][1, :, 2], rtol=1e-2)
    np.testing.assert_allclose(db["excitation"], db["froude_krylov"] + db["diffraction"], rtol=1e-12, atol=1e-9)
    assert math.isinf(db["depth"])
    assert (db["damping"][:, 2, 2] > 0).all()


def test_database_round_trips(tmp_path, cli_database):
    db = bhydro.load_database(cli_database)
    bhydro.save_database(db, tmp_path / "again.json")
    assert_same_database(bhydro.load_database(tmp_path / "again.json"), db)
    bhydro.save_database(db, tmp_path / "bemio.h5")
    h5 = bhydro.load_database(tmp_path / "bemio.h5")
    for key in ("added_mass", "damping", "excitation", "froude_krylov", "diffraction"):
        np.testing.assert_allclose(h5[key], db[key], rtol=1e-12, atol=1e-12 * np.abs(db[key]).max(), err_msg=key)
    # The same file as the CLI's .h5 output would hold: bhydro's own reader agrees with it.
    np.testing.assert_array_equal(h5["omega"], db["omega"])


def test_dataset_layout_like_capytaine(hull_file, cli_database):
    xr = pytest.importorskip("xarray")
    db = bhydro.load_database(cli_database)
    ds = bhydro.database_to_dataset(db)
    assert isinstance(ds, xr.Dataset)
    assert ds["added_mass"].dims == ("omega", "radiating_dof", "influenced_dof")
    assert ds["excitation_force"].dims == ("omega", "wave_direction", "influenced_dof")
    for name in ("radiation_damping", "Froude_Krylov_force", "diffraction_force"):
        assert name in ds
    assert list(ds["radiating_dof"].values) == ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]
    # A_ij = force on i due to motion j: the (influenced i = Surge, radiating j = Pitch) element.
    assert ds["added_mass"].sel(radiating_dof="Pitch", influenced_dof="Surge").values[1] == db["added_mass"][1, 0, 4]
    assert ds["excitation_force"].sel(wave_direction=math.pi / 2, influenced_dof="Sway").values[0] == \
        db["excitation"][1, 0, 1]
    ds2 = bhydro.bem(hull_file, CG, omega=db["omega"], headings=(0, 90), as_dataset=True)
    np.testing.assert_array_equal(ds2["added_mass"].values, ds["added_mass"].values)


def test_bem_and_database_bad_input(hull_file, tmp_path):
    with pytest.raises(bhydro.Error, match="lid"):
        bhydro.bem(hull_file, CG, omega=[1.0], lid="sometimes")
    with pytest.raises(bhydro.Error, match="gyration"):
        bhydro.bem(hull_file, CG, omega=[1.0], mass=1000.0)
    with pytest.raises(bhydro.Error):
        bhydro.bem(hull_file, CG, omega=[2.0, 1.0])  # not increasing
    with pytest.raises(bhydro.Error):
        bhydro.bem(hull_file, CG, omega=[1.0], depth=-3)
    with pytest.raises(bhydro.Error, match="missing.json"):
        bhydro.load_database(tmp_path / "missing.json")
    bad = tmp_path / "bad.json"
    bad.write_text('{"omega": [1.0], "exitation": 3}')
    with pytest.raises(bhydro.Error, match="bad.json"):
        bhydro.load_database(bad)
    with pytest.raises(bhydro.Error):
        bhydro.save_database({"omega": [1.0]}, tmp_path / "x.json")
