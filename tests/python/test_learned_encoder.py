"""The learned image-text encoder from Python: text embeddings, the prior, prompt errors, text
prompts in generate, and encoder training on a small dataset."""
import json
import pathlib
import subprocess

import pytest
import torch

import matgraph

REPO = pathlib.Path(__file__).resolve().parents[2]


def builtin():
    try:
        matgraph.encode_text("bricks")
        return True
    except matgraph.ModelError:
        return False


needs_builtin = pytest.mark.skipif(not builtin(), reason="built without the learned encoder's weights")


def test_prompt_words_and_bad_prompts():
    assert matgraph.prompt_words("Rusted METAL, worn!") == ["rusted", "metal", "worn"]
    for bad in ["", "   ", "?!", "a\x00b"]:
        with pytest.raises(matgraph.EvalError):
            matgraph.prompt_words(bad)


@needs_builtin
def test_text_and_image_embeddings_share_a_space():
    t = matgraph.encode_text(["red brick wall", "wood grain"])
    assert t.shape == (2, 256) and t.dtype == torch.float32
    assert torch.allclose(t.norm(dim=1), torch.ones(2), atol=1e-4)
    img = matgraph.render(matgraph.Graph.load(REPO / "examples" / "graphs" / "bricks.json").evaluate(res=128))
    e = matgraph.encode(img, "learned")
    s = matgraph.cosine_similarities(t, e)
    assert s[0, 0] > s[1, 0]  # the bricks render is closer to "red brick wall" than to "wood grain"
    assert matgraph.prior("bricks").shape == (1, 300)
    with pytest.raises(matgraph.EvalError):
        matgraph.encode_text("   ")
    with pytest.raises(matgraph.ModelError):
        matgraph.prior("bricks", target="clip")


@needs_builtin
def test_generate_from_text():
    r = matgraph.generate_materials(text="white marble with grey veins", n=2, candidates=3, resolution=32, batch=3)
    assert r["rank"] == "embedding"
    assert len(r["materials"]) == 2
    sims = [m["embedding_similarity"] for m in r["materials"]]
    assert sims == sorted(sims, reverse=True)
    assert r["condition"].shape == (1, matgraph.Model.default().condition_dim)
    with pytest.raises(matgraph.EvalError):
        matgraph.generate(text="", n=1)
    with pytest.raises(matgraph.Error):
        matgraph.generate(text="bricks", n=1, rank="nearest")


def test_train_encoder_small(tmp_path):
    ds = tmp_path / "ds"
    matgraph.build_dataset([REPO / "examples" / "graphs"], ds, variations=3, res=32, image_res=32, jobs=1,
                           val_fraction=0.3)
    d = matgraph.Dataset(ds, "train")
    caps = d.captions()
    assert len(caps) == len(d) and all(len(c) >= 2 for c in caps)
    assert d.images().shape[0] == len(d)
    seen = []
    r = matgraph.train_encoder(ds, tmp_path / "enc", steps=3, batch=8, image_size=32, validations=1,
                               progress=lambda p: seen.append(p["step"]))
    assert seen == [1, 2, 3] and r["steps"] == 3 and not r["cancelled"]
    e = matgraph.encode(d.images()[:2].float() / 255, "learned", weights=r["weights"])
    assert e.shape == (2, 256)


@needs_builtin
def test_cli_encoder_train_and_retrieve(cli, tmp_path):
    ds = tmp_path / "ds"
    matgraph.build_dataset([REPO / "examples" / "graphs"], ds, variations=3, res=32, image_res=32, jobs=1,
                           val_fraction=0.3)
    enc = tmp_path / "enc"
    subprocess.run([str(cli), "encoder", "train", "--data", str(ds), "-o", str(enc), "--steps", "2", "--batch", "8",
                    "--image-size", "32", "-q"], check=True, capture_output=True)
    assert (enc / "weights.safetensors").is_file() and (enc / "train_log.csv").is_file()
    out = tmp_path / "nearest"
    subprocess.run([str(cli), "retrieve", "--text", "red bricks", "--data", str(ds), "-n", "2", "--res", "32",
                    "-o", str(out)], check=True, capture_output=True)
    r = json.loads((out / "results.json").read_text())
    assert [s["rank"] for s in r["samples"]] == [1, 2]
    assert r["samples"][0]["similarity"] >= r["samples"][1]["similarity"]
    assert (out / "01" / "graph.json").is_file() and (out / "contact_sheet.png").is_file()
    assert (ds / "embeddings").is_dir()
    # A bad prompt is one clear error line, nothing written.
    bad = subprocess.run([str(cli), "retrieve", "--text", " ", "--data", str(ds), "-o", str(tmp_path / "b")],
                         capture_output=True, text=True)
    assert bad.returncode != 0 and "empty" in bad.stderr
    both = subprocess.run([str(cli), "generate", "--text", "x", "--image", "y.png", "-o", str(tmp_path / "c")],
                          capture_output=True, text=True)
    assert both.returncode != 0 and "not both" in both.stderr
