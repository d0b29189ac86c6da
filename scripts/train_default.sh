#!/usr/bin/env bash
# Trains the built-in model from scratch on this machine (docs/model-card.md records the run):
# builds the dataset from the research corpus, the base graphs and the example graphs (resumable),
# then trains the node, edge and parameter models, and installs the result as the default model;
# then the learned encoder the same way (rebuild afterwards to embed both: ninja -C build).
#   bash scripts/train_default.sh [DATASET_DIR] [MODEL_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR="${MATGRAPH_BUILD_DIR:-build}"
DS="${1:-data/ds_default}"
MODEL="${2:-data/model_default}"
CORPUS="${MATGRAPH_CORPUS:-../shared/corpus/sbs}"
MG="$BUILD_DIR/bin/matgraph"
if [ ! -d "$CORPUS" ]; then
  echo "train_default: the corpus ($CORPUS) is missing; set MATGRAPH_CORPUS" >&2
  exit 2
fi
"$MG" dataset build --sources "$CORPUS" libmatgraph/data/base_graphs examples/graphs --out "$DS" \
  --variations 400 --res 128 --jobs 2
# Validation is on topologies never trained on; its loss is lowest after about one epoch of the
# node model and two of the edge model. Generation, though, mostly rebuilds training topologies
# for a prompt, and it gets closer to the prompt the better the models fit the training graphs
# (docs/model-card.md, Quality), so every pass keeps its latest weights (--keep last).
"$MG" train --data "$DS" --out "$MODEL" --model nodes --epochs 6 --batch 64 --validations 4 --keep last
"$MG" train --data "$DS" --out "$MODEL" --model edges --epochs 2 --batch 64 --validations 4 --keep last
"$MG" train --data "$DS" --out "$MODEL" --model edges --epochs 2 --batch 64 --validations 2 --keep last --seed 8
"$MG" train --data "$DS" --out "$MODEL" --model edges --epochs 2 --batch 64 --validations 2 --keep last --seed 9
# The parameter model is the expensive one (0.7 s per step of 16 on an idle machine): a pass over
# a 10,000-sample subset, a second over another 8,000, then an epoch of all of them.
"$MG" train --data "$DS" --out "$MODEL" --model params --epochs 1 --batch 64 --validations 4 --max-samples 10000
"$MG" train --data "$DS" --out "$MODEL" --model params --epochs 1 --batch 32 --validations 4 --max-samples 8000 --seed 1
"$MG" train --data "$DS" --out "$MODEL" --model params --epochs 1 --batch 16 --validations 2 --keep last --seed 8
mkdir -p libmatgraph/data/models/default
cp "$MODEL/config.json" "$MODEL/weights.safetensors" libmatgraph/data/models/default/
echo "train_default: installed $MODEL as libmatgraph/data/models/default (rebuild to embed it)"
# The learned image-text encoder (docs/encoder.md): its own dataset with 128 px stored renders (the
# training crops need the detail), then 2,000 steps (12 min on this machine).
"$MG" dataset build --sources "$CORPUS" libmatgraph/data/base_graphs examples/graphs --out "${DS}_encoder" \
  --variations 48 --res 128 --image-res 128 --jobs 2
"$MG" encoder train --data "${DS}_encoder" --out "${MODEL}_encoder" --steps 2000 --batch 128 --validations 20
PYTHONPATH="$BUILD_DIR/python" /usr/bin/python3 scripts/install_encoder.py "${MODEL}_encoder/weights.safetensors"
echo "train_default: installed the learned encoder (rebuild to embed it)"
