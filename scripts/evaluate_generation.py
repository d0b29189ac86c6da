"""Validity and quality of a generative model (docs/model-card.md records its output).

Validity: unconditional samples and samples conditioned on validation renders, each checked with
matgraph.check_generated (validates; finite maps that are not all constant).

Quality, on validation renders (topologies never trained on), one prompt per validation base graph
and variant. Every candidate is compared with the prompt by the squared distance between texture
descriptors of 128 px renders (the dataset's stored condition vectors are exactly that):
  - generated: the best of 5 generated graphs, conditioned on the validation render itself (the
    prompt's graph rendered again at 128 px, which reproduces its stored condition exactly; the
    dataset keeps only a 64 px thumbnail, whose descriptor is 1.3-2 away), each rendered at 128 px
    and encoded,
  - random: the best of 5 random training samples,
  - retrieval: the nearest training sample of all (nearest-neighbour retrieval),
  - unconditional: the best of 5 unconditional samples,
  - and, with --ranked N (the seed's protocol: N candidates ranked, the top 5 kept), the best of
    the top 5 of N generated graphs against the best of N random training samples (equal budget).

    PYTHONPATH=build/python /usr/bin/python3 scripts/evaluate_generation.py DATASET [--model DIR]
        [--samples 200] [--prompts 40] [--guidance W] [--ranked 30] [--out report.json]
"""
import argparse
import json
import random
import time

import torch

import matgraph
from validation_prompts import validation_prompts


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("dataset")
    ap.add_argument("--model", default=None)
    ap.add_argument("--samples", type=int, default=200)
    ap.add_argument("--prompts", type=int, default=40)
    ap.add_argument("--train-pool", type=int, default=0, help="training samples for retrieval (0: all)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--top-p", type=float, default=0.9)
    ap.add_argument("--per-topology", type=int, default=3, help="prompts per validation base graph and variant")
    ap.add_argument("--guidance", type=float, default=None, help="classifier-free guidance (default: the library's)")
    ap.add_argument("--ranked", type=int, default=0, help="also rank this many candidates per prompt (0: skip)")
    ap.add_argument("--skip-validity", action="store_true")
    ap.add_argument("--out", default=None)
    a = ap.parse_args()
    rng = random.Random(a.seed)
    model = matgraph.Model.load(a.model) if a.model else matgraph.Model.default()
    train = matgraph.Dataset(a.dataset, "train")
    val = matgraph.Dataset(a.dataset, "val")
    report = {"dataset": a.dataset, "model": a.model or "default", "top_p": a.top_p, "guidance": a.guidance}
    gkw = {} if a.guidance is None else {"guidance": a.guidance}

    # Prompts: up to --per-topology validation samples per (base graph, variant), at most --prompts.
    prompts = validation_prompts(val, a.prompts, a.per_topology, rng)
    for p in prompts:  # the 128 px validation render (the stored image is a 64 px thumbnail of it)
        p["render"] = matgraph.render(matgraph.evaluate_batch([p["graph"]], res=128))[0]

    # Validity.
    if a.skip_validity:
        a.samples = 0
    t0 = time.time()
    graphs, errors = matgraph.sample(n=a.samples, model=model, seed=a.seed + 1, top_p=a.top_p)
    ok_u = sum(1 for g in graphs if g is not None and matgraph.check_generated(g, 64) == "")
    t_u = time.time() - t0
    reasons = [e for e in errors if e] + [matgraph.check_generated(g, 64) for g in graphs if g is not None]
    conds = torch.stack([prompts[i % len(prompts)]["condition"] for i in range(max(a.samples, 1))])
    t0 = time.time()
    ok_c = 0
    for i in range(0, a.samples, 32):
        gs, es = matgraph.sample(conds[i:i + 32], n=min(32, a.samples - i), model=model, seed=a.seed + 2 + i,
                                 top_p=a.top_p, **({} if a.guidance is None else {"guidance": a.guidance}))
        ok_c += sum(1 for g in gs if g is not None and matgraph.check_generated(g, 64) == "")
        reasons += [e for e in es if e]
    t_c = time.time() - t0
    report["validity"] = {
        "unconditional": {"samples": a.samples, "valid": ok_u, "share": ok_u / max(1, a.samples), "seconds": t_u},
        "image": {"samples": a.samples, "valid": ok_c, "share": ok_c / max(1, a.samples), "seconds": t_c},
        "reasons": sorted({r for r in reasons if r})[:20],
    }
    print(json.dumps(report["validity"], indent=1))

    # Quality.
    pool = list(range(len(train)))
    if a.train_pool and a.train_pool < len(pool):
        pool = sorted(rng.sample(pool, a.train_pool))
    t0 = time.time()
    train_desc = train.conditions()[torch.tensor(pool)]
    t_pool = time.time() - t0
    rows = []
    t0 = time.time()
    dist = lambda info: [((matgraph.encode(m["render"]) - q) ** 2).sum().item() for m in info["materials"]]  # noqa: E731
    for j, p in enumerate(prompts):
        q = p["condition"].unsqueeze(0)  # the prompt's 128 px render, encoded
        d_all = ((train_desc - q) ** 2).sum(1)
        rand = torch.tensor(rng.sample(range(len(pool)), max(5, a.ranked)))
        seed = a.seed + 1000 * j  # independent samples for every prompt
        gen = dist(matgraph.generate_materials(p["render"], n=5, candidates=5, model=model, resolution=128, seed=seed,
                                               attempts=15, top_p=a.top_p, **gkw))
        gen_u = dist(matgraph.generate_materials(None, n=5, model=model, resolution=128, seed=seed, attempts=15,
                                                 top_p=a.top_p))
        row = {
            "prompt": p["id"],
            "generated_best_of_5": min(gen) if gen else None,
            "unconditional_best_of_5": min(gen_u) if gen_u else None,
            "random_best_of_5": d_all[rand[:5]].min().item(),
            "retrieval_nearest": d_all.min().item(),
        }
        if a.ranked:
            ranked = dist(matgraph.generate_materials(p["render"], n=5, candidates=a.ranked, model=model, resolution=128,
                                                      seed=seed + 1, attempts=3 * a.ranked, top_p=a.top_p, **gkw))
            row["generated_ranked_best_of_5"] = min(ranked) if ranked else None
            row["random_best_of_ranked"] = d_all[rand].min().item()
        rows.append(row)
    t_gen = time.time() - t0
    valid_rows = [r for r in rows if r["generated_best_of_5"] is not None]
    mean = lambda k: sum(r[k] for r in valid_rows) / max(1, len(valid_rows))  # noqa: E731
    report["quality"] = {
        "prompts": len(rows),
        "pool": len(pool),
        "pool_read_seconds": t_pool,
        "generate_seconds": t_gen,
        "mean_generated_best_of_5": mean("generated_best_of_5"),
        "mean_unconditional_best_of_5": mean("unconditional_best_of_5"),
        "mean_random_best_of_5": mean("random_best_of_5"),
        "mean_retrieval_nearest": mean("retrieval_nearest"),
        **({"ranked_candidates": a.ranked, "mean_generated_ranked_best_of_5": mean("generated_ranked_best_of_5"),
            "mean_random_best_of_ranked": mean("random_best_of_ranked"),
            "ranked_beats_random": sum(r["generated_ranked_best_of_5"] < r["random_best_of_ranked"] for r in valid_rows
                                       if r.get("generated_ranked_best_of_5") is not None) / max(1, len(valid_rows))}
           if a.ranked else {}),
        "generated_beats_random": sum(r["generated_best_of_5"] < r["random_best_of_5"] for r in valid_rows) / max(1, len(valid_rows)),
        "generated_beats_retrieval": sum(r["generated_best_of_5"] < r["retrieval_nearest"] for r in valid_rows) / max(1, len(valid_rows)),
        "rows": rows,
    }
    q = dict(report["quality"])
    q.pop("rows")
    print(json.dumps(q, indent=1))
    if a.out:
        with open(a.out, "w") as f:
            json.dump(report, f, indent=1)


if __name__ == "__main__":
    main()
