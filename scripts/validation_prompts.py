"""Validation prompts shared by evaluate_generation.py and diagnose_generation.py."""
import random


def validation_prompts(val, count: int, per_topology: int, rng: random.Random) -> list:
    """Up to `per_topology` samples of the validation split per (base graph, variant), in a shuffled
    order, at most `count`."""
    seen, prompts = {}, []
    order = list(range(len(val)))
    rng.shuffle(order)
    for i in order:
        s = val[i]
        key = (s["base_id"], s["variant"])
        if seen.get(key, 0) >= per_topology:
            continue
        seen[key] = seen.get(key, 0) + 1
        prompts.append(s)
        if len(prompts) >= count:
            break
    return prompts
