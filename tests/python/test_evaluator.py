"""matgraph.Evaluator: a graph planned once, evaluated like Graph.evaluate."""

import threading

import pytest
import torch

import matgraph
from conftest import graph_json


def assert_same_maps(a, b):
    assert list(a) == list(b)
    for k in a:
        assert torch.equal(a[k], b[k]), k


def test_evaluate_equals_graph_evaluate(any_graph):
    ev = matgraph.Evaluator(any_graph)
    assert_same_maps(ev.evaluate(32), any_graph.evaluate(32))


def test_reuse_across_resolutions_seeds_and_precision(full_graph):
    ev = matgraph.Evaluator(full_graph)
    for res in (16, 64, 32):
        for seed in (None, 3, 11):
            assert_same_maps(ev.evaluate(res, seed=seed), full_graph.evaluate(res, seed=seed))
    assert_same_maps(ev.evaluate(res=16, double=True), full_graph.evaluate(res=16, double=True))
    assert ev.evaluate(16, double=True)["height"].dtype == torch.float64
    assert not torch.equal(ev.evaluate(32, seed=1)["height"], ev.evaluate(32, seed=2)["height"])


def test_values_and_gradients_with_params_equal_graph_evaluate(full_graph):
    def run(evaluate):
        params = full_graph.parameters(requires_grad=True)
        maps = evaluate(32, params=params)
        loss = matgraph.render(maps).mean()
        loss.backward()
        return maps, {k: v.grad for k, v in params.items()}

    ev = matgraph.Evaluator(full_graph)
    maps_ev, grads_ev = run(ev.evaluate)
    maps_g, grads_g = run(full_graph.evaluate)
    assert_same_maps({k: v.detach() for k, v in maps_ev.items()}, {k: v.detach() for k, v in maps_g.items()})
    assert grads_ev.keys() == grads_g.keys()
    assert any(g is not None and g.abs().sum() > 0 for g in grads_ev.values())
    for k in grads_ev:
        assert (grads_ev[k] is None) == (grads_g[k] is None), k
        if grads_ev[k] is not None:
            assert torch.allclose(grads_ev[k], grads_g[k]), k


def test_batched_params(full_graph):
    ev = matgraph.Evaluator(full_graph)
    key = next(iter(full_graph.parameters()))
    base = full_graph.parameters()[key]
    params = {key: torch.cat([base, base * 0.5])}
    assert_same_maps(ev.evaluate(16, params=params), full_graph.evaluate(16, params=params))
    assert ev.evaluate(16, params=params)["basecolor"].shape[0] == 2


def test_evaluate_all_equals_graph_evaluate_all(simple_graph):
    ev = matgraph.Evaluator(simple_graph)
    a, b = ev.evaluate_all(16), simple_graph.evaluate_all(16)
    assert a.keys() == b.keys() and a
    for k in a:
        assert torch.equal(a[k], b[k]), k


def test_holds_a_copy_of_the_graph(simple_graph):
    ev = matgraph.Evaluator(simple_graph)
    before = ev.evaluate(16)
    simple_graph.set_param("n", "scale", 9)
    assert_same_maps(ev.evaluate(16), before)
    assert ev.graph.get_param("n", "scale") == 4 and ev.graph is not ev.graph
    assert "Evaluator" in repr(ev)


def test_invalid_graph_raises_a_clear_validation_error():
    broken = matgraph.Graph.from_json(graph_json("broken", [("x", "no_such_type", {}), ("o", "output_basecolor", {})],
                                                 [("x:output", "o:input")]))
    with pytest.raises(matgraph.ValidationError, match="no_such_type"):
        matgraph.Evaluator(broken)
    unconnected = matgraph.Graph.from_json(graph_json("open", [("o", "output_basecolor", {})], []))
    with pytest.raises(matgraph.ValidationError) as err:
        matgraph.Evaluator(unconnected)
    assert str(err.value) == str(pytest.raises(matgraph.ValidationError, unconnected.validate).value)


def test_bad_resolution_and_params(full_graph):
    ev = matgraph.Evaluator(full_graph)
    with pytest.raises(matgraph.EvalError):
        ev.evaluate(30)
    with pytest.raises(matgraph.EvalError):
        ev.evaluate(16, params={"nosuch/param": torch.zeros(1, 1)})


def test_same_keyword_arguments_as_graph_evaluate():
    def params(doc):
        return doc.splitlines()[0].split("(", 1)[1].split(",", 1)[1]  # after self

    assert params(matgraph.Evaluator.evaluate.__doc__) == params(matgraph.Graph.evaluate.__doc__)
    assert params(matgraph.Evaluator.evaluate_all.__doc__) == params(matgraph.Graph.evaluate_all.__doc__)


def test_threads_share_an_evaluator(full_graph):
    ev = matgraph.Evaluator(full_graph)
    expected = ev.evaluate(32)["height"]
    results = []
    threads = [threading.Thread(target=lambda: results.append(ev.evaluate(32)["height"])) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(results) == 4 and all(torch.equal(r, expected) for r in results)
