#!/usr/bin/env bash
# Builds matgraph as static libraries (-DMATGRAPH_BUILD_SHARED=OFF) in build-static/ and runs the
# whole test suite against it: CTest (C++, C ABI, CLI, consumers) and pytest (the Python module
# linked with the static library). Not run by CI: a second full build.
#   scripts/test_static.sh        (MATGRAPH_STATIC_BUILD_DIR=build-static, MATGRAPH_JOBS=2)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${MATGRAPH_STATIC_BUILD_DIR:-build-static}"
JOBS="${MATGRAPH_JOBS:-2}"
launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3 \
  -DMATGRAPH_BUILD_SHARED=OFF "${launcher[@]}"
cmake --build "$BUILD_DIR" -j "$JOBS"
status=0
(cd "$BUILD_DIR" && ctest --output-on-failure -j "$JOBS") || status=1
PYTHONPATH="$PWD/$BUILD_DIR/python" /usr/bin/python3 -m pytest -q tests/python || status=1
exit $status
