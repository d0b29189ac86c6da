#!/usr/bin/env bash
# Checks `pip install --no-build-isolation .`: builds the wheel with the in-tree backend
# (python/build_backend), installs it into a fresh venv in /tmp that sees Debian's python3-torch
# (--system-site-packages; --without-pip: the venv uses Debian's pip, so python3-venv is not needed),
# then imports the installed package from outside the tree and evaluates and renders a graph.
# Not run by CI: too slow. The CMake build folder is build/pip (MATGRAPH_WHEEL_BUILD_DIR to change it),
# reused between runs. A first run compiles the whole library there (ccache seldom hits across build
# folders: the precompiled ATen header differs); on the shared 2-core development machine that took
# about an hour. A rerun rebuilds only what changed.
# Needs python3-pip (apt-get install -y python3-pip).
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
venv="$(mktemp -d /tmp/matgraph-pip-check.XXXXXX)"
trap 'rm -rf "$venv"' EXIT
start=$SECONDS

/usr/bin/python3 -m venv --without-pip --system-site-packages "$venv"
"$venv/bin/python" -m pip install --no-build-isolation --no-index --no-deps "$repo"

cd /tmp
"$venv/bin/python" - "$repo/examples/graphs/bricks.json" "$venv" <<'PY'
import os, sys
import matgraph

path, venv = sys.argv[1], sys.argv[2]
assert os.path.realpath(matgraph.__file__).startswith(os.path.realpath(venv)), matgraph.__file__
g = matgraph.Graph.load(path)
maps = matgraph.Evaluator(g).evaluate(res=64)
image = matgraph.render(maps)
assert image.shape == (1, 3, 64, 64), image.shape
print(f"matgraph {matgraph.__version__} from {os.path.dirname(matgraph.__file__)}: {g.name} ->",
      {k: tuple(v.shape) for k, v in maps.items()})
PY
echo "check_pip_install: OK in $((SECONDS - start)) s"
