"""The dataset pipeline and the condition encoder from Python."""
import json
import pathlib
import shutil

import pytest
import torch

import matgraph

from conftest import EXAMPLE_GRAPHS

REPO = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def sources(tmp_path_factory):
    d = tmp_path_factory.mktemp("sources")
    for p in EXAMPLE_GRAPHS:
        shutil.copy(p, d / p.name)
    return d


@pytest.fixture(scope="module")
def built(sources, tmp_path_factory):
    out = tmp_path_factory.mktemp("ds") / "ds"
    counts = matgraph.build_dataset([sources], out, variations=4, res=32, image_res=16, jobs=2, val_fraction=0.4, seed=1)
    return out, counts


def test_build_counts(built):
    out, c = built
    assert c["complete"]
    assert c["samples"] == c["train"] + c["val"] > 0
    assert c["steps"]["imported"] == len(EXAMPLE_GRAPHS)
    assert c["steps"]["variations rendered"] == 4 * len(EXAMPLE_GRAPHS)
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["format"] == "matgraph.dataset" and manifest["version"] == 1
    assert manifest["samples"] == c["samples"]


def test_dataset_items_and_dataloader(built):
    out, c = built
    ds = matgraph.Dataset(out, split="train")
    assert len(ds) == c["train"]
    s = ds[0]
    assert isinstance(s["graph"], matgraph.Graph)
    s["graph"].validate()
    assert s["condition"].shape == (300,) and s["condition"].dtype == torch.float32
    assert s["image"].shape == (3, 16, 16) and 0.0 <= float(s["image"].min()) <= float(s["image"].max()) <= 1.0
    assert s["caption"] and s["base_id"] and len(s["topology_id"]) == 16 and s["split"] == "train"
    assert ds[-1]["id"] == ds[len(ds) - 1]["id"]
    with pytest.raises(IndexError):
        ds[len(ds)]
    loader = torch.utils.data.DataLoader(ds, batch_size=4, shuffle=True, num_workers=2, collate_fn=matgraph.Dataset.collate)
    seen = 0
    for batch in loader:
        assert batch["condition"].shape[1] == 300
        assert len(batch["graph"]) == batch["condition"].shape[0]
        seen += batch["condition"].shape[0]
    assert seen == len(ds)
    val = matgraph.Dataset(out, split="val")
    assert len(val) == c["val"]
    assert not ({val[i]["topology_id"] for i in range(len(val))} & {ds[i]["topology_id"] for i in range(len(ds))})
    assert ds.conditions().shape == (len(ds), 300)
    assert len(ds.base_ids()) == len(ds)
    with pytest.raises(matgraph.Error):
        matgraph.Dataset(out, split="test")
    with pytest.raises(matgraph.IoError):
        matgraph.Dataset(out / "parts")


def test_shards_merge_and_resume(built, sources, tmp_path):
    out, c = built
    for i in range(2):
        matgraph.build_dataset([sources], tmp_path / f"s{i}", variations=4, res=32, image_res=16, jobs=1, shard=(i, 2),
                               val_fraction=0.4, seed=1)
    m = matgraph.merge_datasets([tmp_path / "s0", tmp_path / "s1"], tmp_path / "m")
    assert m["samples"] == c["samples"] and m["steps"] == c["steps"]
    for f in (out / "parts").glob("*.jsonl"):
        assert (tmp_path / "m" / "parts" / f.name).read_bytes() == f.read_bytes()
    # Stopped by the progress callback after the first unit, then resumed: the same parts.
    calls = []

    def stop(p):
        calls.append(p)
        return p["units_done"] < 1

    first = matgraph.build_dataset([sources], tmp_path / "r", variations=4, res=32, image_res=16, jobs=1,
                                   val_fraction=0.4, seed=1, progress=stop)
    assert not first["complete"] and calls
    again = matgraph.build_dataset([sources], tmp_path / "r", variations=4, res=32, image_res=16, jobs=2,
                                   val_fraction=0.4, seed=1)
    assert again["complete"] and again["samples"] == c["samples"]
    for f in (out / "parts").glob("*.safetensors"):
        assert (tmp_path / "r" / "parts" / f.name).read_bytes() == f.read_bytes()


def test_encode_and_retrieval(tmp_path):
    g = matgraph.Graph.load(EXAMPLE_GRAPHS[0])
    img = matgraph.render(g.evaluate(64))
    d = matgraph.encode(img)
    assert d.shape == (1, 300)
    assert torch.allclose(matgraph.encode(img[0]), d)
    matgraph.write_image(tmp_path / "x.png", img[0])
    assert matgraph.encode(tmp_path / "x.png").shape == (1, 300)
    assert "texture" in matgraph.encoder_names()
    with pytest.raises(matgraph.ModelError):
        matgraph.encode(img, encoder="nope")
    with pytest.raises(TypeError):
        matgraph.encode(42)
    x = torch.tensor([[0.0], [0.1], [5.0], [5.1]])
    assert matgraph.retrieval_recall(x, [0, 0, 1, 1]) == [1.0, 1.0]


def test_bad_build_settings(sources, tmp_path):
    with pytest.raises(matgraph.Error, match="power of two"):
        matgraph.build_dataset([sources], tmp_path / "x", res=100)
    with pytest.raises(matgraph.IoError):
        matgraph.build_dataset([tmp_path / "missing"], tmp_path / "y")


def test_clean_split_and_sequences_round_trip():
    graphs = [matgraph.clean_graph(matgraph.Graph.load(p)) for p in EXAMPLE_GRAPHS]
    for g in graphs:
        assert all(n["type"] != "output_height" for n in g.nodes)
        (only, label), = matgraph.split_switches(g)  # the examples have no switches
        assert label == "" and matgraph.topology_id(only) == matgraph.topology_id(g)
    vocab = matgraph.Vocabulary.fit(graphs)
    assert matgraph.Vocabulary.from_json(vocab.to_json()) == vocab
    for g in graphs:
        seq = matgraph.linearize(g, vocab)
        assert seq["nodes"]["types"][0] == vocab.node_vocab - 2
        assert seq["edges"][0] == 0 and seq["edges"][-1] == 1
        assert len(seq["params"]["tokens"]) == len(seq["params"]["node_index"])
        back = matgraph.delinearize(seq, vocab)
        back.validate()
        assert matgraph.topology_id(back) == matgraph.topology_id(g)
    with pytest.raises(matgraph.ValidationError):
        matgraph.delinearize({"nodes": {"types": [0]}, "edges": [0, 1], "params": {"tokens": []}}, vocab)
