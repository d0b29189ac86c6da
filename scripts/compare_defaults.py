#!/usr/bin/env python3
"""Paired comparison of two generative models on a dataset's validation samples (topologies
never trained on), each conditioned through its own encoder, judged by the weight-free style loss
(matgraph.loss('default'): Gram matrices of a fixed random network) that neither model, encoder
nor ranking optimised, and by the texture descriptor's squared distance.

Image prompts: each chosen validation graph rendered at 128 px; every model samples exactly 5
graphs for it (matgraph.generate_materials with n = candidates = 5, the same seed for both, so
no ranking takes part); best and mean of the 5 against the prompt.
Text prompts (unless --skip-text): a caption of each chosen sample other than the first (which
names its graph); 5 text-conditioned samples per model, and 5 unconditional ones of the first
model, judged against the sample's own render.

    PYTHONPATH=build/python /usr/bin/python3 scripts/compare_defaults.py DATASET OLD NEW
        [--prompts 60] [--offset 0] [--skip-text] [--out report.json]

OLD, NEW: model folders, or `default` (the built-in model).
"""
import argparse
import json
import math
import sys

import torch

import matgraph as mg


def stats(diffs):
    d = torch.tensor(diffs, dtype=torch.float64)
    return {"mean": float(d.mean()), "se": float(d.std() / math.sqrt(len(d))) if len(d) > 1 else 0.0, "n": len(diffs)}


def scores(mats, target, target_desc):
    """(best, mean) of the style loss and of the descriptor distance of the first 5 materials."""
    if len(mats) < 5:
        return None
    renders = torch.stack([m["render"] for m in mats[:5]])
    style = [float(mg.loss("default", r.unsqueeze(0), target.unsqueeze(0))) for r in renders]
    desc = ((mg.encode(renders, "texture") - target_desc) ** 2).sum(1).tolist()
    return {"style": (min(style), sum(style) / 5), "descriptor": (min(desc), sum(desc) / 5)}


def compare(rows, a, b):
    """Paired differences b - a over the prompts both answered."""
    both = [(x, y) for x, y in zip(rows[a], rows[b]) if x is not None and y is not None]
    out = {}
    for judge in ("style", "descriptor"):
        out[judge] = {
            "best_of_5": stats([y[judge][0] - x[judge][0] for x, y in both]),
            "mean_of_5": stats([y[judge][1] - x[judge][1] for x, y in both]),
            "closer_share": sum(y[judge][0] < x[judge][0] for x, y in both) / max(1, len(both)),
        }
    return out


def means(rows):
    ok = [r for r in rows if r is not None]
    return {j: {"best_of_5": sum(r[j][0] for r in ok) / max(1, len(ok)),
                "mean_of_5": sum(r[j][1] for r in ok) / max(1, len(ok))} for j in ("style", "descriptor")} | {
        "answered": len(ok), "prompts": len(rows)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("data")
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--prompts", type=int, default=60, help="validation samples used (spread over the split)")
    ap.add_argument("--offset", type=int, default=0,
                    help="first validation sample of the spread (another offset: another set of prompts)")
    ap.add_argument("--skip-text", action="store_true")
    ap.add_argument("--out", default=None)
    a = ap.parse_args()
    models = {name: (mg.Model.default() if path == "default" else mg.Model.load(path))
              for name, path in (("old", a.old), ("new", a.new))}
    va = mg.Dataset(a.data, "val")
    caps = va.captions()
    step = max(1, len(va) // a.prompts)
    sel = list(range(a.offset % step, len(va), step))[: a.prompts]
    report = {"data": a.data, "old": a.old, "new": a.new, "prompts": len(sel), "offset": a.offset,
              "encoders": {k: m.encoder for k, m in models.items()},
              "judges": "style loss 'default' and squared texture-descriptor distance"}
    image_rows = {k: [] for k in models}
    text_rows = {k: [] for k in models} | {"unconditional": []}
    for n, i in enumerate(sel):
        s = va[i]
        target = mg.render(mg.evaluate_batch([s["graph"]], res=128))[0]
        target_desc = mg.encode(target.unsqueeze(0), "texture")
        for k, m in models.items():
            r = mg.generate_materials(target, model=m, n=5, candidates=5, resolution=128, seed=1000 + i)
            image_rows[k].append(scores(r["materials"], target, target_desc))
        line = f"prompt {n + 1}/{len(sel)} image: " + ", ".join(
            f"{k} {v[-1]['style'][0]:.3f}" if v[-1] else f"{k} -" for k, v in image_rows.items())
        if not a.skip_text:
            text = caps[i][1] if len(caps[i]) > 1 else caps[i][0]
            for k, m in models.items():
                r = mg.generate_materials(text=text, model=m, n=5, candidates=5, resolution=128, seed=2000 + i)
                text_rows[k].append(scores(r["materials"], target, target_desc))
            u = mg.generate_materials(None, model=models["old"], n=5, candidates=5, resolution=128, seed=2000 + i)
            text_rows["unconditional"].append(scores(u["materials"], target, target_desc))
            line += f"; text {text!r}: " + ", ".join(
                f"{k} {v[-1]['style'][0]:.3f}" if v[-1] else f"{k} -" for k, v in text_rows.items())
        print(line, flush=True)
    report["image"] = {"old": means(image_rows["old"]), "new": means(image_rows["new"]),
                       "new - old": compare(image_rows, "old", "new")}
    if not a.skip_text:
        report["text"] = {k: means(v) for k, v in text_rows.items()} | {
            "new - old": compare(text_rows, "old", "new"),
            "old - unconditional": compare(text_rows, "unconditional", "old"),
            "new - unconditional": compare(text_rows, "unconditional", "new")}
    print(json.dumps({k: v for k, v in report.items() if k in ("image", "text")}, indent=1))
    if a.out:
        with open(a.out, "w") as f:
            json.dump(report, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
