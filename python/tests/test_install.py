"""The module imports from a fresh install prefix (cmake --install), with its libraries there."""
import os
import subprocess
import sys

import pytest


def test_import_from_install_prefix(tmp_path):
    build, cmake = os.environ.get("BHYDRO_BUILD_DIR"), os.environ.get("BHYDRO_CMAKE", "cmake")
    site = os.environ.get("BHYDRO_PYTHON_INSTALL_DIR")
    if not build or not site:
        pytest.skip("BHYDRO_BUILD_DIR / BHYDRO_PYTHON_INSTALL_DIR not set (run through ctest)")
    prefix = tmp_path / "prefix"
    p = subprocess.run([cmake, "--install", build, "--prefix", str(prefix)], capture_output=True, text=True)
    assert p.returncode == 0, p.stdout + p.stderr
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "LD_LIBRARY_PATH")}
    env["PYTHONPATH"] = str(prefix / site)
    code = ("import bhydro, sys; m = bhydro.generate_mesh('sphere', radius=1.0); "
            "libs = [l.split()[-1] for l in open('/proc/self/maps') if 'libbhydro' in l]; "
            "print(bhydro.__file__); print(round(m.volume, 3)); print(sorted(set(libs)))")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    module_file, volume, libs = p.stdout.splitlines()
    assert module_file.startswith(str(prefix))
    assert 4.0 < float(volume) < 4.19  # a 16 x 32 panel sphere of radius 1 (4.18879 exactly)
    assert "libbhydro" in libs and all(lib.startswith(str(prefix)) for lib in eval(libs))
