# SPDX-License-Identifier: GPL-3.0-or-later
"""The wheel: `python3 -m build --wheel --no-isolation` (the in-tree backend, reusing the
release build tree) gives a wheel that installs into a fresh `venv --system-site-packages` and
runs the quick start there, outside the source and build trees."""
import os
import pathlib
import subprocess
import sys
import zipfile

import pytest

ROOT = pathlib.Path(__file__).parents[2]


def test_wheel_installs_and_runs_the_quick_start(tmp_path):
    tree = os.environ.get("HOVCOV_BUILD_TREE")
    if not tree:
        pytest.skip("HOVCOV_BUILD_TREE (the configured build tree) is not set")
    pytest.importorskip("build")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["HOVCOV_BUILD_DIR"] = tree
    subprocess.run([sys.executable, "-m", "build", "--wheel", "--no-isolation", "--outdir",
                    str(tmp_path / "dist"), str(ROOT)], check=True, env=env, capture_output=True)
    (wheel,) = (tmp_path / "dist").glob("hovcov-*.whl")
    names = zipfile.ZipFile(wheel).namelist()
    assert "hovcov/__init__.py" in names and "hovcov/plot.py" in names and "hovcov/_hovcov.pyi" in names and "hovcov/py.typed" in names
    assert any(n.startswith("hovcov/_hovcov.") for n in names)
    assert any(n.startswith("hovcov/libhovcov_core.so") for n in names)
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], check=True, env=env)
    python = venv / "bin" / "python"
    subprocess.run([str(python), "-m", "pip", "install", "-q", "--no-index", "--no-deps", str(wheel)],
                   check=True, env=env, capture_output=True)
    out = subprocess.run([str(python), str(ROOT / "python" / "examples" / "quickstart.py")],
                         check=True, env=env, capture_output=True, text=True, cwd=tmp_path).stdout
    assert "OrderKDiagram(n=20, k=2" in out and "after 100 steps" in out
    where = subprocess.run([str(python), "-c", "import hovcov; print(hovcov.__file__)"], check=True,
                           env=env, capture_output=True, text=True, cwd=tmp_path).stdout
    assert str(venv) in where
