"""Leave-one-out retrieval on a dataset: how often a sample's nearest other samples come from its own
base graph, for the condition vectors, for each block of the texture descriptor alone, and for
simple baselines; and how robust the descriptor is to a shift and a dimmer light.

usage: dataset_retrieval.py DATASET_DIR [--max N] [--queries N] [--seed S]
(--max: compare on a random subset of at most N samples, default 8000, so the table takes minutes)
Prints a Markdown table (the figures of docs/dataset.md).
"""
import argparse
import collections

import torch

import matgraph

BLOCKS = [("colour", 0, 12), ("histograms", 12, 29), ("oriented energies", 29, 54), ("spectrum", 54, 66),
          ("random-network Grams", 66, 300)]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dataset")
    ap.add_argument("--max", type=int, default=8000, help="samples compared (a random subset)")
    ap.add_argument("--queries", type=int, default=2000, help="samples used for the robustness rows")
    ap.add_argument("--seed", type=int, default=0)
    a = ap.parse_args()
    ds = matgraph.Dataset(a.dataset, split="all")
    g0 = torch.Generator().manual_seed(a.seed + 1)
    subset = torch.randperm(len(ds), generator=g0)[: min(a.max, len(ds))].sort().values
    cond = ds.conditions()[subset]
    all_ids = ds.base_ids()
    ids = [all_ids[i] for i in subset.tolist()]
    index = {b: i for i, b in enumerate(sorted(set(ids)))}
    labels = [index[b] for b in ids]
    n = len(labels)
    sizes = collections.Counter(labels)
    chance1 = sum(c * (c - 1) for c in sizes.values()) / (n * (n - 1))
    print(f"{n} samples (of {len(ds)}) from {len(sizes)} base graphs\n")
    print("| descriptor | numbers | recall@1 | recall@5 |\n| --- | --- | --- | --- |")
    r = matgraph.retrieval_recall(cond, labels)
    print(f"| texture descriptor (the condition vectors) | {cond.shape[1]} | {r[0]:.3f} | {r[1]:.3f} |")
    for name, s, e in BLOCKS:
        r = matgraph.retrieval_recall(cond[:, s:e].contiguous(), labels)
        print(f"| its {name} block alone | {e - s} | {r[0]:.3f} | {r[1]:.3f} |")
    images = torch.stack([ds[i]["image"] for i in subset.tolist()])
    thumb = torch.nn.functional.adaptive_avg_pool2d(images, 8).flatten(1)
    r = matgraph.retrieval_recall(thumb, labels)
    print(f"| baseline: 8 x 8 thumbnail of the render | 192 | {r[0]:.3f} | {r[1]:.3f} |")
    mean = images.mean((2, 3))
    r = matgraph.retrieval_recall(mean, labels)
    print(f"| baseline: mean colour of the render | 3 | {r[0]:.3f} | {r[1]:.3f} |")
    print(f"| chance (same base graph drawn at random) | - | {chance1:.3f} | - |")

    # Robustness: queries are stored renders shifted by a third of the tile, or dimmed to 70 %, looked
    # up among the unchanged stored renders (all descriptors from the stored images).
    g = torch.Generator().manual_seed(a.seed)
    pick = torch.randperm(n, generator=g)[: min(a.queries, n)]
    keys = torch.cat([matgraph.encode(images[s:s + 256]) for s in range(0, n, 256)])
    print("\n| queries (stored renders, leave-one-out) | recall@1 | recall@5 |\n| --- | --- | --- |")
    for name, f in [("unchanged", lambda x: x), ("shifted by a third of the tile", lambda x: torch.roll(x, (21, 21), (2, 3))),
                    ("light at 70 %", lambda x: x * 0.7), ("light at 130 % (clipped)", lambda x: (x * 1.3).clamp(0, 1))]:
        q = matgraph.encode(f(images[pick]))
        # leave the query's own unchanged image out of the keys
        hits1 = hits5 = 0
        for j, i in enumerate(pick.tolist()):
            d = torch.cdist(q[j:j + 1], keys)[0]
            d[i] = float("inf")
            nn = d.topk(5, largest=False).indices.tolist()
            same = [labels[t] == labels[i] for t in nn]
            hits1 += same[0]
            hits5 += any(same)
        print(f"| {name} | {hits1 / len(pick):.3f} | {hits5 / len(pick):.3f} |")


if __name__ == "__main__":
    main()
