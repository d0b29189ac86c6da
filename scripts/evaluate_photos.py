#!/usr/bin/env python3
"""Real photographs as image prompts, two models side by side (docs/model-card.md, "Real
photographs"). For every photograph of scripts/photo_prompts.tsv found in PHOTOS (fetched by
scripts/fetch_photo_prompts.sh): its repeating unit tiled as the table says, then each model's
`matgraph generate` (default ranking, the same seed and candidate count for both); one sheet row
per photograph: the photograph, then each model's top 3. Whether the top-ranked graph shows the
photograph's kind of material is judged by eye from the sheets and recorded beside the report.

    PYTHONPATH=build/python /usr/bin/python3 scripts/evaluate_photos.py PHOTOS OLD NEW --out DIR
        [--candidates 30] [--seed 0]

OLD, NEW: model folders, or `default`. Writes DIR/photos.png (every row), DIR/photos_top1.png (the
photograph and each model's first, two photographs a row, 96 px) and DIR/photos.json.
"""
import argparse
import json
import os
import sys
import time

import torch

import matgraph as mg


def read_table(path):
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            pkg, inner, name, kind, tiles = line.rstrip("\n").split("\t")
            rows.append({"package": pkg, "path": inner, "name": name, "kind": kind, "tiles": int(tiles)})
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("photos")
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--out", required=True)
    ap.add_argument("--candidates", type=int, default=30)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--table", default=os.path.join(os.path.dirname(__file__), "photo_prompts.tsv"))
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    models = {k: (mg.Model.default() if p == "default" else mg.Model.load(p)) for k, p in (("old", a.old), ("new", a.new))}
    tiles, labels, report = [], [], {"old": a.old, "new": a.new, "candidates": a.candidates, "seed": a.seed,
                                     "photos": []}
    for row in read_table(a.table):
        path = os.path.join(a.photos, row["name"] + ".jpg")
        if not os.path.exists(path):
            print(f"evaluate_photos: {path} missing, skipped", file=sys.stderr)
            continue
        img = mg.read_image(path)[:3]
        k = row["tiles"]
        img = img.repeat(1, k, k)
        prompt = mg.prepare_target(img, 256)
        tiles.append(mg.prepare_target(img, 128))
        labels.append(f"{row['name']} ({row['kind']})")
        entry = dict(row)
        for name, m in models.items():
            t0 = time.time()
            r = mg.generate_materials(prompt, model=m, n=3, candidates=a.candidates, resolution=128, seed=a.seed)
            mats = r["materials"]
            for j in range(3):
                tiles.append(mats[j]["render"] if j < len(mats) else torch.zeros(3, 128, 128))
                labels.append(f"{name} {j + 1}")
            entry[name] = {"rank": r["rank"], "seconds": time.time() - t0,
                           "top": [{"sample": g["sample"], "distance": g["distance"]} for g in mats[:3]]}
            if mats:
                mats[0]["graph"].save(os.path.join(a.out, f"{row['name']}_{name}_top.json"))
        report["photos"].append(entry)
        print(f"{row['name']}: done", flush=True)
    with open(os.path.join(a.out, "photos.json"), "w") as f:
        json.dump(report, f, indent=1)
    mg.write_image(os.path.join(a.out, "photos.png"), mg.contact_sheet(tiles, 7, labels=labels))
    small = lambda t: torch.nn.functional.interpolate(t.reshape(1, 3, t.shape[-2], t.shape[-1]), size=(96, 96),
                                                      mode="area")[0]
    top1 = [j for i in range(0, len(tiles), 7) for j in (i, i + 1, i + 4)]
    mg.write_image(os.path.join(a.out, "photos_top1.png"),
                   mg.contact_sheet([small(tiles[j]) for j in top1], 6, labels=[labels[j] for j in top1]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
