#!/usr/bin/env bash
# The main job on the bundled defaults: set-up if needed, then generate material graphs for a
# bundled photo-like prompt (examples/prompts/bricks_photo.png) with the model built into the
# library: every graph with its maps and render, ranked by the learned encoder and the condition
# vectors together, and a contact sheet with the prompt beside the ranked results; then fit the best
# graph's parameters to the prompt by gradient descent (the seed's generate -> rank -> optimise
# loop); and generate from a text prompt too.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${MATGRAPH_BUILD_DIR:-build}"
RES="${MATGRAPH_DEMO_RES:-256}"
PROMPT="${MATGRAPH_DEMO_PROMPT:-examples/prompts/bricks_photo.png}"
bash scripts/setup.sh
TEXT="${MATGRAPH_DEMO_TEXT:-white marble with grey veins}"
rm -rf out/generate out/fit_best out/generate_text
"$BUILD_DIR/bin/matgraph" generate --image "$PROMPT" -n "${MATGRAPH_DEMO_COUNT:-12}" --res "$RES" --seed 0 -o out/generate
"$BUILD_DIR/bin/matgraph" --threads 1 optimize out/generate/01/graph.json --target "$PROMPT" \
  -o out/fit_best --steps "${MATGRAPH_DEMO_STEPS:-200}" --res "$RES"
"$BUILD_DIR/bin/matgraph" generate --text "$TEXT" -n "${MATGRAPH_DEMO_COUNT:-12}" --res "$RES" --seed 0 \
  -o out/generate_text
echo
echo "demo: generated graphs for $PROMPT, closest first: out/generate/NN/ (graph.json, maps, render.png)"
echo "demo: the prompt beside the ranked renders: out/generate/contact_sheet.png"
echo "demo: the best graph fitted to the prompt: out/fit_best/ (comparison.png, loss.png, graph.json)"
echo "demo: generated graphs for the text \"$TEXT\": out/generate_text/contact_sheet.png"
