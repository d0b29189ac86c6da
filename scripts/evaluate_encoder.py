#!/usr/bin/env python3
"""Judges a condition encoder on a dataset's validation topologies (never trained on).

For the learned encoder (its weights: --weights, else the built-in ones) and the weight-free
`texture` descriptor, side by side:
  - image -> image: each validation render's nearest training renders; category precision@1 and @5
    (share of the 5 nearest whose base graph has the query's category), with standard errors;
  - text -> image (learned only): each validation sample's captions (all but the first, which
    names the graph) against the training renders, the same precisions; and against the
    validation renders, recall@1 of the sample's own base graph;
  - robustness: image -> image precision@1 again with each photo-like change applied to the
    queries (crop, rotation, flip, light, colour, gamma, blur, noise, JPEG, vignetting), and the
    mean cosine / relative distance between a query's vector before and after the change.

    PYTHONPATH=build/python python3 scripts/evaluate_encoder.py DATASET [--weights W] [--out FILE.json]
"""
import argparse
import json
import math
import os
import sys
import tempfile

import torch

import matgraph as mg


def categories(ds_dir):
    m = json.load(open(os.path.join(ds_dir, "manifest.json")))
    return {u["base_id"]: u.get("category", "other") for u in m["units"]}


def mean_se(values):
    v = torch.tensor(values, dtype=torch.float64)
    if len(v) < 2:
        return float(v.mean()), 0.0
    return float(v.mean()), float(v.std() / math.sqrt(len(v)))


def precisions(sim, query_cats, key_cats, larger_is_closer=True):
    """Category precision@1 and @5 of each query row against the key columns."""
    k = min(5, sim.shape[1])
    idx = sim.topk(k, dim=1, largest=larger_is_closer).indices
    p1, p5 = [], []
    for q in range(sim.shape[0]):
        hits = [key_cats[int(j)] == query_cats[q] for j in idx[q]]
        p1.append(1.0 if hits[0] else 0.0)
        p5.append(sum(hits) / len(hits))
    return p1, p5


def encode_batched(images, encoder, weights):
    out = []
    for s in range(0, images.shape[0], 64):
        x = images[s:s + 64].float() / 255.0 if images.dtype == torch.uint8 else images[s:s + 64]
        out.append(mg.encode(x, encoder, weights) if encoder == "learned" else mg.encode(x, encoder))
    return torch.cat(out, 0)


def similarity(q, k, encoder):
    if encoder == "learned":
        return mg.cosine_similarities(q, k)
    return -mg.descriptor_distances(q, k) if hasattr(mg, "descriptor_distances") else -torch.cdist(q, k).pow(2)


def jpeg(x, quality_dir):
    out = []
    for i in range(x.shape[0]):
        path = os.path.join(quality_dir, f"q{i}.jpg")
        mg.write_image(path, x[i])
        out.append(mg.read_image(path)[:3])
    return torch.stack(out)


def changes(gen):
    """Photo-like changes of a batch B x 3 x S x S in [0, 1]: name -> function."""
    def crop(x):
        s = x.shape[-1]
        c = int(s * 0.5)
        o = (s - c) // 2
        return mg.resize_image(x[:, :, o:o + c, o:o + c].contiguous(), s)

    def light(x):
        s = x.shape[-1]
        t = torch.linspace(-1, 1, s)
        ramp = (1 + 0.4 * t.view(1, s)).clamp_min(0.2)
        return (x.pow(2.2) * ramp * 0.7).clamp(0, 1).pow(1 / 2.2)

    def colour(x):
        grey = (x * torch.tensor([0.2126, 0.7152, 0.0722]).view(1, 3, 1, 1)).sum(1, keepdim=True)
        y = grey + (x - grey) * 0.6
        return (y * torch.tensor([1.1, 1.0, 0.88]).view(1, 3, 1, 1)).clamp(0, 1)

    def blur(x):
        k = torch.tensor([1.0, 4.0, 6.0, 4.0, 1.0]) / 16
        w = (k.view(5, 1) * k.view(1, 5)).view(1, 1, 5, 5).repeat(3, 1, 1, 1)
        return torch.nn.functional.conv2d(torch.nn.functional.pad(x, (2, 2, 2, 2), mode="replicate"), w, groups=3)

    def noise(x):
        return (x + 0.04 * torch.randn(x.shape, generator=gen)).clamp(0, 1)

    def vignette(x):
        s = x.shape[-1]
        t = torch.linspace(-1, 1, s)
        r2 = t.view(1, s) ** 2 + t.view(s, 1) ** 2
        return x * (1 - 0.35 * r2)

    tmp = tempfile.mkdtemp()
    return {
        "crop 50 %": crop,
        "rotation 90": lambda x: torch.rot90(x, 1, (2, 3)),
        "flip": lambda x: x.flip(3),
        "light (dimmer, gradient)": light,
        "colour (saturation, white balance)": colour,
        "gamma 1.3": lambda x: x.clamp(0, 1).pow(1.3),
        "blur": blur,
        "noise 0.04": noise,
        "jpeg": lambda x: jpeg(x, tmp),
        "vignetting": vignette,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("data")
    ap.add_argument("--weights", default=None, help="learned encoder weights (default: built in)")
    ap.add_argument("--max-val", type=int, default=600, help="validation samples used at most")
    ap.add_argument("--encoders", default="texture,learned", help="comma-separated")
    ap.add_argument("--no-robustness", action="store_true")
    ap.add_argument("--out", default=None)
    a = ap.parse_args()
    torch.manual_seed(0)
    gen = torch.Generator().manual_seed(0)
    cats = categories(a.data)
    tr, va = mg.Dataset(a.data, "train"), mg.Dataset(a.data, "val")
    tr_img, va_img = tr.images(), va.images()
    tr_cat = [cats.get(b, "other") for b in tr.base_ids()]
    va_base = va.base_ids()
    va_cat = [cats.get(b, "other") for b in va_base]
    step = max(1, len(va_cat) // a.max_val)
    sel = list(range(0, len(va_cat), step))[: a.max_val]
    va_img = va_img[sel]
    va_cat = [va_cat[i] for i in sel]
    va_base = [va_base[i] for i in sel]
    caps = va.captions()
    caps = [caps[i] for i in sel]
    report = {"data": a.data, "train_samples": len(tr_cat), "val_samples": len(sel),
              "val_categories": sorted(set(va_cat)), "encoders": {}}
    base_queries = va_img.float() / 255.0
    for enc in a.encoders.split(","):
        keys = encode_batched(tr_img, enc, a.weights)
        q = encode_batched(base_queries, enc, a.weights)
        p1, p5 = precisions(similarity(q, keys, enc), va_cat, tr_cat)
        r = {"image_image_p1": mean_se(p1), "image_image_p5": mean_se(p5), "robustness": {}}
        for name, f in ({} if a.no_robustness else changes(gen)).items():
            qc = encode_batched(f(base_queries).contiguous(), enc, a.weights)
            c1, _ = precisions(similarity(qc, keys, enc), va_cat, tr_cat)
            if enc == "learned":
                drift = float(torch.nn.functional.cosine_similarity(q, qc).mean())
            else:
                drift = float(((q - qc).norm(dim=1) / q.norm(dim=1).clamp_min(1e-9)).mean())
            r["robustness"][name] = {"image_image_p1": mean_se(c1),
                                     ("mean_cosine" if enc == "learned" else "relative_change"): drift}
        if enc == "learned":
            texts, tcat, tbase = [], [], []
            for c, cat, b in zip(caps, va_cat, va_base):
                for t in c[1:]:
                    texts.append(t)
                    tcat.append(cat)
                    tbase.append(b)
            if texts:
                tq = torch.cat([mg.encode_text(texts[s:s + 256], a.weights) for s in range(0, len(texts), 256)])
                t1, t5 = precisions(mg.cosine_similarities(tq, keys), tcat, tr_cat)
                r["text_image_p1"], r["text_image_p5"] = mean_se(t1), mean_se(t5)
                own = mg.cosine_similarities(tq, q).argmax(1)
                r["text_val_recall1_base"] = mean_se([1.0 if va_base[int(j)] == b else 0.0 for j, b in zip(own, tbase)])
                r["text_queries"] = len(texts)
        report["encoders"][enc] = r
        print(f"{enc}: image->image P@1 {r['image_image_p1'][0]:.3f} ± {r['image_image_p1'][1]:.3f}, "
              f"P@5 {r['image_image_p5'][0]:.3f} ± {r['image_image_p5'][1]:.3f}", flush=True)
        if "text_image_p1" in r:
            print(f"{enc}: text->image P@1 {r['text_image_p1'][0]:.3f} ± {r['text_image_p1'][1]:.3f}, "
                  f"P@5 {r['text_image_p5'][0]:.3f}; own base among val renders {r['text_val_recall1_base'][0]:.3f}")
        for name, v in r["robustness"].items():
            print(f"    {name:36s} P@1 {v['image_image_p1'][0]:.3f}  "
                  + ", ".join(f"{k} {x:.3f}" for k, x in v.items() if k != "image_image_p1"))
    if a.out:
        with open(a.out, "w") as f:
            json.dump(report, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
