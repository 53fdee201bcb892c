"""Regenerate python/floatdock/_core.pyi from the installed module with pybind11-stubgen.

Usage: python scripts/generate_stubs.py [--output PATH]   (default: the committed stub file)

One repair follows the generator (:func:`repair_signatures`): pybind11 accepts a required
argument after a defaulted one, Python's syntax does not, and pybind11-stubgen writes such a
signature as it is, which stops mypy reading the stubs.
"""

from __future__ import annotations

import argparse
import ast
import subprocess
import sys
import tempfile
from pathlib import Path

DEFAULT = Path(__file__).resolve().parents[1] / "python" / "floatdock" / "_core.pyi"


def _split_parameters(text: str) -> list[str]:
    """The comma-separated parts of a parameter list (not inside brackets or quotes)."""
    parts, depth, quote, start = [], 0, "", 0
    for i, c in enumerate(text):
        if quote:
            quote = "" if c == quote else quote
        elif c in "'\"":
            quote = c
        elif c in "([{":
            depth += 1
        elif c in ")]}":
            depth -= 1
        elif c == "," and depth == 0:
            parts.append(text[start:i])
            start = i + 1
    parts.append(text[start:])
    return parts


def _has_default(parameter: str) -> bool:
    depth, quote = 0, ""
    for c in parameter:
        if quote:
            quote = "" if c == quote else quote
        elif c in "'\"":
            quote = c
        elif c in "([{":
            depth += 1
        elif c in ")]}":
            depth -= 1
        elif c == "=" and depth == 0:
            return True
    return False


def _closing(text: str) -> int:
    """The index of the ``)`` that closes a parameter list opened just before ``text``."""
    depth = 1
    for i, c in enumerate(text):
        depth += {"(": 1, ")": -1}.get(c, 0)
        if depth == 0:
            return i
    return len(text)


def _valid(line: str) -> bool:
    try:
        ast.parse(line.strip() + "\n    ...")
    except SyntaxError:
        return False
    return True


def repair_signatures(text: str) -> str:
    """Make the required arguments that follow a defaulted one keyword-only (``*``).

    ``py::arg("a") = 1, py::arg("b")`` makes ``b`` required after a defaulted ``a``: valid for
    pybind11, not in Python. In the stub, ``b`` and what follows become keyword-only, which is
    how such an argument is passed (every call in floatdock names it).
    """
    lines = text.split("\n")
    for n, line in enumerate(lines):
        if not line.lstrip().startswith("def ") or _valid(line):
            continue
        head, _, rest = line.partition("(")
        end = _closing(rest)
        parameters = _split_parameters(rest[:end])
        defaulted = False
        for k, parameter in enumerate(parameters):
            if parameter.strip() in ("*", "/") or parameter.strip().startswith("*"):
                break
            if _has_default(parameter):
                defaulted = True
            elif defaulted:
                parameters.insert(k, " *")
                break
        repaired = f"{head}({','.join(parameters)}{rest[end:]}"
        if _valid(repaired):
            lines[n] = repaired
    return "\n".join(lines)


def main() -> int:
    """Generate the stubs and write them to --output."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", type=Path, default=DEFAULT)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run(
            [sys.executable, "-m", "pybind11_stubgen", "floatdock._core", "-o", tmp,
             "--numpy-array-use-type-var"],
            check=True,
            cwd=tmp,  # import the installed package, not a source tree
        )
        text = (Path(tmp) / "floatdock" / "_core.pyi").read_text(encoding="utf-8")
    args.output.write_text(repair_signatures(text), encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
