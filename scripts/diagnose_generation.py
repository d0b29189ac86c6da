"""Which stage limits generation quality: structures (nodes, edges) or parameters.

For validation prompts (as in evaluate_generation.py), the best of 5 samples by squared descriptor
distance (128 px renders) when the sampler keeps part of a known graph (matgraph.sample prefix=):
  own_struct        the prompt's own structure (unseen topology), parameters sampled
  nn_struct         the nearest training sample's structure, parameters sampled
  nn_struct_uncond  the same without the condition (how much the parameter model reads it)
  nn_nodes          the nearest training sample's nodes, edges and parameters sampled
  rand_struct       a random training sample's structure, parameters sampled
  full              everything sampled
  nn                the nearest training sample itself (retrieval)
docs/model-card.md (Quality) records a run.

    PYTHONPATH=build/python /usr/bin/python3 scripts/diagnose_generation.py DATASET [--model DIR]
        [--prompts 42] [--guidance W]
"""
import argparse
import random

import matgraph as mg
from validation_prompts import validation_prompts


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("dataset")
    ap.add_argument("--model", default=None)
    ap.add_argument("--prompts", type=int, default=42)
    ap.add_argument("--guidance", type=float, default=1.0)
    ap.add_argument("--seed", type=int, default=0)
    a = ap.parse_args()
    model = mg.Model.load(a.model) if a.model else mg.Model.default()
    train, val = mg.Dataset(a.dataset, "train"), mg.Dataset(a.dataset, "val")
    rng = random.Random(a.seed)
    prompts = validation_prompts(val, a.prompts, 3, rng)
    tc = train.conditions()

    def best(graphs, q):
        d = []
        for g in graphs:
            if g is None:
                continue
            try:
                d.append(((mg.encode(mg.render(mg.evaluate_batch([g], res=128))) - q) ** 2).sum().item())
            except mg.Error:
                pass
        return min(d) if d else None

    names = ("own_struct", "nn_struct", "nn_struct_uncond", "nn_nodes", "rand_struct", "full", "nn")
    res = {k: [] for k in names}
    for j, p in enumerate(prompts):
        q = p["condition"].unsqueeze(0)
        d_all = ((tc - q) ** 2).sum(1)
        nn = train[int(d_all.argmin())]
        rs = train[rng.randrange(len(train))]
        res["nn"].append(d_all.min().item())
        for name, c, pre, keep in (("own_struct", q, p["graph"], "structure"), ("nn_struct", q, nn["graph"], "structure"),
                                   ("nn_struct_uncond", None, nn["graph"], "structure"),
                                   ("nn_nodes", q, nn["graph"], "nodes"), ("rand_struct", q, rs["graph"], "structure"),
                                   ("full", q, None, "structure")):
            try:
                gs, _ = mg.sample(c, n=5, model=model, seed=a.seed + 100 + j, prefix=pre, keep=keep,
                                  guidance=a.guidance if c is not None else 1.0)
                res[name].append(best(gs, q))
            except mg.ValidationError:  # the prompt's graph uses a type outside the vocabulary
                res[name].append(None)
    for k in names:
        v = [x for x in res[k] if x is not None]
        print(f"{k:<18} mean best of 5 {sum(v) / max(1, len(v)):7.3f}  prompts {len(v)}")


if __name__ == "__main__":
    main()
