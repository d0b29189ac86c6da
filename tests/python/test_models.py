"""Training, sampling and generation from Python."""
import json
import pathlib

import pytest
import torch

import matgraph

from conftest import EXAMPLE_GRAPHS

REPO = pathlib.Path(__file__).resolve().parents[2]
PROMPT = REPO / "examples" / "prompts" / "bricks_photo.png"


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    root = tmp_path_factory.mktemp("models")
    data = root / "data"
    matgraph.build_dataset([p.parent for p in EXAMPLE_GRAPHS[:1]], data, variations=6, res=32, image_res=16, jobs=2, seed=2)
    seen = []
    report = matgraph.train(data, root / "model", epochs=1, batch=8, progress=lambda p: seen.append(p) or True)
    return root / "model", report, seen


def test_train_report_and_files(trained):
    model, report, seen = trained
    assert [p["part"] for p in report["parts"]] == ["nodes", "edges", "params"]
    assert all(p["best_val_loss"] > 0 and p["steps"] > 0 for p in report["parts"])
    assert seen and {"part", "loss", "eta_s"} <= set(seen[-1])
    for f in ("config.json", "weights.safetensors", "train_log.csv", "loss.png"):
        assert (model / f).exists(), f
    cfg = json.loads((model / "config.json").read_text())
    assert cfg["format"] == "matgraph.model" and cfg["version"] == 1 and cfg["encoder"]["name"] == "texture"
    m = matgraph.Model.load(model)
    assert m.trained("nodes") and m.trained("edges") and m.trained("params")
    assert m.condition_dim == 300 and m.num_parameters("params") > 0


def test_generate_returns_valid_ranked_graphs(trained):
    model, _, _ = trained
    graphs = matgraph.generate(PROMPT, n=3, model=model, resolution=32, attempts=30, seed=1)
    assert len(graphs) == 3
    for g in graphs:
        assert isinstance(g, matgraph.Graph)
        g.validate()
        assert matgraph.check_generated(g, 32) == ""
    info = matgraph.generate_materials(torch.rand(3, 64, 64), n=2, model=model, resolution=32, attempts=30)
    d = [m["distance"] for m in info["materials"]]
    assert d == sorted(d) and all(x >= 0 for x in d)
    assert info["materials"][0]["render"].shape == (3, 32, 32)
    assert info["sampled"] >= 2


def test_sample_is_deterministic(trained):
    model, _, _ = trained
    m = matgraph.Model.load(model)
    a, ea = matgraph.sample(n=4, model=m, seed=3)
    b, eb = matgraph.sample(n=4, model=m, seed=3, batch=1)
    assert len(a) == len(ea) == 4
    assert [g.to_json() if g else None for g in a] == [g.to_json() if g else None for g in b]
    cond = matgraph.encode(str(PROMPT))[0]
    c, _ = matgraph.sample(cond, n=2, model=m)
    assert len(c) == 2


def test_sample_prefix_and_guidance(trained):
    model, _, _ = trained
    m = matgraph.Model.load(model)
    g = matgraph.Graph.load(str(EXAMPLE_GRAPHS[0]))
    g = matgraph.split_switches(matgraph.clean_graph(g))[0][0]
    graphs, errors = matgraph.sample(n=2, model=m, prefix=g, keep="structure", seed=1)
    for s, e in zip(graphs, errors):
        assert s is not None, e
        assert matgraph.topology_id(s) == matgraph.topology_id(g)
    cond = matgraph.encode(str(PROMPT))[0]
    guided, _ = matgraph.sample(cond, n=3, model=m, guidance=2.5, seed=2)
    plain, _ = matgraph.sample(cond, n=3, model=m, guidance=1.0, seed=2)
    again, _ = matgraph.sample(cond, n=3, model=m, seed=2)
    assert [x.to_json() if x else None for x in plain] == [x.to_json() if x else None for x in again]
    assert len(guided) == 3
    with pytest.raises(matgraph.Error):
        matgraph.sample(n=1, model=m, prefix=g, keep="edges")
    with pytest.raises(TypeError):
        matgraph.sample(n=1, model=m, prefix=[42])


def test_bad_input(tmp_path, trained):
    with pytest.raises(matgraph.ModelError):
        matgraph.Model.load(tmp_path / "none")
    with pytest.raises(matgraph.ModelError):
        matgraph.sample(torch.zeros(5), n=1, model=trained[0])
    with pytest.raises(TypeError):
        matgraph.generate(n=1, model=42)
    with pytest.raises(matgraph.Error):
        matgraph.train(tmp_path / "none", tmp_path / "m")
    with pytest.raises(matgraph.Error):
        matgraph.train(tmp_path / "none", tmp_path / "m", condition_lr_scale=0.0)
    with pytest.raises(matgraph.Error, match="keep"):
        matgraph.train(tmp_path / "none", tmp_path / "m", keep="newest")


def test_default_model():
    m = matgraph.Model.default()
    assert m.trained("params")
    graphs = matgraph.generate(PROMPT, n=1, resolution=32)
    assert len(graphs) == 1


def test_train_from_a_model_onto_the_joined_condition(trained, tmp_path):
    try:
        matgraph.encode_text("bricks")
    except matgraph.ModelError:
        pytest.skip("built without the learned encoder's weights")
    data = tmp_path / "joined"
    matgraph.build_dataset([p.parent for p in EXAMPLE_GRAPHS[:1]], data, variations=3, res=32, image_res=32, jobs=1,
                           seed=2, encoder="texture+learned")
    manifest = json.loads((data / "manifest.json").read_text())
    assert manifest["settings"]["encoder"]["dim"] == 556
    out = tmp_path / "widened"
    matgraph.train(data, out, model="nodes", epochs=1, batch=8, max_steps=1, init=trained[0])
    m = matgraph.Model.load(out)
    assert m.encoder == "texture+learned" and m.condition_dim == 556
    assert m.encoder_weights_hash == manifest["settings"]["encoder"]["weights_hash"]
    info = json.loads(m.training_info)
    assert info["init"]["from"] == str(trained[0]) and info["parts"]["nodes"]["data"] == str(data)
    cond = matgraph.encode(str(PROMPT), m.encoder)
    assert cond.shape == (1, 556)
    graphs, _ = matgraph.sample(cond[0], n=2, model=m, seed=1)
    assert len(graphs) == 2
    # The texture model folder cannot be trained further on the joined dataset.
    with pytest.raises(matgraph.ModelError, match="reads 'texture' conditions"):
        matgraph.train(data, trained[0], model="nodes", epochs=1, batch=8, max_steps=1)
