"""The hand-written stub python/matgraph/_core.pyi matches the compiled module matgraph._core.

Compared: the module's names (functions, classes, ``__version__``), each class's public members
(methods, static methods, properties, and the dunders that matter to callers: SIGNIFICANT_DUNDERS),
whether a method is static and whether a property is writable, and for every function and method
the parameters: names, order, which have defaults and which are keyword-only. The runtime side is
read from pybind11's signature lines (the first line of ``__doc__``, one per overload).

In the stub, module-level assignments without annotation (``StrPath = Union[...]``) are type
aliases, not module names; annotated ones (``__version__: str``) are. In a class, an annotated
name is a writable attribute and a ``@property`` without setter is read-only.
"""

import ast
import pathlib
import re

import pytest

import matgraph
from matgraph import _core

STUB = pathlib.Path(__file__).resolve().parents[2] / "python" / "matgraph" / "_core.pyi"

# Dunders a stub must declare when the class defines them (and the stub must not invent).
SIGNIFICANT_DUNDERS = {"__init__", "__len__", "__eq__", "__copy__", "__deepcopy__", "__getitem__", "__iter__",
                       "__contains__", "__call__"}


# --- the stub ---------------------------------------------------------------------------------------------


def _params_of_def(fn):
    """(name, has_default, keyword_only) for every parameter of an ast.FunctionDef, in order."""
    a = fn.args
    positional = a.posonlyargs + a.args
    first_default = len(positional) - len(a.defaults)
    out = [(p.arg, i >= first_default, False) for i, p in enumerate(positional)]
    if a.vararg:
        out.append(("*" + a.vararg.arg, False, False))
    out += [(p.arg, d is not None, True) for p, d in zip(a.kwonlyargs, a.kw_defaults)]
    if a.kwarg:
        out.append(("**" + a.kwarg.arg, False, False))
    return tuple(out)


def _decorators(fn):
    return {d.id if isinstance(d, ast.Name) else d.attr if isinstance(d, ast.Attribute) else "" for d in fn.decorator_list}


def _stub_members(body, in_class):
    """{name: entry}: entry is ("function", [signatures]), ("static", [signatures]), ("class", members),
    ("attribute", None) or ("property", writable)."""
    out = {}
    for node in body:
        if isinstance(node, ast.FunctionDef):
            decs = _decorators(node)
            if "property" in decs:
                out[node.name] = ("property", False)
            elif "setter" in decs:
                out[node.name] = ("property", True)
            else:
                kind = "static" if "staticmethod" in decs else "function"
                sigs = out[node.name][1] if "overload" in decs and node.name in out else []
                out[node.name] = (kind, sigs + [_params_of_def(node)])
        elif isinstance(node, ast.ClassDef):
            out[node.name] = ("class", _stub_members(node.body, True))
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            out[node.target.id] = ("attribute", None) if in_class else ("value", None)
    return out


def stub_module(text):
    """The stub's module names as _stub_members describes them."""
    return _stub_members(ast.parse(text).body, False)


# --- the compiled module ----------------------------------------------------------------------------------


def _split_top_level(s):
    """Splits a parameter list at the commas outside brackets and quotes."""
    parts, depth, quote, cur = [], 0, None, ""
    for ch in s:
        if quote:
            quote = None if ch == quote else quote
        elif ch in "'\"":
            quote = ch
        elif ch in "([{<":
            depth += 1
        elif ch in ")]}>":
            depth -= 1
        elif ch == "," and depth == 0:
            parts.append(cur.strip())
            cur = ""
            continue
        cur += ch
    if cur.strip():
        parts.append(cur.strip())
    return parts


def parse_signature(line, name):
    """(name, has_default, keyword_only) per parameter of a pybind11 signature line 'name(a: T = d, ...) -> R'."""
    m = re.match(r"\s*(?:\d+\.\s+)?" + re.escape(name) + r"\((.*)\)\s*->.*$", line)
    if not m:
        raise AssertionError(f"not a pybind11 signature of {name}: {line!r}")
    out, kw_only = [], False
    for p in _split_top_level(m.group(1)):
        if p == "*":
            kw_only = True
            continue
        pname = p.split(":", 1)[0].strip()
        out.append((pname, " = " in p, kw_only and not pname.startswith("*")))
    return tuple(out)


def runtime_signatures(fn, name):
    """Every overload's parameters, from pybind11's __doc__."""
    lines = (fn.__doc__ or "").splitlines()
    if len(lines) > 1 and lines[1].strip() == "Overloaded function.":
        sigs = [ln for ln in lines if re.match(r"\d+\.\s+" + re.escape(name) + r"\(", ln)]
        return [parse_signature(ln, name) for ln in sigs]
    return [parse_signature(lines[0], name)]


def _is_pybind_function(obj):
    return type(obj).__name__ == "builtin_function_or_method" and (obj.__doc__ or "").lstrip().startswith(
        getattr(obj, "__name__", "") + "(")


def _runtime_class_members(cls):
    out = {}
    for name, obj in vars(cls).items():
        if name.startswith("_") and name not in SIGNIFICANT_DUNDERS:
            continue
        if isinstance(obj, property):
            out[name] = ("property", obj.fset is not None)
        elif isinstance(obj, staticmethod):
            out[name] = ("static", runtime_signatures(obj.__func__, name))
        elif _is_pybind_function(getattr(obj, "__func__", obj)):  # pybind11 wraps methods in instancemethod
            out[name] = ("function", runtime_signatures(obj.__func__, name))
    return out


def runtime_module(module):
    """The compiled module's names as _stub_members describes them."""
    out = {}
    for name, obj in vars(module).items():
        if name.startswith("__") and name != "__version__":
            continue
        if isinstance(obj, type):
            out[name] = ("class", _runtime_class_members(obj))
        elif _is_pybind_function(obj):
            out[name] = ("function", runtime_signatures(obj, name))
        else:
            out[name] = ("value", None)
    return out


# --- the comparison ---------------------------------------------------------------------------------------


def _normalise(entry):
    """The stub writes writable properties as annotated attributes."""
    kind, detail = entry
    return ("property", True) if kind == "attribute" else (kind, detail)


def mismatches(runtime, stub, where="matgraph._core"):
    """Human-readable differences between two _stub_members-style descriptions."""
    out = []
    for name in sorted(set(runtime) - set(stub)):
        out.append(f"{where}.{name}: in the module, missing from the stub")
    for name in sorted(set(stub) - set(runtime)):
        out.append(f"{where}.{name}: in the stub, not in the module")
    for name in sorted(set(runtime) & set(stub)):
        (rk, rd), (sk, sd) = _normalise(runtime[name]), _normalise(stub[name])
        if rk != sk:
            out.append(f"{where}.{name}: the module has a {rk}, the stub a {sk}")
        elif rk == "class":
            out += mismatches(rd, sd, f"{where}.{name}")
        elif rk == "property" and rd != sd:
            out.append(f"{where}.{name}: the module's property is {'writable' if rd else 'read-only'}, the stub's is not")
        elif rk in ("function", "static") and rd != sd:
            out.append(f"{where}.{name}: parameters differ:\n  module {rd}\n  stub   {sd}")
    return out


def test_stub_matches_compiled_module():
    problems = mismatches(runtime_module(_core), stub_module(STUB.read_text()))
    assert not problems, "python/matgraph/_core.pyi is out of date:\n" + "\n".join(problems)


def test_comparison_reads_every_module_function():
    """The signature parser understands every function of the module (and so does not skip any)."""
    rt = runtime_module(_core)
    assert rt["Graph"][0] == "class" and "evaluate" in rt["Graph"][1]
    assert rt["optimize"][0] == "function"
    assert ("progress", True, False) in rt["optimize"][1][0]
    assert ("model", True, True) in rt["train"][1][0]  # after py::kw_only()
    assert rt["Graph"][1]["load"][0] == "static"
    assert rt["Graph"][1]["nodes"] == ("property", False) and rt["Graph"][1]["seed"] == ("property", True)


# --- the comparison notices changes on either side --------------------------------------------------------


def _edited(old, new):
    text = STUB.read_text()
    assert old in text, f"the stub no longer contains {old!r}: update this test"
    return stub_module(text.replace(old, new, 1))


@pytest.mark.parametrize(
    "old, new, expect",
    [
        # a name removed from the stub = a name added to the module
        ("def num_threads() -> int: ...", "", "num_threads: in the module, missing"),
        # a name added to the stub = a name removed from the module
        ("def num_threads() -> int: ...", "def num_threads() -> int: ...\ndef num_threadz() -> int: ...",
         "num_threadz: in the stub, not in the module"),
        # a parameter added, removed, renamed, or its default dropped
        ("def resize_image(image: TensorLike, size: int)", "def resize_image(image: TensorLike, size: int, x: int = 0)",
         "resize_image: parameters differ"),
        ("def resize_image(image: TensorLike, size: int)", "def resize_image(image: TensorLike)",
         "resize_image: parameters differ"),
        ("def resize_image(image: TensorLike, size: int)", "def resize_image(image: TensorLike, width: int)",
         "resize_image: parameters differ"),
        ("def set_parameters(self, params: Mapping[str, TensorLike], index: int = 0)",
         "def set_parameters(self, params: Mapping[str, TensorLike], index: int)", "set_parameters: parameters differ"),
        # a method removed, a static method made a method
        ("    def check(self) -> List[str]: ...\n", "", "Graph.check: in the module, missing"),
        ("    @staticmethod\n    def from_json(text: str) -> \"Graph\": ...",
         "    def from_json(text: str) -> \"Graph\": ...", "Graph.from_json: the module has a static"),
    ],
)
def test_comparison_notices_stub_edits(old, new, expect):
    problems = mismatches(runtime_module(_core), _edited(old, new))
    assert any(expect in p for p in problems), problems


def test_comparison_notices_module_changes():
    """Names and parameters added to or removed from the module side."""
    stub = stub_module(STUB.read_text())
    rt = runtime_module(_core)
    extra = dict(rt, brand_new=("function", [()]))
    assert any("brand_new: in the module, missing" in p for p in mismatches(extra, stub))
    fewer = {k: v for k, v in rt.items() if k != "render"}
    assert any("render: in the stub, not in the module" in p for p in mismatches(fewer, stub))
    sig = rt["render"][1][0]
    for changed in (sig + (("extra", True, False),), sig[:-1]):
        assert any("render: parameters differ" in p for p in mismatches(dict(rt, render=("function", [changed])), stub))


def test_parse_signature_handles_pybind11_forms():
    sig = "f(self: m.G, a: Dict[str, List[float]] = {}, b: Tuple[int, int] = (0, 1), *, c: str = 'x, y', d: int) -> None"
    assert parse_signature(sig, "f") == (
        ("self", False, False), ("a", True, False), ("b", True, False), ("c", True, True), ("d", False, True))
    assert parse_signature("2. f(x: int) -> int", "f") == (("x", False, False),)
    assert parse_signature("f() -> None", "f") == ()
    assert matgraph.Graph.evaluate.__doc__.startswith("evaluate(")
