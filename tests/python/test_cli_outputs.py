"""Every command that writes a render writes it in colour, equal (to 8-bit rounding) to the render that
`matgraph render` makes of the graph written beside it, and every contact-sheet tile is the picture its
results file says it shows. (`generate` once wrote every NN/render.png as a grey image of the red
channel; no test compared a written render with anything.)"""

import json
import pathlib
import subprocess

import pytest
import torch

import matgraph

REPO = pathlib.Path(__file__).resolve().parents[2]
EIGHT_BIT = 1.0 / 255 + 1e-6


def run(cli, *args):
    result = subprocess.run([str(cli), *map(str, args)], capture_output=True, text=True)
    assert result.returncode == 0, f"matgraph {' '.join(map(str, args))} failed:\n{result.stdout}\n{result.stderr}"
    return result


def png_kind(path):
    """(bit depth, colour type) from the PNG header: colour type 0 grey, 2 RGB, 4 grey+alpha, 6 RGBA."""
    head = pathlib.Path(path).read_bytes()[:26]
    assert head[:8] == b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG"
    return head[24], head[25]


def rendered_by_cli(cli, source, res, tmp_path, *extra):
    out = tmp_path / f"rerender_{abs(hash((str(source), res)))}"
    run(cli, "render", source, "-o", out, "--res", res, *extra)
    return matgraph.read_image(out / "render.png")


def check_material_folder(cli, folder, res, tmp_path):
    """The folder's render.png is an 8-bit RGB image equal to `matgraph render` of its graph.json."""
    folder = pathlib.Path(folder)
    for name in ("render.png", "basecolor.png", "normal.png"):
        assert png_kind(folder / name) == (8, 2), f"{folder / name} is not 8-bit RGB"
    written = matgraph.read_image(folder / "render.png")
    assert written.shape == (3, res, res)
    again = rendered_by_cli(cli, folder / "graph.json", res, tmp_path)
    diff = (written - again).abs().max().item()
    assert diff <= EIGHT_BIT, f"{folder}/render.png differs from the render of its graph.json by {diff}"
    return written


def sheet_tile(sheet, tile):
    return sheet[:, tile["y"] : tile["y"] + tile["size"], tile["x"] : tile["x"] + tile["size"]]


def check_sheet_tile(sheet, tile, picture, what):
    crop = sheet_tile(sheet, tile)
    picture = matgraph.resize_image(picture[:3], tile["size"])
    diff = (crop - picture).abs().max().item()
    assert diff <= EIGHT_BIT, f"contact-sheet tile {tile['label']!r} is not {what} (max difference {diff})"


@pytest.mark.parametrize(
    "args,res",
    [
        ((), 64),
        (("--image", REPO / "examples" / "prompts" / "bricks_photo.png"), 64),
        (("--image", REPO / "examples" / "prompts" / "bricks_photo.png"), 128),  # renders kept from the ranking pass
        (("--text", "weathered red bricks"), 64),
    ],
    ids=["unconditional", "image", "image-rank-res", "text"],
)
def test_generate_writes_colour_renders_of_its_graphs(cli, tmp_path, args, res):
    out = tmp_path / "gen"
    run(cli, "generate", "-n", 3, "--res", res, "--seed", 3, "-q", "-o", out, *args)
    results = json.loads((out / "results.json").read_text())
    assert len(results["materials"]) == 3
    renders = {}
    for m in results["materials"]:
        renders[f"{m['folder']}/render.png"] = check_material_folder(cli, out / m["folder"], res, tmp_path)
    sheet = matgraph.read_image(out / "contact_sheet.png")
    tiles = results["contact_sheet"]["tiles"]
    assert len(tiles) == 3 + (1 if args else 0)
    for tile in tiles:
        if tile["shows"] in renders:
            check_sheet_tile(sheet, tile, renders[tile["shows"]], f"the render of {tile['shows']}")
        elif args[0] == "--text":
            assert tile["label"] == "text prompt" and tile["shows"] == "results.json#text"
            assert results["text"] == args[1] and results["rank"] == "embedding"
        else:
            assert tile["label"] == "prompt" and pathlib.Path(tile["shows"]) == args[1]
            check_sheet_tile(sheet, tile, matgraph.read_image(tile["shows"]), "the prompt")


def test_render_writes_its_graph_beside_a_colour_render(cli, tmp_path):
    out = tmp_path / "bricks"
    run(cli, "render", REPO / "examples" / "graphs" / "bricks.json", "-o", out, "--res", 64)
    assert (out / "graph.json").is_file()
    check_material_folder(cli, out, 64, tmp_path)


def test_optimize_writes_a_colour_render_and_a_true_comparison(cli, tmp_path):
    out = tmp_path / "fit"
    graph = REPO / "examples" / "graphs" / "wood.json"
    run(cli, "optimize", graph, "--target", REPO / "examples" / "images" / "wood_target.png",
        "--steps", 3, "--res", 64, "--search-rounds", 0, "-q", "-o", out)
    after = check_material_folder(cli, out, 64, tmp_path)
    report = json.loads((out / "report.json").read_text())
    sheet = matgraph.read_image(out / report["comparison"]["file"])
    tiles = {t["shows"]: t for t in report["comparison"]["tiles"]}
    check_sheet_tile(sheet, tiles["render.png"], after, "the fitted render")
    check_sheet_tile(sheet, tiles[str(graph)], rendered_by_cli(cli, graph, 64, tmp_path), "the render of the start graph")


def test_corpus_sheet_tiles_are_the_renders_of_their_files(cli, tmp_path):
    out = tmp_path / "report"
    run(cli, "corpus", REPO / "tests" / "data" / "sbs", "-o", out, "--res", 32)
    report = json.loads((out / "report.json").read_text())
    sheet = matgraph.read_image(out / "contact_sheet.png")
    tiles = report["contact_sheet"]["tiles"]
    assert tiles, "the test files include graphs that render"
    for tile in tiles:
        sbs = pathlib.Path(tile["shows"])
        assert png_kind(out / "renders" / (sbs.stem + ".png")) == (8, 2)
        expected = rendered_by_cli(cli, sbs, 32, tmp_path, "--lenient")
        check_sheet_tile(sheet, tile, expected, f"the render of {sbs.name}")
        written = matgraph.read_image(out / "renders" / (sbs.stem + ".png"))
        assert (written - expected).abs().max().item() <= EIGHT_BIT


def test_dataset_stats_sheet_tiles_are_the_samples_they_name(cli, tmp_path):
    data = tmp_path / "ds"
    run(cli, "dataset", "build", "--sources", REPO / "examples" / "graphs", "--out", data, "--variations", 2,
        "--res", 32, "--image-res", 16, "-q")
    run(cli, "dataset", "stats", data, "--sheet", 5, "--recall-max", 0)
    stats = json.loads((data / "stats" / "stats.json").read_text())
    sheet = matgraph.read_image(data / "stats" / stats["contact_sheet"]["file"])
    tiles = stats["contact_sheet"]["tiles"]
    assert len(tiles) == 5
    samples = matgraph.Dataset(data, split="all")
    for tile in tiles:
        index = int(tile["shows"].removeprefix("sample "))
        sample = samples[index]
        assert tile["label"] == sample["base_id"][:20]
        check_sheet_tile(sheet, tile, sample["image"], f"dataset sample {index}")


def test_save_material_writes_an_unbatched_render_in_colour(tmp_path):
    g = matgraph.Graph.load(REPO / "examples" / "graphs" / "rusted_metal.json")
    maps = g.evaluate(32)
    img = matgraph.render(maps)[0]  # 3 x R x R
    files = matgraph.save_material(tmp_path / "m", maps, img, graph=g)
    assert pathlib.Path(files[0]).name == "graph.json"
    assert png_kind(tmp_path / "m" / "render.png") == (8, 2)
    assert torch.allclose(matgraph.read_image(tmp_path / "m" / "render.png"), img, atol=EIGHT_BIT)
    with pytest.raises(matgraph.IoError, match="render must be"):
        matgraph.save_material(tmp_path / "bad", maps, img[:1])
