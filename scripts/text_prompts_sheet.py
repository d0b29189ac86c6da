#!/usr/bin/env python3
"""A contact sheet of text prompts and the top-ranked generated material of each (the model card's
picture): for every prompt, `--candidates` usable graphs from the built-in model, ranked by the
learned encoder's text-render cosine; the first is shown, labelled with its prompt.

    PYTHONPATH=build/python python3 scripts/text_prompts_sheet.py OUT.png [--candidates 8] [--res 128]
        [--model DIR ...]   (several: one row of twelve per model, in order)
"""
import argparse
import sys

import matgraph as mg

PROMPTS = ["red brick wall", "oak planks", "white marble with grey veins", "rusted metal", "woven fabric",
           "grey concrete", "green ceramic tiles", "desert sand", "dark leather", "cobblestone pavement",
           "polished gold", "cracked dry mud"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("out")
    ap.add_argument("--candidates", type=int, default=8)
    ap.add_argument("--res", type=int, default=128)
    ap.add_argument("--model", action="append", default=None, help="model folder or 'default' (repeatable)")
    a = ap.parse_args()
    tiles, labels = [], []
    names = a.model or ["default"]
    for name in names:
        model = mg.Model.default() if name == "default" else mg.Model.load(name)
        for i, p in enumerate(PROMPTS):
            r = mg.generate_materials(text=p, n=1, candidates=a.candidates, resolution=a.res, seed=i, model=model)
            m = r["materials"][0]
            tiles.append(m["render"].unsqueeze(0))
            labels.append(p if len(names) == 1 else f"{p} ({names.index(name) + 1})")
            print(name, p, f"{m['embedding_similarity']:.3f}", flush=True)
    mg.write_image(a.out, mg.contact_sheet(tiles, columns=6 if len(names) == 1 else 12, labels=labels))
    return 0


if __name__ == "__main__":
    sys.exit(main())
