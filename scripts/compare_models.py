"""Paired comparison of generative models on the same validation prompts (docs/model-card.md).

Every model samples 5 graphs per prompt with the same seed (matgraph.sample, seed 100 + prompt
index, no retries), conditioned on the prompt's stored condition (the descriptor of its 128 px
render); the best of them, by squared descriptor distance of its 128 px render to the prompt, is
compared with the best of 5 random training samples and with the nearest training sample. The
prompts and the random draws are those of evaluate_generation.py for the same --prompts,
--per-topology and --seed when that runs with its defaults --ranked 0 and --train-pool 0 (its
draws then are the same 5 per prompt from all training samples), so both scripts report the same
random and retrieval figures.

    PYTHONPATH=build/python /usr/bin/python3 scripts/compare_models.py DATASET [MODEL ...]
        [--prompts 420] [--per-topology 30] [--seed 0] [--guidance W] [--out report.json]

MODEL: a model folder, or `default` (the built-in model; also what no MODEL means).
"""
import argparse
import json
import math
import random
import statistics
import time

import torch

import matgraph
from validation_prompts import validation_prompts


def best_distance(graphs, q: torch.Tensor) -> float:
    """Squared descriptor distance of the closest usable graph to q (inf when none renders)."""
    best = math.inf
    for g in graphs:
        if g is None:
            continue
        try:
            d = ((matgraph.encode(matgraph.render(matgraph.evaluate_batch([g], res=128))) - q) ** 2).sum().item()
        except matgraph.Error:
            continue
        best = min(best, d)
    return best


def summary(values: list, random_best: list) -> dict:
    finite = [(v, r) for v, r in zip(values, random_best) if math.isfinite(v)]
    diff = [v - r for v, r in finite]
    return {
        "prompts": len(values),
        "without_a_usable_sample": len(values) - len(finite),
        "mean": statistics.mean(v for v, _ in finite),
        "median": statistics.median(v for v, _ in finite),
        "closer_than_random": sum(d < 0 for d in diff) / len(values),
        "mean_difference_from_random": statistics.mean(diff),
        "standard_error": statistics.stdev(diff) / math.sqrt(len(diff)) if len(diff) > 1 else math.nan,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dataset")
    ap.add_argument("models", nargs="*", default=["default"])
    ap.add_argument("--prompts", type=int, default=420)
    ap.add_argument("--per-topology", type=int, default=30, help="prompts per validation base graph and variant")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--guidance", type=float, default=1.0, help="classifier-free guidance of every stage")
    ap.add_argument("--out", default=None)
    a = ap.parse_args()
    rng = random.Random(a.seed)
    train = matgraph.Dataset(a.dataset, "train")
    val = matgraph.Dataset(a.dataset, "val")
    prompts = validation_prompts(val, a.prompts, a.per_topology, rng)
    if not prompts:
        raise SystemExit(f"compare_models: no validation prompts in {a.dataset}")
    train_desc = train.conditions()
    random_best, nearest = [], []
    for p in prompts:  # the same draws as evaluate_generation.py
        d_all = ((train_desc - p["condition"].unsqueeze(0)) ** 2).sum(1)
        random_best.append(d_all[torch.tensor(rng.sample(range(len(train_desc)), 5))].min().item())
        nearest.append(d_all.min().item())
    report = {"dataset": a.dataset, "prompts": len(prompts), "guidance": a.guidance,
              "random_best_of_5": {"mean": statistics.mean(random_best), "median": statistics.median(random_best)},
              "retrieval_nearest": {"mean": statistics.mean(nearest), "median": statistics.median(nearest)},
              "models": {}, "rows": {"prompt": [p["id"] for p in prompts], "random": random_best, "nearest": nearest}}
    print(f"{len(prompts)} prompts; random best of 5 {report['random_best_of_5']['mean']:.3f}, "
          f"retrieval {report['retrieval_nearest']['mean']:.3f}", flush=True)
    for name in a.models:
        model = matgraph.Model.default() if name == "default" else matgraph.Model.load(name)
        t0 = time.time()
        values = []
        for j, p in enumerate(prompts):
            q = p["condition"].unsqueeze(0)
            graphs, _ = matgraph.sample(q, n=5, model=model, seed=100 + j, guidance=a.guidance, param_guidance=a.guidance)
            values.append(best_distance(graphs, q))
        s = summary(values, random_best)
        s["seconds"] = time.time() - t0
        report["models"][name] = s
        report["rows"][name] = [v if math.isfinite(v) else None for v in values]
        print(f"{name}: best of 5 {s['mean']:.3f} (median {s['median']:.3f}), closer than random on "
              f"{100 * s['closer_than_random']:.0f} %, difference {s['mean_difference_from_random']:+.3f} "
              f"(standard error {s['standard_error']:.3f}), {s['seconds']:.0f} s", flush=True)
    if a.out:
        with open(a.out, "w") as f:
            json.dump(report, f, indent=1)


if __name__ == "__main__":
    main()
