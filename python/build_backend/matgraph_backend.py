"""In-tree PEP 517 build backend of the matgraph Python package (no setuptools, no scikit-build).

`pip install --no-build-isolation .` (from the repository root, see pyproject.toml) calls
build_wheel, which configures and builds the `_core` target with CMake, installs the CMake component
`matgraph_wheel` (bindings/python/CMakeLists.txt: the package's Python files, the `_core` module
and libmatgraph, with the module's RPATH set to $ORIGIN) into a staging folder and zips it as a
wheel for the running interpreter.

Settings (pip: --config-settings KEY=VALUE; or the environment):
  build-dir  / MATGRAPH_WHEEL_BUILD_DIR   CMake build folder (default: <source>/build/pip, reused, so a
                                    second install only rebuilds what changed)
  jobs       / MATGRAPH_WHEEL_JOBS  parallel compile jobs (default: the number of cores)
  cmake-args / MATGRAPH_WHEEL_CMAKE_ARGS  extra CMake configure arguments (space-separated)
ccache is used as the compiler launcher when it is on PATH.
"""

import base64
import hashlib
import io
import os
import pathlib
import shlex
import shutil
import subprocess
import sys
import sysconfig
import tempfile
import tomllib
import zipfile

SOURCE = pathlib.Path(__file__).resolve().parents[2]

__all__ = ["build_wheel", "build_sdist", "get_requires_for_build_wheel", "get_requires_for_build_sdist"]


def _setting(config_settings, key, env):
    value = (config_settings or {}).get(key)
    return value if value is not None else os.environ.get(env)


def _project():
    with open(SOURCE / "pyproject.toml", "rb") as f:
        return tomllib.load(f)["project"]


def _run(cmd):
    print("matgraph_backend:", " ".join(shlex.quote(str(c)) for c in cmd), flush=True)
    subprocess.run([str(c) for c in cmd], check=True)


def _cmake_build(config_settings, stage):
    """Builds the package with CMake and installs it into `stage`; returns the project version."""
    build = pathlib.Path(_setting(config_settings, "build-dir", "MATGRAPH_WHEEL_BUILD_DIR") or SOURCE / "build" / "pip")
    configure = ["cmake", "-S", SOURCE, "-B", build, "-DCMAKE_BUILD_TYPE=Release",
                 f"-DPython3_EXECUTABLE={sys.executable}", "-DMATGRAPH_BUILD_PYTHON=ON", "-DMATGRAPH_PYTHON_WHEEL=ON",
                 "-DMATGRAPH_BUILD_TESTS=OFF", "-DMATGRAPH_BUILD_EXAMPLES=OFF", "-DMATGRAPH_BUILD_BENCH=OFF",
                 "-DMATGRAPH_INSTALL=OFF"]
    if not (build / "CMakeCache.txt").exists() and shutil.which("ninja"):
        configure += ["-G", "Ninja"]
    if shutil.which("ccache"):
        configure.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
    configure += shlex.split(_setting(config_settings, "cmake-args", "MATGRAPH_WHEEL_CMAKE_ARGS") or "")
    _run(configure)
    jobs = _setting(config_settings, "jobs", "MATGRAPH_WHEEL_JOBS") or str(os.cpu_count() or 1)
    _run(["cmake", "--build", build, "--target", "_core", "--parallel", jobs])
    _run(["cmake", "--install", build, "--component", "matgraph_wheel", "--prefix", stage])
    for line in (build / "CMakeCache.txt").read_text().splitlines():
        if line.startswith("CMAKE_PROJECT_VERSION:"):
            return line.split("=", 1)[1].strip()
    raise RuntimeError(f"no CMAKE_PROJECT_VERSION in {build / 'CMakeCache.txt'}")


def _tag():
    """The wheel tag of the running interpreter: the module is built for it alone."""
    py = f"cp{sys.version_info.major}{sys.version_info.minor}"
    platform = sysconfig.get_platform().replace("-", "_").replace(".", "_")
    return f"{py}-{py}-{platform}"


def _metadata(project, version):
    lines = ["Metadata-Version: 2.1", f"Name: {project['name']}", f"Version: {version}"]
    if "description" in project:
        lines.append(f"Summary: {project['description']}")
    if "requires-python" in project:
        lines.append(f"Requires-Python: {project['requires-python']}")
    if "license" in project and "text" in project["license"]:
        lines.append(f"License: {project['license']['text']}")
    return "\n".join(lines) + "\n"


def _record_line(name, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return f"{name},sha256={digest},{len(data)}"


def _package_files(stage):
    """(name in the wheel, content) of every staged file. A wheel cannot hold symbolic links: a link
    (libmatgraph's soname link) is stored with its target's content, and the target left out."""
    files = sorted(p for p in stage.rglob("*") if p.is_file() or p.is_symlink())
    linked = {p.resolve() for p in files if p.is_symlink()}
    for p in files:
        if not p.is_symlink() and p.resolve() in linked:
            continue
        yield p.relative_to(stage).as_posix(), p.read_bytes()


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    project = _project()
    with tempfile.TemporaryDirectory(prefix="matgraph-wheel-") as tmp:
        stage = pathlib.Path(tmp)
        version = _cmake_build(config_settings, stage)
        name, tag = project["name"].replace("-", "_"), _tag()
        dist_info = f"{name}-{version}.dist-info"
        wheel_name = f"{name}-{version}-{tag}.whl"
        entries = list(_package_files(stage))
        entries.append((f"{dist_info}/METADATA", _metadata(project, version).encode()))
        entries.append((f"{dist_info}/WHEEL", (f"Wheel-Version: 1.0\nGenerator: matgraph_backend\n"
                                               f"Root-Is-Purelib: false\nTag: {tag}\n").encode()))
        entries.append((f"{dist_info}/top_level.txt", b"matgraph\n"))
        record = [_record_line(n, d) for n, d in entries] + [f"{dist_info}/RECORD,,"]
        entries.append((f"{dist_info}/RECORD", ("\n".join(record) + "\n").encode()))
        with zipfile.ZipFile(pathlib.Path(wheel_directory) / wheel_name, "w", zipfile.ZIP_DEFLATED) as zf:
            for n, d in entries:
                info = zipfile.ZipInfo(n, date_time=(1980, 1, 1, 0, 0, 0))
                info.compress_type = zipfile.ZIP_DEFLATED
                info.external_attr = (0o755 if n.endswith(".so") or ".so." in n else 0o644) << 16
                zf.writestr(info, d)
    return wheel_name


def build_sdist(sdist_directory, config_settings=None):
    """The files git tracks, as name-version.tar.gz (needs a git checkout)."""
    import tarfile

    project = _project()
    version = next(line.split("VERSION", 1)[1].split()[0] for line in (SOURCE / "CMakeLists.txt").read_text().splitlines()
                   if line.startswith("project(") and "VERSION" in line)
    base = f"{project['name']}-{version}"
    names = subprocess.run(["git", "-C", SOURCE, "ls-files", "-z"], check=True, capture_output=True).stdout.split(b"\0")
    out = f"{base}.tar.gz"
    with tarfile.open(pathlib.Path(sdist_directory) / out, "w:gz") as tf:
        info_data = _metadata(project, version).encode()
        info = tarfile.TarInfo(f"{base}/PKG-INFO")
        info.size = len(info_data)
        tf.addfile(info, io.BytesIO(info_data))
        for n in filter(None, names):
            p = SOURCE / n.decode()
            if p.is_file():
                tf.add(p, arcname=f"{base}/{n.decode()}", recursive=False)
    return out


def get_requires_for_build_wheel(config_settings=None):
    return []


def get_requires_for_build_sdist(config_settings=None):
    return []
