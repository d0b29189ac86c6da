#!/usr/bin/env python3
"""List C++ functions and lambdas longer than N lines (default 80).

    scripts/long_functions.py [--max 80] [--all] [PATH ...]

Scans libmatgraph/ and bindings/c by default (.cpp, .hpp, .h, .c). Comments, string and character
literals are blanked first (raw strings included), then braces are matched; a `{` opens a function
body when what precedes it is a parameter list `(...)` (after qualifiers such as `const`,
`noexcept`, `mutable` or a trailing return type) that does not belong to `if`/`for`/`while`/
`switch`/`catch`, or a lambda introducer `[...]`. Constructor initialiser lists are skipped back to
the constructor's own parameter list. A function's length runs from the line of its name (or of the
lambda's `[`) to its closing brace, nested lambdas included; each lambda is also reported alone.

Declarative tables (pybind11 module definitions, CLI11 option tables, node definitions) may stay
long: scripts/long_functions_allow.txt lists them, one `path-glob:function-glob  # reason` a line
(both globs in fnmatch syntax; a missing reason is an error). Allowed functions are not reported
unless --all is given (then they are marked "allowed").

Exit status: 1 when a function not on the allowlist is longer than the limit, else 0.
"""
from __future__ import annotations

import argparse
import fnmatch
import re
import sys
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DEFAULT_PATHS = ["libmatgraph", "bindings/c"]
ALLOWLIST = ROOT / "scripts" / "long_functions_allow.txt"
SUFFIXES = {".cpp", ".hpp", ".h", ".c", ".cc"}
CONTROL = {"if", "for", "while", "switch", "catch", "return", "sizeof", "decltype", "alignof",
           "static_assert", "defined", "noexcept"}
QUALIFIERS = ("const", "noexcept", "override", "final", "mutable", "try", "volatile", "&&", "&")
IDENT = re.compile(r"[A-Za-z_~][A-Za-z0-9_:~<>]*$")


def strip_code(text: str) -> str:
    """Blanks comments and literals (keeping newlines, so line numbers stay)."""
    out = []
    i, n = 0, len(text)

    def blank(s: str) -> str:
        return "".join(c if c == "\n" else " " for c in s)

    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(blank(text[i:j]))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(blank(text[i:j]))
            i = j
        elif c == "R" and text.startswith('R"', i) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            m = re.match(r'R"([^()\\ ]{0,16})\(', text[i:])
            if not m:
                out.append(c)
                i += 1
                continue
            end = text.find(")" + m.group(1) + '"', i + m.end())
            end = n if end < 0 else end + len(m.group(1)) + 2
            out.append('"' + blank(text[i + 1:end - 1]) + '"')
            i = end
        elif c in "\"'":
            # a digit separator (1'000'000) is not a character literal
            if c == "'" and i > 0 and text[i - 1].isalnum() and i + 1 < n and text[i + 1].isalnum():
                out.append(" ")
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(c + blank(text[i + 1:j - 1]) + c)
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def skip_ws_back(s: str, i: int) -> int:
    while i >= 0 and s[i].isspace():
        i -= 1
    return i


def match_back(s: str, i: int) -> int:
    """s[i] is a closing bracket; returns the index of its opening one (-1 if unbalanced)."""
    pairs = {")": "(", "]": "[", "}": "{", ">": "<"}
    close = s[i]
    opening = pairs[close]
    depth = 0
    while i >= 0:
        if s[i] == close:
            depth += 1
        elif s[i] == opening:
            depth -= 1
            if depth == 0:
                return i
        i -= 1
    return -1


def word_before(s: str, i: int) -> tuple[str, int]:
    """The identifier (with ::, ~, template arguments) ending at or before i, and its start."""
    i = skip_ws_back(s, i)
    end = i + 1
    while i >= 0:
        if s[i] == ">":
            j = match_back(s, i)
            if j < 0:
                break
            i = j - 1
            continue
        if s[i].isalnum() or s[i] in "_:~":
            i -= 1
            continue
        break
    word = s[i + 1:end]
    if word.startswith("operator") or s[max(0, i - 8):i + 1].rstrip().endswith("operator"):
        k = s.rfind("operator", 0, end)
        return s[k:end].replace(" ", ""), k
    return word, i + 1


def strip_qualifiers(s: str, i: int) -> int:
    """Moves i back over qualifiers and a trailing return type before a function body."""
    while True:
        i = skip_ws_back(s, i)
        moved = False
        for q in QUALIFIERS:
            k = i - len(q) + 1
            if k >= 0 and s[k:i + 1] == q and (k == 0 or not (s[k - 1].isalnum() or s[k - 1] == "_")):
                i = k - 1
                moved = True
                break
        if moved:
            continue
        if i >= 0 and s[i] == ")":
            # noexcept(expr)
            j = match_back(s, i)
            w, _ = word_before(s, j - 1)
            if w == "noexcept":
                i = j - 1 - len(w)
                continue
        # trailing return type: "-> type"
        arrow = s.rfind("->", max(0, i - 200), i + 1)
        if arrow >= 0 and re.fullmatch(r"[\sA-Za-z0-9_:<>,*&]*", s[arrow + 2:i + 1]) and s[arrow + 2:i + 1].strip():
            before = skip_ws_back(s, arrow - 1)
            if before >= 0 and s[before] == ")":
                i = before
                continue
        return i


@dataclass
class Func:
    path: str
    name: str
    start: int
    end: int

    @property
    def lines(self) -> int:
        return self.end - self.start + 1


def classify(s: str, brace: int, line_of) -> tuple[str, str, int] | None:
    """('function'|'lambda', name, start offset) when the brace at `brace` opens a body."""
    i = skip_ws_back(s, brace - 1)
    if i < 0:
        return None
    if s[i] == "]":  # lambda without a parameter list
        j = match_back(s, i)
        return ("lambda", "", j) if j >= 0 and not s[j - 1:j] == "[" else None
    i = strip_qualifiers(s, i)
    if i < 0 or s[i] != ")":
        return None
    j = match_back(s, i)
    if j < 0:
        return None
    k = skip_ws_back(s, j - 1)
    if k >= 0 and s[k] == "]":
        lb = match_back(s, k)
        return ("lambda", "", lb) if lb >= 0 else None
    name, start = word_before(s, j - 1)
    if not name or not IDENT.search(name.split("<")[0] or "x") or name.split("::")[-1] in CONTROL:
        return None
    # a constructor's member initialiser: "Foo(int a) : a_(a), b_(0) {"
    p = skip_ws_back(s, start - 1)
    if p >= 0 and (s[p] == "," or (s[p] == ":" and s[p - 1:p] != ":")):
        q = p
        while q >= 0:
            if s[q] in ")}":
                q = match_back(s, q) - 1
                continue
            if s[q] == ":" and s[q - 1:q] != ":" and s[q + 1:q + 2] != ":":
                r = strip_qualifiers(s, q - 1)
                if r >= 0 and s[r] == ")":
                    o = match_back(s, r)
                    name, start = word_before(s, o - 1)
                    return ("function", name, start)
                return None
            if s[q] in ";{":
                return None
            q -= 1
        return None
    if name in ("namespace", "class", "struct", "enum", "union"):
        return None
    return ("function", name, start)


def scan(path: Path, rel: str) -> list[Func]:
    text = path.read_text(encoding="utf-8", errors="replace")
    s = strip_code(text)
    # preprocessor lines (macros with braces) are not code
    s = re.sub(r"(?m)^[ \t]*#.*?(?<!\\)$", lambda m: " " * len(m.group(0)), s)
    newlines = [k for k, c in enumerate(s) if c == "\n"]

    def line_of(off: int) -> int:
        import bisect
        return bisect.bisect_right(newlines, off - 1) + 1

    stack: list[tuple[str, str, int] | None] = []
    funcs: list[Func] = []
    for k, c in enumerate(s):
        if c == "{":
            kind = classify(s, k, line_of)
            if kind and kind[0] == "lambda":
                outer = next((e[1] for e in reversed(stack) if e and e[0] == "function"), "")
                m = re.search(r"(\w+)\s*=\s*$", s[max(0, kind[2] - 80):kind[2]])
                label = f"lambda {m.group(1)}" if m else "lambda"
                kind = ("lambda", f"{outer}: {label}" if outer else label, kind[2])
            stack.append(kind)
        elif c == "}" and stack:
            e = stack.pop()
            if e:
                funcs.append(Func(rel, e[1], line_of(e[2]), line_of(k)))
    return funcs


def load_allowlist(path: Path) -> list[tuple[str, str, str]]:
    entries = []
    if not path.exists():
        return entries
    for no, raw in enumerate(path.read_text().splitlines(), 1):
        line = raw.strip()
        if not line or line.startswith("#"):
            continue
        spec, _, reason = line.partition("#")
        if not reason.strip():
            sys.exit(f"{path}:{no}: entry without a reason: {raw}")
        file_glob, _, func_glob = spec.strip().partition(":")
        entries.append((file_glob, func_glob or "*", reason.strip()))
    return entries


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("paths", nargs="*", help=f"files or folders (default: {' '.join(DEFAULT_PATHS)})")
    ap.add_argument("--max", type=int, default=80, help="longest allowed function in lines (default 80)")
    ap.add_argument("--all", action="store_true", help="also list allowlisted functions")
    ap.add_argument("--allowlist", type=Path, default=ALLOWLIST)
    a = ap.parse_args()
    allow = load_allowlist(a.allowlist)
    files = []
    for p in a.paths or DEFAULT_PATHS:
        p = Path(p) if Path(p).is_absolute() else ROOT / p
        files += sorted(f for f in p.rglob("*") if f.suffix in SUFFIXES) if p.is_dir() else [p]
    bad = 0
    for f in files:
        rel = f.relative_to(ROOT).as_posix() if f.is_relative_to(ROOT) else str(f)
        for fn in scan(f, rel):
            if fn.lines <= a.max:
                continue
            allowed = any(fnmatch.fnmatch(rel, fg) and fnmatch.fnmatch(fn.name, gg) for fg, gg, _ in allow)
            if allowed and not a.all:
                continue
            bad += not allowed
            tag = "  (allowed)" if allowed else ""
            print(f"{rel}:{fn.start}: {fn.lines} lines: {fn.name}{tag}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
