"""Makes the bundled photo-like prompt examples/prompts/bricks_photo.png.

Not a photograph (the repository ships no third-party images): a weathered brick wall from the
project's base graphs with its parameters moved away from the graph's own (3 % of their
ranges), rendered, then given what a phone photo adds: uneven exposure with vignetting,
a warm colour cast, a slight blur and sensor noise. The generator never saw this exact image.

    PYTHONPATH=build/python /usr/bin/python3 scripts/make_prompt.py
"""
import math
import os

import torch

import matgraph as mg

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main() -> None:
    g = mg.Graph.load(os.path.join(ROOT, "libmatgraph/data/base_graphs/brick_wall_weathered.json"))
    g = mg.perturb_parameters(g, 0.03, seed=42)
    maps = g.evaluate(res=512, seed=7)
    img = mg.render(maps, light_intensity=3300.0, camera_height=25.0)[0]  # 3 x H x W
    _, h, w = img.shape
    y, x = torch.meshgrid(torch.linspace(-1, 1, h), torch.linspace(-1, 1, w), indexing="ij")
    exposure = 1.08 - 0.22 * (x * 0.6 + y * 0.8) / math.sqrt(2)      # light falls off to one corner
    vignette = 1.0 - 0.28 * (x * x + y * y) / 2
    cast = torch.tensor([1.06, 1.0, 0.9]).view(3, 1, 1)              # warm white balance
    img = img * exposure * vignette * cast
    kernel = torch.tensor([[1.0, 2.0, 1.0], [2.0, 4.0, 2.0], [1.0, 2.0, 1.0]]) / 16
    img = torch.nn.functional.conv2d(img.unsqueeze(1), kernel.view(1, 1, 3, 3), padding=1).squeeze(1)
    gen = torch.Generator().manual_seed(3)
    img = img + 0.018 * torch.randn(img.shape, generator=gen)
    img = mg.resize_image(img.clamp(0, 1), 256)
    out = os.path.join(ROOT, "examples/prompts/bricks_photo.png")
    mg.write_image(out, img)
    print("wrote", out)


if __name__ == "__main__":
    main()
