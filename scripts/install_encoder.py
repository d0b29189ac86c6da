#!/usr/bin/env python3
"""Installs trained learned-encoder weights as the library's built-in ones, stored as float16
(half the size; embeddings move by about 1e-3): libmatgraph/data/encoders/learned.safetensors.
Rebuild afterwards to embed them (cmake --build build).

    PYTHONPATH=build/python python3 scripts/install_encoder.py ENCODER_DIR/weights.safetensors
"""
import os
import sys

import torch

import matgraph as mg


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    tensors, meta = mg.read_safetensors(sys.argv[1], with_metadata=True)
    if meta.get("format") != "matgraph.learned_encoder":
        print(f"{sys.argv[1]}: not learned-encoder weights", file=sys.stderr)
        return 1
    half = {k: v.to(torch.float16).contiguous() for k, v in tensors.items()}
    dst = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "libmatgraph", "data", "encoders",
                       "learned.safetensors")
    mg.write_safetensors(os.path.normpath(dst), half, meta)
    print(f"installed {sys.argv[1]} as {os.path.normpath(dst)} ({os.path.getsize(dst) / 1e6:.1f} MB)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
