# SPDX-License-Identifier: GPL-3.0-or-later
"""A PEP 517 build backend that builds the `hovcov` wheel with this repository's CMake build.

Written by hand because Debian 12 packages no CMake backend (no scikit-build-core) and PyPI is
not reachable. It configures a build tree (build/wheel-<python tag>, or HOVCOV_BUILD_DIR to
reuse an existing configured tree such as build/release), builds the target `hovcov_python`,
installs the CMake component `hovcov_python` (the package: pure-Python files, the extension
module and hovcov's shared libraries with RPATH $ORIGIN) into a staging folder and zips it with
its .dist-info. Environment: HOVCOV_BUILD_DIR, HOVCOV_BUILD_JOBS (default: all cores),
CMAKE_GENERATOR as CMake reads it.
"""
import base64
import hashlib
import os
import pathlib
import re
import shutil
import subprocess
import sys
import sysconfig
import tarfile
import tempfile
import zipfile

ROOT = pathlib.Path(__file__).resolve().parents[2]


def _project():
    text = (ROOT / "pyproject.toml").read_text()
    name = re.search(r'^name\s*=\s*"([^"]+)"', text, re.M).group(1)
    version = re.search(r'^version\s*=\s*"([^"]+)"', text, re.M).group(1)
    summary = re.search(r'^description\s*=\s*"([^"]+)"', text, re.M).group(1)
    return name, version, summary


def _tag():
    python = f"cp{sys.version_info.major}{sys.version_info.minor}"
    platform = sysconfig.get_platform().replace("-", "_").replace(".", "_")
    return f"{python}-{python}-{platform}"


def _metadata_text():
    name, version, summary = _project()
    readme = ROOT / "docs" / "python.md"
    lines = [
        "Metadata-Version: 2.1", f"Name: {name}", f"Version: {version}", f"Summary: {summary}",
        "License: GPL-3.0-or-later", "Requires-Python: >=3.9", "Requires-Dist: numpy",
        "Provides-Extra: sweep", 'Requires-Dist: pandas; extra == "sweep"',
        "Provides-Extra: dask", 'Requires-Dist: pandas; extra == "dask"',
        'Requires-Dist: distributed; extra == "dask"',
        "Provides-Extra: plot", 'Requires-Dist: matplotlib; extra == "plot"',
    ]
    if readme.exists():
        lines += ["Description-Content-Type: text/markdown", "", readme.read_text()]
    return "\n".join(lines) + "\n"


def _dist_info():
    name, version, _ = _project()
    return f"{name}-{version}.dist-info"


def _run(command, **kwargs):
    print("hovcov_build:", " ".join(map(str, command)), file=sys.stderr, flush=True)
    subprocess.run([str(c) for c in command], check=True, **kwargs)


def _build_tree():
    given = os.environ.get("HOVCOV_BUILD_DIR")
    if given:
        tree = pathlib.Path(given).resolve()
        if not (tree / "CMakeCache.txt").exists():
            raise RuntimeError(f"HOVCOV_BUILD_DIR={given} is not a configured CMake build tree")
        return tree
    tree = ROOT / "build" / f"wheel-{_tag()}"
    generator = [] if os.environ.get("CMAKE_GENERATOR") or not shutil.which("ninja") else ["-G", "Ninja"]
    _run(["cmake", "-S", ROOT, "-B", tree, *generator, "-DCMAKE_BUILD_TYPE=Release",
          f"-DPython_EXECUTABLE={sys.executable}", "-DHOVCOV_BUILD_PYTHON=ON",
          "-DHOVCOV_BUILD_TESTS=OFF", "-DHOVCOV_BUILD_APPS=OFF", "-DHOVCOV_BUILD_BENCH=OFF",
          "-DHOVCOV_BUILD_EXAMPLES=OFF", "-DHOVCOV_INSTALL=OFF"])
    return tree


def _record_line(arcname, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return f"{arcname},sha256={digest},{len(data)}"


def get_requires_for_build_wheel(config_settings=None):
    return []


def get_requires_for_build_sdist(config_settings=None):
    return []


def prepare_metadata_for_build_wheel(metadata_directory, config_settings=None):
    info = pathlib.Path(metadata_directory) / _dist_info()
    info.mkdir(parents=True, exist_ok=True)
    (info / "METADATA").write_text(_metadata_text())
    return info.name


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    tree = _build_tree()
    jobs = os.environ.get("HOVCOV_BUILD_JOBS", str(os.cpu_count() or 1))
    _run(["cmake", "--build", tree, "--target", "hovcov_python", "-j", jobs])
    name, version, _ = _project()
    wheel = pathlib.Path(wheel_directory) / f"{name}-{version}-{_tag()}.whl"
    with tempfile.TemporaryDirectory() as staging:
        _run(["cmake", "--install", tree, "--component", "hovcov_python", "--prefix", staging])
        # A wheel holds no symlinks: each shared library is kept once, under its SONAME (the
        # link the module's loader looks for).
        for link in [p for p in pathlib.Path(staging).rglob("*") if p.is_symlink()]:
            target = link.resolve()
            link.unlink()
            target.rename(link)
        files = sorted(p for p in pathlib.Path(staging).rglob("*") if p.is_file())
        info = _dist_info()
        extra = {
            f"{info}/METADATA": _metadata_text().encode(),
            f"{info}/WHEEL": (f"Wheel-Version: 1.0\nGenerator: hovcov_build\nRoot-Is-Purelib: false\n"
                              f"Tag: {_tag()}\n").encode(),
            f"{info}/LICENSE": (ROOT / "LICENSE").read_bytes() if (ROOT / "LICENSE").exists() else b"GPL-3.0-or-later\n",
        }
        record = []
        tmp = wheel.with_suffix(".tmp")
        with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
            for path in files:
                arcname = path.relative_to(staging).as_posix()
                data = path.read_bytes()
                info_zip = zipfile.ZipInfo(arcname, date_time=(2020, 1, 1, 0, 0, 0))
                info_zip.external_attr = (path.stat().st_mode & 0o777) << 16
                info_zip.compress_type = zipfile.ZIP_DEFLATED
                z.writestr(info_zip, data)
                record.append(_record_line(arcname, data))
            for arcname, data in extra.items():
                z.writestr(arcname, data)
                record.append(_record_line(arcname, data))
            record.append(f"{info}/RECORD,,")
            z.writestr(f"{info}/RECORD", "\n".join(record) + "\n")
        tmp.replace(wheel)  # whole or not at all
    return wheel.name


def build_sdist(sdist_directory, config_settings=None):
    """The tracked files of the checkout (git ls-files), as name-version/..."""
    name, version, _ = _project()
    listed = subprocess.run(["git", "-C", str(ROOT), "ls-files", "-z"], check=True,
                            capture_output=True).stdout.decode().split("\0")
    base = f"{name}-{version}"
    target = pathlib.Path(sdist_directory) / f"{base}.tar.gz"
    with tarfile.open(target, "w:gz") as tar:
        for rel in filter(None, listed):
            if (ROOT / rel).is_file():
                tar.add(ROOT / rel, arcname=f"{base}/{rel}")
        pkg_info = _metadata_text().encode()
        import io
        entry = tarfile.TarInfo(f"{base}/PKG-INFO")
        entry.size = len(pkg_info)
        tar.addfile(entry, io.BytesIO(pkg_info))
    return target.name
