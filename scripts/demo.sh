#!/usr/bin/env bash
# The main job on the bundled defaults: set-up if needed, render every example material (maps +
# co-located-light render) to out/ with a contact sheet of all of them, then fit the wood graph to
# a target image of a darker wood (examples/images/wood_target.png) by gradient descent, and build
# a small dataset of rendered variations of the project's base graphs (with its statistics).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${MATGRAPH_BUILD_DIR:-build}"
RES="${MATGRAPH_DEMO_RES:-512}"
bash scripts/setup.sh
mkdir -p out
for graph in examples/graphs/*.json; do
  name=$(basename "$graph" .json)
  "$BUILD_DIR/bin/matgraph" render "$graph" -o "out/$name" --res "$RES"
done
PYTHONPATH="$PWD/$BUILD_DIR/python" /usr/bin/python3 scripts/contact_sheet.py out out/contact_sheet.png
"$BUILD_DIR/bin/matgraph" --threads 1 optimize examples/graphs/wood.json --target examples/images/wood_target.png \
  -o out/fit_wood --steps "${MATGRAPH_DEMO_STEPS:-300}" --res 256 --save-res "$RES"
"$BUILD_DIR/bin/matgraph" dataset build --sources libmatgraph/data/base_graphs --out out/dataset \
  --variations "${MATGRAPH_DEMO_VARIATIONS:-6}" --res 64 --image-res 64
"$BUILD_DIR/bin/matgraph" dataset stats out/dataset
echo
echo "demo: every material is in out/<name>/ (basecolor, normal, roughness, metallic, height, render .png)"
echo "demo: all renders side by side: out/contact_sheet.png"
echo "demo: wood fitted to examples/images/wood_target.png: out/fit_wood/ (comparison.png, loss.png, graph.json)"
echo "demo: a dataset of variations of the base graphs: out/dataset/ (plots and contact sheet in out/dataset/stats/)"
