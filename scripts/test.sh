#!/usr/bin/env bash
# Runs every test: set-up if needed, the code-style check (scripts/check_format.sh), then the C++
# (Catch2), C and consumer tests through CTest, then the Python tests with pytest. Exits non-zero if any fails.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${MATGRAPH_BUILD_DIR:-build}"
bash scripts/setup.sh
status=0
bash scripts/check_format.sh || status=1
(cd "$BUILD_DIR" && ctest --output-on-failure -j "${MATGRAPH_TEST_JOBS:-2}") || status=1
PYTHONPATH="$PWD/$BUILD_DIR/python" /usr/bin/python3 -m pytest -q tests/python || status=1
exit $status
