"""bullet-hydro from Python: nonlinear wave forces on floating bodies, the panel solver, scenes.

The functions mirror the `bhydro` command line (docs/cli.md) and return what it writes, as
numpy arrays:

    load_mesh(path)                  bhydro mesh check FILE (the mesh itself)
    generate_mesh(name, **params)    bhydro mesh generate NAME --set KEY=VALUE
    check_mesh(mesh)                 bhydro mesh check FILE (the report)
    hydrostatics(mesh, mass, cg)     bhydro hydrostatics MESH --json
    bem(mesh, cg, omega, headings)   bhydro bem MESH --out FILE.json (as_dataset: xarray)
    load_database(path)              any database file: JSON, BEMIO .h5, Capytaine .nc, WAMIT, NEMOH
    save_database(db, path)          .json or .h5 (BEMIO)
    Simulation(scene)                a scene (bhydro run): step, states, wrenches, Python forces
    run(scene)                       bhydro run SCENE --out FILE.csv, as a structured array
    rao(scene, omega=... | kR=...)   bhydro rao SCENE --out FILE.json
    Simulation.render_frame()        one frame as an RGB array; render_clip(): bhydro render
    sweep(sweep, out)                bhydro sweep SWEEP.json --out RESULTS.h5 (threads, resumable)

Conventions (docs/conventions.md): SI units, z up, calm water at z = 0, heading beta travels
towards (cos beta, sin beta), frequency-domain time factor exp(-i omega t), forces about the CG.
Every bad input raises bhydro.Error (a RuntimeError and a ValueError) with the library's
message, which names the file, the field or the value.
"""

import json as _json
import math as _math

import numpy as _np

from ._bhydro import (  # noqa: F401  (the public API)
    BodyState,
    Error,
    Mesh,
    Simulation,
    check_mesh,
    generate_mesh,
    has_render,
    hydrostatics,
    load_mesh,
    sweep,
)
from . import _bhydro

for _cls in (BodyState, Error, Mesh, Simulation):
    _cls.__module__ = "bhydro"  # help() and reprs name the package, not the extension

__all__ = [
    "BodyState", "Error", "Mesh", "Simulation", "bem", "check_mesh", "database_to_dataset",
    "generate_mesh", "hydrostatics", "load_database", "load_mesh", "rao", "run", "save_database", "sweep",
]

DOF_NAMES = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")

# ---- hydrodynamic databases ---------------------------------------------------------------
# A database is a dict with the keys of the bullet-hydro JSON database (docs/file-formats.md):
# complex tables {re, im} become complex arrays, matrices and tables float arrays, depth "inf"
# the float inf.
_COMPLEX_TABLES = ("excitation", "froude_krylov", "diffraction", "rao")
_ARRAYS = ("reference_point", "omega", "heading_deg", "added_mass", "damping", "added_mass_inf",
           "added_mass_zero", "drift_near_field", "drift_far_field", "drift_middle_field", "mass_matrix")


def _database_from_json(text):
    j = _json.loads(text)
    db = {}
    for key, value in j.items():
        if key in _COMPLEX_TABLES:
            db[key] = _np.array(value["re"], dtype=float) + 1j * _np.array(value["im"], dtype=float)
        elif key in _ARRAYS:
            db[key] = _np.array(value, dtype=float)
        elif key == "hydrostatics":
            db[key] = {k: (_np.array(v, dtype=float) if isinstance(v, list) else v) for k, v in value.items()}
        elif key == "depth":
            db[key] = _math.inf if value == "inf" else float(value)
        else:
            db[key] = value
    # Shapes even when a table is empty: [N][6][6] and [H][N][6].
    n, h = len(db.get("omega", [])), len(db.get("heading_deg", []))
    for key in ("added_mass", "damping"):
        if key in db:
            db[key] = db[key].reshape(n, 6, 6)
    for key in _COMPLEX_TABLES + ("drift_near_field", "drift_far_field", "drift_middle_field"):
        if key in db:
            db[key] = db[key].reshape(h, n, 6)
    return db


def _plain(value):
    if isinstance(value, _np.ndarray):
        return value.tolist()
    if isinstance(value, (_np.floating, _np.integer)):
        return value.item()
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    return value


def _database_to_json(db):
    if not isinstance(db, dict):
        raise TypeError("a database is a dict as bhydro.bem or bhydro.load_database return")
    j = {}
    for key, value in db.items():
        if key in _COMPLEX_TABLES:
            a = _np.asarray(value, dtype=complex)
            j[key] = {"re": a.real.tolist(), "im": a.imag.tolist()}
        elif key == "depth":
            j[key] = "inf" if _math.isinf(float(value)) else float(value)
        else:
            j[key] = _plain(value)
    return _json.dumps(j)


def load_database(path):
    """load_database(path) -> dict

    Reads a hydrodynamic database (docs/file-formats.md) by extension or content: bullet-hydro
    .json, WEC-Sim BEMIO .h5/.hdf5, Capytaine NetCDF .nc, a WAMIT .1/.3/.hst set (the .1 or the
    base name), a NEMOH results folder. Returns the dict bhydro.bem returns (the keys of the
    bullet-hydro JSON), converted to exp(-i omega t), SI, per unit wave amplitude, about its
    reference point.

        db = bhydro.load_database("cylinder.h5"); db["added_mass"][:, 2, 2]
    """
    return _database_from_json(_bhydro._load_database_json(path))


def save_database(db, path):
    """save_database(db, path)

    Writes a database dict (as bem or load_database return) by extension: .json (bullet-hydro
    JSON, exact round trip) or .h5/.hdf5 (WEC-Sim BEMIO layout). The dict is validated
    (shapes, finite values); bhydro.Error names the key at fault.

        bhydro.save_database(db, "cylinder.h5")
    """
    _bhydro._save_database_json(_database_to_json(db), path)


def bem(mesh, cg, omega, headings=(0.0,), mass=None, gyration=None, depth=_math.inf, lid="auto",
        symmetry="auto", density=1025.0, gravity=9.81, progress=False, as_dataset=False):
    """bem(mesh, cg, omega, headings=(0.0,), mass=None, gyration=None, depth=inf, lid="auto",
           symmetry="auto", density=1025.0, gravity=9.81, progress=False, as_dataset=False)

    The frequency-domain panel solver (bhydro bem; docs/theory-bem.md) on the part of a closed
    hull (a Mesh or a mesh file) below z = 0: added mass and damping at the frequencies `omega`
    (rad/s, positive, increasing), A(0) and A(inf), Froude-Krylov and diffraction excitation for
    each heading (degrees), far-field and near-field mean drift, and with `mass` (kg) and
    `gyration` (radii KXX, KYY, KZZ about the CG, m) the RAOs. Forces about `cg` (mesh
    coordinates). depth: inf or metres. lid "auto" removes irregular frequencies ("none": not);
    symmetry "auto" solves a half or a quarter when the immersed mesh allows it.

    Returns the dict of bhydro bem's JSON: time_convention, rho, g, depth, reference_point [3],
    omega [N], heading_deg [H], added_mass and damping [N][6][6], added_mass_inf,
    added_mass_zero [6][6], complex excitation, froude_krylov, diffraction (and rao) [H][N][6],
    drift_far_field, drift_near_field [H][N][6], hydrostatics {stiffness, volume,
    center_of_buoyancy}, mass_matrix. With as_dataset=True an xarray.Dataset laid out like
    Capytaine's assemble_dataset instead (database_to_dataset).

        db = bhydro.bem("meshes/seed_cylinder_1.obj", cg=(0, 0, -0.515),
                        omega=numpy.linspace(0.5, 4, 8), headings=(0, 90))
    """
    gyr = None if gyration is None else tuple(float(k) for k in gyration)
    text = _bhydro._bem_json(mesh, tuple(float(c) for c in cg), [float(w) for w in _np.atleast_1d(omega)],
                             [float(b) for b in _np.atleast_1d(headings)], None if mass is None else float(mass),
                             gyr, float(depth), lid, symmetry, float(density), float(gravity), bool(progress))
    db = _database_from_json(text)
    return database_to_dataset(db) if as_dataset else db


def database_to_dataset(db):
    """database_to_dataset(db) -> xarray.Dataset

    A database dict as an xarray.Dataset in the layout of Capytaine's assemble_dataset:
    added_mass and radiation_damping (omega, radiating_dof, influenced_dof), complex
    excitation_force, Froude_Krylov_force and diffraction_force (omega, wave_direction,
    influenced_dof), hydrostatic_stiffness and inertia_matrix (influenced_dof, radiating_dof);
    coordinates omega (rad/s), period (s), wave_direction (rad), radiating_dof and
    influenced_dof ("Surge" ... "Yaw"); attributes rho, g, water_depth. Element [i] of
    influenced_dof, [j] of radiating_dof is the force on DOF i due to the motion of DOF j (A_ij).
    Raises ImportError when xarray is not installed (Debian: python3-xarray).
    """
    try:
        import xarray as xr
    except ImportError as e:
        raise ImportError("bhydro: as_dataset=True needs xarray (Debian package python3-xarray)") from e
    omega = _np.asarray(db["omega"], dtype=float)
    direction = _np.radians(_np.asarray(db["heading_deg"], dtype=float))
    dofs = list(DOF_NAMES)
    # bhydro's A[w][i][j] (force i, motion j) -> (omega, radiating_dof = j, influenced_dof = i).
    radiation = ("omega", "radiating_dof", "influenced_dof")
    variables = {
        "added_mass": (radiation, _np.transpose(db["added_mass"], (0, 2, 1))),
        "radiation_damping": (radiation, _np.transpose(db["damping"], (0, 2, 1))),
    }
    # [H][N][6] -> (omega, wave_direction, influenced_dof).
    for key, name in (("excitation", "excitation_force"), ("froude_krylov", "Froude_Krylov_force"),
                      ("diffraction", "diffraction_force"), ("rao", "RAO")):
        if key in db:
            variables[name] = (("omega", "wave_direction", "influenced_dof"), _np.transpose(db[key], (1, 0, 2)))
    statics = db.get("hydrostatics", {})
    if "stiffness" in statics:
        variables["hydrostatic_stiffness"] = (("influenced_dof", "radiating_dof"), _np.asarray(statics["stiffness"]))
    if "mass_matrix" in db:
        variables["inertia_matrix"] = (("influenced_dof", "radiating_dof"), _np.asarray(db["mass_matrix"]))
    depth = float(db.get("depth", _math.inf))
    return xr.Dataset(
        variables,
        coords={"omega": omega, "period": ("omega", 2 * _math.pi / omega), "wave_direction": direction,
                "radiating_dof": dofs, "influenced_dof": dofs},
        attrs={"rho": float(db.get("rho", 1025.0)), "g": float(db.get("g", 9.81)), "water_depth": depth,
               "time_convention": db.get("time_convention", "exp(-i omega t)"),
               "reference_point": list(_np.asarray(db.get("reference_point", [0, 0, 0]), dtype=float))})


# ---- scenes -------------------------------------------------------------------------------


def _structured(table, columns):
    dtype = _np.dtype([(c, "f8") for c in columns])
    return _np.ascontiguousarray(table).view(dtype).reshape(-1)


def _simulation_run(self, duration=None, output_interval=None):
    """run(duration=None, output_interval=None) -> numpy structured array

    Steps the simulation for `duration` (s, default the scene's) and returns one row every
    `output_interval` (s, default the scene's, else every step): the columns of bhydro run's CSV
    (time, NAME.x ... NAME.wz, NAME.COMPONENT.fx ... .mz, docs/scene-format.md), float64, e.g.
    rows["buoy.z"]. The same rows as bhydro run SCENE --out FILE.csv for a fresh simulation.
    """
    table, columns = self._run(duration, output_interval)
    return _structured(table, columns)


Simulation.run = _simulation_run


def _render_frame(self, width=640, height=360, samples=4, pressure=False, eye=None, target=None, fov_deg=45.0):
    """render_frame(width=640, height=360, samples=4, pressure=False, eye=None, target=None,
                    fov_deg=45.0) -> numpy uint8 array (height, width, 3)

    Draws the current state off-screen (OSMesa; docs/rendering.md): sky, sea surface, bodies,
    statics, seen by the scene's camera rig (render.camera), or from `eye` towards `target`
    (3 numbers each, m) when given. pressure=True: the engineer's view (hull panels coloured by
    pressure, the waterline). Row 0 is the top of the picture.
    """
    if not has_render:
        raise Error("render_frame: this build of bhydro has no renderer (BHYDRO_BUILD_RENDER=OFF)")
    return _bhydro._render_frame(self, int(width), int(height), int(samples), bool(pressure),
                                 None if eye is None else tuple(eye), None if target is None else tuple(target),
                                 float(fov_deg))


def _render_clip(self, out, width=1280, height=720, fps=30.0, duration=0.0, start=0.0, samples=4, pressure=None,
                 camera="", progress=False):
    """render_clip(out, width=1280, height=720, fps=30.0, duration=0.0, start=0.0, samples=4,
                   pressure=None, camera="", progress=False) -> dict

    Films the simulation (bhydro render SCENE --out FILE): steps it at the scene's dt and draws a
    frame every 1/fps simulated s for `duration` (0: the scene's), after `start` s; `out` ends in
    .mp4 (H.264, ffmpeg), .gif or .png (one still of the end state). camera: "fixed", "orbit" or
    "follow" to override the scene's rig; pressure: True/False to override render.pressure_view.
    Returns the report: out, frames, steps, simulated_s, wall_s, physics_s, render_s, encode_s,
    context.
    """
    if not has_render:
        raise Error("render_clip: this build of bhydro has no renderer (BHYDRO_BUILD_RENDER=OFF)")
    return _bhydro._render_clip(self, out, int(width), int(height), float(fps), float(duration), float(start),
                                int(samples), pressure, camera, bool(progress))


Simulation.render_frame = _render_frame
Simulation.render_clip = _render_clip


def run(scene, duration=None, output_interval=None, base_dir="."):
    """run(scene, duration=None, output_interval=None, base_dir=".") -> numpy structured array

    Runs a whole scene (a path, JSON text or a dict; bhydro run SCENE --out FILE.csv) and returns
    its time series, the CSV's columns as fields: rows["time"], rows["buoy.z"], ...

        rows = bhydro.run("demos/scenes/seed_cylinder.json", duration=5)
    """
    return Simulation(scene, base_dir).run(duration, output_interval)


def _arrays(d):
    if isinstance(d, dict):
        return {k: _arrays(v) for k, v in d.items()}
    if isinstance(d, list) and d and all(isinstance(x, (list, float, int)) for x in d) and not isinstance(d[0], str):
        return _np.array(d, dtype=float)
    return d


def rao(scene, omega=None, kR=None, length=None, steepness=0.01, amplitude=0.0, periods=10, ramp_periods=5,
        settle_periods=25, threads=0, encounter_frequency=False, base_dir="."):
    """rao(scene, omega=None, kR=None, length=None, steepness=0.01, amplitude=0.0, periods=10,
           ramp_periods=5, settle_periods=25, threads=0, encounter_frequency=False) -> dict

    RAOs, drift and second-order responses from regular-wave simulations (bhydro rao): one run
    per frequency (omega, rad/s, or kR with the length L, m), in parallel on `threads` (0: one
    per core); the wave has amplitude steepness * lambda / 2 (or `amplitude`, m), is ramped over
    ramp_periods, run settle_periods more and analysed over `periods` whole periods by FFT.
    Returns bhydro rao's JSON as a dict with arrays: omega, wavenumber, wave_amplitude [N],
    heading_deg, dof, and bodies[NAME]["motion"] and ["forces"][COMPONENT], each with mean,
    first_amplitude, first_phase_deg, second_amplitude, second_phase_deg [N][6]; motion["rao"]
    [N][6] (translations per A, rotations per k A). Phases for exp(-i omega t), relative to the
    wave elevation at the origin.

        r = bhydro.rao("scene.json", omega=[0.8, 1.0, 1.2])
    """
    as_list = lambda v: [] if v is None else [float(x) for x in _np.atleast_1d(v)]  # noqa: E731
    result = _bhydro._rao(scene, base_dir, as_list(omega), as_list(kR), None if length is None else float(length),
                          float(steepness), float(amplitude), int(periods), int(ramp_periods), int(settle_periods),
                          int(threads), bool(encounter_frequency))
    return _arrays(result)
