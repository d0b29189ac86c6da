#!/usr/bin/env python3
"""Paired comparisons of prompt handling on a dataset's validation samples (topologies never
trained on), judged by the weight-free style loss (matgraph.loss('default'): Gram matrices of a
fixed random network), which neither the ranking nor the encoder optimised.

Image prompts (each validation render, 128 px): one pool of `--candidates` generated graphs per
prompt (same seed for every ranking), then its top 5 under each ranking -- condition-vector
distance ('descriptor', today's), learned-embedding cosine ('embedding'), both ('combined') --
scored by the best and the mean style loss of the 5 against the prompt.

Text prompts (a caption of each validation sample other than the one that names its graph):
  - text through the prior, the pool ranked by text-render embedding cosine, top 5;
  - unconditional sampling, the pool ranked by text-render embedding cosine, top 5 (no prior);
  - unconditional sampling, 5 samples (no text at all);
each scored against the sample's own render.

    PYTHONPATH=build/python python3 scripts/evaluate_prompts.py DATASET [--prompts N] [--out FILE.json]
"""
import argparse
import json
import math
import sys

import torch

import matgraph as mg


def stats(diffs):
    d = torch.tensor(diffs, dtype=torch.float64)
    return {"mean": float(d.mean()), "se": float(d.std() / math.sqrt(len(d))) if len(d) > 1 else 0.0,
            "n": len(diffs)}


def style(render, target):
    return float(mg.loss("default", render.unsqueeze(0), target.unsqueeze(0)))


def top5_scores(mats, order_key, target):
    ranked = sorted(mats, key=order_key)[:5]
    s = [style(m["render"], target) for m in ranked]
    return min(s), sum(s) / len(s)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("data")
    ap.add_argument("--prompts", type=int, default=40, help="validation samples used (spread over the split)")
    ap.add_argument("--candidates", type=int, default=15)
    ap.add_argument("--skip-text", action="store_true")
    ap.add_argument("--skip-image", action="store_true")
    ap.add_argument("--out", default=None)
    a = ap.parse_args()
    va = mg.Dataset(a.data, "val")
    imgs = va.images()
    caps = va.captions()
    step = max(1, len(va) // a.prompts)
    sel = list(range(0, len(va), step))[: a.prompts]
    K = a.candidates
    report = {"data": a.data, "prompts": len(sel), "candidates": K, "judge": "style loss 'default'"}
    if not a.skip_image:
        rows = {"descriptor": [], "embedding": [], "combined": []}
        for n, i in enumerate(sel):
            target = imgs[i].float() / 255.0
            r = mg.generate_materials(target, n=K, candidates=K, resolution=128, seed=1000 + i, rank="combined")
            mats = r["materials"]
            if len(mats) < 5:
                continue
            rows["descriptor"].append(top5_scores(mats, lambda m: m["descriptor_distance"], target))
            rows["embedding"].append(top5_scores(mats, lambda m: -m["embedding_similarity"], target))
            rows["combined"].append(top5_scores(mats, lambda m: m["distance"], target))
            print(f"image prompt {n + 1}/{len(sel)}: best of 5 " +
                  ", ".join(f"{k} {v[-1][0]:.3f}" for k, v in rows.items()), flush=True)
        out = {}
        for k, v in rows.items():
            out[k] = {"best_of_5": stats([x[0] for x in v]), "mean_of_5": stats([x[1] for x in v])}
        for k in ("embedding", "combined"):
            out[f"{k} - descriptor"] = {
                "best_of_5": stats([e[0] - d[0] for e, d in zip(rows[k], rows["descriptor"])]),
                "mean_of_5": stats([e[1] - d[1] for e, d in zip(rows[k], rows["descriptor"])]),
                "closer_share": sum(e[0] < d[0] for e, d in zip(rows[k], rows["descriptor"])) / max(1, len(rows[k])),
            }
        report["image"] = out
        print(json.dumps(out, indent=1))
    if not a.skip_text:
        rows = {"prior + embedding rank": [], "unconditional + embedding rank": [], "unconditional": []}
        for n, i in enumerate(sel):
            target = imgs[i].float() / 255.0
            text = caps[i][1] if len(caps[i]) > 1 else caps[i][0]
            t = mg.encode_text(text)
            r = mg.generate_materials(text=text, n=K, candidates=K, resolution=128, seed=2000 + i, rank="embedding")
            u = mg.generate_materials(None, n=K, candidates=K, resolution=128, seed=2000 + i)["materials"]
            if len(r["materials"]) < 5 or len(u) < 5:
                continue
            rows["prior + embedding rank"].append(top5_scores(r["materials"], lambda m: m["distance"], target))
            emb = mg.cosine_similarities(t, mg.encode(torch.stack([m["render"] for m in u]), "learned"))[0]
            for m, s in zip(u, emb.tolist()):
                m["sim"] = s
            rows["unconditional + embedding rank"].append(top5_scores(u, lambda m: -m["sim"], target))
            s5 = [style(m["render"], target) for m in u[:5]]
            rows["unconditional"].append((min(s5), sum(s5) / 5))
            print(f"text prompt {n + 1}/{len(sel)} {text!r}: best of 5 " +
                  ", ".join(f"{k} {v[-1][0]:.3f}" for k, v in rows.items()), flush=True)
        out = {}
        for k, v in rows.items():
            out[k] = {"best_of_5": stats([x[0] for x in v]), "mean_of_5": stats([x[1] for x in v])}
        base = rows["unconditional"]
        for k in ("prior + embedding rank", "unconditional + embedding rank"):
            out[f"{k} - unconditional"] = {
                "best_of_5": stats([e[0] - d[0] for e, d in zip(rows[k], base)]),
                "mean_of_5": stats([e[1] - d[1] for e, d in zip(rows[k], base)]),
                "closer_share": sum(e[0] < d[0] for e, d in zip(rows[k], base)) / max(1, len(base)),
            }
        out["prior - no prior (both embedding-ranked)"] = {
            "best_of_5": stats([e[0] - d[0] for e, d in zip(rows["prior + embedding rank"],
                                                             rows["unconditional + embedding rank"])])}
        report["text"] = out
        print(json.dumps(out, indent=1))
    if a.out:
        with open(a.out, "w") as f:
            json.dump(report, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
