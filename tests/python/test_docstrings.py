"""Every public callable of the package has a docstring beyond pybind11's bare signature line.

Checked: every name in matgraph.__all__ (except __version__), and for classes every public method,
static method and property defined on the class itself, plus __init__ where the class defines it.
"""

import inspect
import re

import pytest

import matgraph


def doc_text(obj, name):
    """The docstring without pybind11's signature lines ('name(...) -> R', 'Overloaded function.')."""
    if isinstance(obj, (staticmethod, classmethod)):
        obj = obj.__func__
    doc = inspect.getdoc(obj) if not isinstance(obj, property) else obj.__doc__
    lines = [
        ln for ln in (doc or "").splitlines()
        if not re.match(r"\s*(\d+\.\s+)?" + re.escape(name) + r"\(.*\)\s*->", ln) and ln.strip() != "Overloaded function."
    ]
    return "\n".join(lines).strip()


def public_members(cls):
    """(qualified name, object, name) of the members of cls that need documenting."""
    for name, obj in vars(cls).items():
        if name.startswith("_") and name != "__init__":
            continue
        if isinstance(obj, (property, staticmethod, classmethod)) or callable(obj):
            yield f"{cls.__name__}.{name}", obj, name


def documented_objects():
    for name in matgraph.__all__:
        if name == "__version__":
            continue
        obj = getattr(matgraph, name)
        yield name, obj, name
        if isinstance(obj, type):
            yield from public_members(obj)


OBJECTS = list(documented_objects())


@pytest.mark.parametrize("qualname, obj, name", OBJECTS, ids=[q for q, _, _ in OBJECTS])
def test_has_docstring(qualname, obj, name):
    assert doc_text(obj, name), f"matgraph.{qualname} has no docstring (beyond its signature)"


def test_covers_methods_and_properties():
    names = {q for q, _, _ in OBJECTS}
    assert {"Graph.evaluate", "Graph.nodes", "Graph.__init__", "Evaluator.evaluate", "Dataset.collate",
            "Model.load", "node_types"} <= names


def test_bare_signature_does_not_count():
    class Fake:
        __doc__ = "f(self: x.Y, a: int = 0) -> None\n"
    assert doc_text(Fake, "f") == ""
    Fake.__doc__ = "f(self: x.Y) -> None\n\nDoes things."
    assert doc_text(Fake, "f") == "Does things."
