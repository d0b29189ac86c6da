#!/usr/bin/env bash
# Trains the built-in model and the learned encoder from scratch on this machine
# (docs/model-card.md records the run), in four stages, each resumable:
#   1. a dataset from the research corpus, the base graphs and the example graphs, conditioned on
#      the texture descriptor, and the node, edge and parameter models trained on it;
#   2. the learned image-text encoder on its own dataset (128 px stored renders);
#   3. a second dataset conditioned on both ("texture+learned": descriptor + learned embedding);
#   4. the model of stage 1 widened onto that condition (the new inputs start at zero weights, so it
#      starts out sampling exactly as stage 1's), its node and edge models fine-tuned on it (the
#      parameter model keeps reading the descriptor part only), then installed as the default.
# Rebuild afterwards to embed the model and the encoder: ninja -C build.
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
SOURCES=("$CORPUS" libmatgraph/data/base_graphs examples/graphs)
TEXTURE_MODEL="${MODEL}_texture"
# 1. The texture-conditioned model.
"$MG" dataset build --sources "${SOURCES[@]}" --out "$DS" --variations 400 --res 128 --jobs 2
# Validation is on topologies never trained on; its loss is lowest after about one epoch of the
# node model and two of the edge model. Generation, though, mostly rebuilds training topologies
# for a prompt, and it gets closer to the prompt the better the models fit the training graphs
# (docs/model-card.md, Quality), so every pass keeps its latest weights (--keep last).
T=("$MG" train --data "$DS" --out "$TEXTURE_MODEL")
"${T[@]}" --model nodes --epochs 6 --batch 64 --validations 4 --keep last
"${T[@]}" --model edges --epochs 2 --batch 64 --validations 4 --keep last
"${T[@]}" --model edges --epochs 2 --batch 64 --validations 2 --keep last --seed 8
"${T[@]}" --model edges --epochs 2 --batch 64 --validations 2 --keep last --seed 9
# The parameter model is the expensive one (0.7 s per step of 16 on an idle machine): a pass over
# a 10,000-sample subset, a second over another 8,000, then an epoch of all of them.
"${T[@]}" --model params --epochs 1 --batch 64 --validations 4 --max-samples 10000
"${T[@]}" --model params --epochs 1 --batch 32 --validations 4 --max-samples 8000 --seed 1
"${T[@]}" --model params --epochs 1 --batch 16 --validations 2 --keep last --seed 8
# 2. The learned image-text encoder (docs/encoder.md): its own dataset with 128 px stored renders
# (the training crops need the detail), then 2,000 steps (12 min on this machine).
"$MG" dataset build --sources "${SOURCES[@]}" --out "${DS}_encoder" --variations 48 --res 128 --image-res 128 --jobs 2
"$MG" encoder train --data "${DS}_encoder" --out "${MODEL}_encoder" --steps 2000 --batch 128 --validations 20
ENCODER_WEIGHTS="${MODEL}_encoder/weights.safetensors"
# 3. The joined condition, with the encoder just trained (its hash is recorded in the manifest).
"$MG" dataset build --sources "${SOURCES[@]}" --out "${DS}_joined" --variations 200 --res 128 --jobs 2 \
  --encoder texture+learned --encoder-weights "$ENCODER_WEIGHTS"
# 4. Stage 1's model widened onto it, its structure models fine-tuned (6 node and 4 edge epochs);
# the condition MLPs learn 3x faster, and in 40 % of the samples the descriptor part reads its
# mean (10 %: the learned part), so that the structure is also learned from the learned embedding
# alone, which the descriptor otherwise makes redundant on training graphs (docs/model-card.md).
J=("$MG" train --data "${DS}_joined" --out "$MODEL" --keep last --condition-lr-scale 3 --batch 64 --validations 2
  --condition-block-dropout 0:300:0.4 --condition-block-dropout 300:556:0.1)
"${J[@]}" --init "$TEXTURE_MODEL" --model nodes --epochs 6
"${J[@]}" --model edges --epochs 4
mkdir -p libmatgraph/data/models/default
cp "$MODEL/config.json" "$MODEL/weights.safetensors" libmatgraph/data/models/default/
PYTHONPATH="$BUILD_DIR/python" /usr/bin/python3 scripts/install_encoder.py "$ENCODER_WEIGHTS"
echo "train_default: installed $MODEL as the default model and its encoder (rebuild to embed both)"
