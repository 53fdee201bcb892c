"""Regenerate docs/api.md, the API reference, from the docstrings of the installed floatdock.

Usage: python scripts/generate_api_docs.py [--output PATH]   (default: the committed docs/api.md)

The reference is built with ``inspect`` from the imported package, so it shows what users get:
the top-level ``floatdock`` names first (the engine's classes and functions with their methods
and properties), then each public module's ``__all__``. numpy-style docstring sections become
Markdown; the engine's pybind11 signatures are shortened (``typing.SupportsFloat |
typing.SupportsIndex`` → ``float``, ``Annotated[ArrayLike, float64, "[3, 1]"]`` → ``array[3, 1]``).
tests/python/test_api_docs.py fails when docs/api.md is stale.
"""

from __future__ import annotations

import argparse
import enum
import importlib
import inspect
import re
import sys
import types
from pathlib import Path
from typing import Any

DEFAULT = Path(__file__).resolve().parents[1] / "docs" / "api.md"

#: The public modules after the top-level names, in order (module, what it is for).
MODULES = (
    ("floatdock.io", "model files: docks, vessels, units, errors"),
    ("floatdock.io.scenario", "scenario files"),
    ("floatdock.assembly", "the engine's model of a dock and the initial state of a run"),
    ("floatdock.simulation", "running a scenario"),
    ("floatdock.control", "automatic and scripted ballast control"),
    ("floatdock.results", "the results dataset, its file and summary"),
    ("floatdock.report", "the HTML report and its figures"),
    ("floatdock.critical_period", "the critical period of a docking"),
    ("floatdock.safety", "the safety assessment: criteria, margins, first violations"),
    ("floatdock.stability", "GZ curves and curves of form"),
    ("floatdock.hydraulics", "the ballast pipe network"),
    ("floatdock.hydrodynamics", "added mass and damping tables"),
    ("floatdock.io.hydrodynamics", "the files of a hydrodynamic table"),
    ("floatdock.dynamics", "rigid-body dynamics: the engine's formulae"),
    ("floatdock.mooring", "mooring lines"),
    ("floatdock.girder", "the dock girder"),
    ("floatdock.epanet_inp", "EPANET .inp networks"),
    ("floatdock.reference", "the shipped reference models"),
)

#: Shortenings of the engine's (pybind11) type names, applied in order.
TYPE_NAMES = (
    (r"typing\.SupportsFloat \| typing\.SupportsIndex", "float"),
    (r"typing\.SupportsInt \| typing\.SupportsIndex", "int"),
    (r'typing\.Annotated\[numpy\.typing\.ArrayLike, numpy\.\w+, "(\[[^"]*\])"\]', r"array\1"),
    (r'typing\.Annotated\[numpy\.typing\.NDArray\[numpy\.\w+\], "(\[[^"]*\])"\]', r"ndarray\1"),
    (r"numpy\.typing\.NDArray\[numpy\.\w+\]", "ndarray"),
    (r"numpy\.typing\.ArrayLike", "array_like"),
    (r"os\.PathLike \| str \| bytes", "path"),
    (r"floatdock\._core\.", ""),
    (r"collections\.abc\.", ""),
    (r"typing\.", ""),
    (r" at 0x[0-9a-fA-F]+", ""),  # object reprs in defaults: no addresses
)

#: Sphinx roles and reST literals, to Markdown code.
ROLES = re.compile(r":(?:func|class|mod|data|meth|attr|obj|exc):`~?([^`]+)`")
LITERAL = re.compile(r"``([^`]+)``")

#: numpy-docstring sections whose entries are ``name : type`` lines with indented text.
ENTRY_SECTIONS = {"Parameters", "Returns", "Raises", "Attributes", "Yields", "Other Parameters"}


def shorten(text: str) -> str:
    """The engine's long type names shortened (:data:`TYPE_NAMES`)."""
    for pattern, replacement in TYPE_NAMES:
        text = re.sub(pattern, replacement, text)
    return text


def inline(text: str) -> str:
    """Sphinx roles and reST literals as Markdown code spans."""
    return LITERAL.sub(r"`\1`", ROLES.sub(r"`\1`", text))


def markdown_docstring(doc: str | None) -> str:
    """A numpy-style docstring as Markdown: sections bold, parameter entries as a list."""
    if not doc:
        return "*(no docstring)*"
    lines = inspect.cleandoc(doc).splitlines()
    out: list[str] = []
    section = ""
    i = 0
    while i < len(lines):
        line = lines[i]
        following = lines[i + 1] if i + 1 < len(lines) else ""
        if line.strip() and re.fullmatch(r"-{3,}", following.strip()):
            section = line.strip()
            out += ["", f"**{section}**", ""]
            i += 2
            continue
        if section in ENTRY_SECTIONS and line and not line.startswith(" "):
            name, _, kind = line.partition(" : ")
            text = []
            i += 1
            while i < len(lines) and (lines[i].startswith(" ") or not lines[i].strip()):
                if lines[i].strip():
                    text.append(lines[i].strip())
                i += 1
                if i < len(lines) and not lines[i].strip():
                    break
            head = f"- `{name.strip()}`" + (f" ({inline(kind.strip())})" if kind else "")
            out.append(head + (": " + inline(" ".join(text)) if text else ""))
            continue
        out.append(inline(line))
        i += 1
    return "\n".join(out).strip()


def anchor(name: str) -> str:
    """The Markdown heading anchor of a ``### `name` `` heading (GitHub style)."""
    return re.sub(r"[^a-z0-9_ -]", "", name.lower()).replace(" ", "-")


def engine_signature(name: str, doc: str | None) -> tuple[list[str], str]:
    """The signature lines and the remaining text of a pybind11 docstring."""
    text = doc or ""
    if "Overloaded function." in text:
        parts = re.split(r"\n\d+\. ", "\n" + text.split("Overloaded function.", 1)[1].strip())
        signatures, docs = [], []
        for part in filter(None, (p.strip() for p in parts)):
            head, _, rest = part.partition("\n")
            signatures.append(shorten(head.strip()))
            if rest.strip() and rest.strip() not in docs:
                docs.append(rest.strip())
        return signatures, "\n\n".join(docs)
    head, _, rest = text.partition("\n")
    if head.startswith(f"{name}(") or head.startswith("("):
        return [shorten(head.strip())], rest
    return [], text


def python_signature(name: str, obj: Any) -> list[str]:
    """``name(signature)`` of a Python callable, or nothing when inspect cannot tell."""
    try:
        signature = inspect.signature(obj)
    except (TypeError, ValueError):
        return []
    text = f"{name}{signature}"
    # Postponed annotations (from __future__ import annotations) print as strings: unquote them.
    text = re.sub(r"(: |-> )'([^']*)'", r"\1\2", text)
    text = re.sub(r'(: |-> )"([^"]*)"', r"\1\2", text)
    return [shorten(text)]


def is_engine(obj: Any) -> bool:
    """Whether ``obj`` comes from the compiled module (pybind11)."""
    module = getattr(obj, "__module__", "") or ""
    return module.startswith("floatdock._core") or isinstance(obj, types.BuiltinFunctionType)


def describe_function(name: str, obj: Any, level: str = "###") -> list[str]:
    """A heading, the signature(s) in a code block and the docstring of a function."""
    heading, name = name, name.rsplit(".", 1)[-1]
    if is_engine(obj):
        signatures, doc = engine_signature(obj.__name__, obj.__doc__)
        own = re.escape(obj.__name__)
        signatures = [re.sub(rf"^(?:{own})?\(", f"{name}(", s) for s in signatures]
    else:
        signatures, doc = python_signature(name, obj), obj.__doc__
    signatures = [re.sub(r"^(\w+)\(self(: [\w.]+)?(, )?", r"\1(", s) for s in signatures]
    out = [f"{level} `{heading}`", ""]
    if signatures:
        out += ["```python", *signatures, "```", ""]
    return [*out, markdown_docstring(doc), ""]


def _member_doc(member: Any) -> tuple[str, str]:
    """(kind, docstring) of a class member: a property's type comes from its getter."""
    if isinstance(member, property):
        kind = ""
        getter_doc = getattr(member.fget, "__doc__", "") or ""
        match = re.match(r"\(self[^)]*\) -> (.+)", getter_doc)
        if match:
            kind = shorten(match.group(1).strip())
        elif member.fget is not None and not is_engine(member.fget):
            annotation = inspect.signature(member.fget).return_annotation
            kind = "" if annotation is inspect.Signature.empty else str(annotation).strip("'")
        return kind, member.__doc__ or ""
    return "", getattr(member, "__doc__", "") or ""


def describe_class(name: str, cls: type) -> list[str]:
    """A class: its constructor, docstring, then its public methods and properties."""
    out = [f"### `{name}`", ""]
    heading, name = name, name.rsplit(".", 1)[-1]
    init = cls.__dict__.get("__init__")
    signatures: list[str] = []
    if is_engine(cls) and init is not None:
        signatures, _ = engine_signature("__init__", init.__doc__)
        signatures = [re.sub(r"^__init__\(self(: [^,)]+)?(, )?", f"{name}(", s) for s in signatures]
    elif not is_engine(cls) and not issubclass(cls, (BaseException, enum.Enum)):
        signatures = python_signature(name, cls)
    if signatures:
        out += ["```python", *signatures, "```", ""]
    out += [markdown_docstring(cls.__doc__), ""]
    members = getattr(cls, "__members__", None)
    is_enum = isinstance(members, dict) and bool(members)
    if is_enum and "Members:" not in (cls.__doc__ or ""):
        out += ["Members: " + ", ".join(f"`{m}`" for m in members), ""]
    rows = []
    for member_name, member in cls.__dict__.items():
        if member_name.startswith("_") or (is_enum and member_name in (*members, "name", "value")):
            continue
        if isinstance(member, (staticmethod, classmethod)):
            member = member.__func__
        if isinstance(member, property):
            kind, doc = _member_doc(member)
            summary = markdown_docstring(doc).split("\n\n")[0].replace("\n", " ") if doc else ""
            head = f"- `{member_name}`" + (f" ({kind})" if kind else "")
            rows.append(head + (f": {summary}" if summary else ""))
        elif callable(member):
            rows.extend(
                line.replace(f"#### `{member_name}`", f"#### `{heading}.{member_name}`")
                for line in describe_function(member_name, member, "####")
            )
    properties = [r for r in rows if r.startswith("- `")]
    methods = [r for r in rows if not r.startswith("- `")]
    if properties:
        out += ["Properties:", "", *properties, ""]
    return out + methods


def describe(name: str, obj: Any) -> list[str]:
    """The reference entry of one public name."""
    if inspect.isclass(obj):
        return describe_class(name, obj)
    if callable(obj):
        return describe_function(name, obj)
    value = "a string" if isinstance(obj, str) else f"`{shorten(repr(obj))}`"
    if isinstance(obj, (tuple, list, dict)) and len(repr(obj)) > 200:
        value = f"a {type(obj).__name__} of {len(obj)} entries"
    return [f"### `{name}`", "", f"Constant: {value}.", ""]


def public_names(module: types.ModuleType) -> list[str]:
    """The module's ``__all__``, or its public functions and classes defined in it."""
    names = getattr(module, "__all__", None)
    if names is not None:
        return list(names)
    return sorted(
        n
        for n, obj in vars(module).items()
        if not n.startswith("_")
        and (inspect.isfunction(obj) or inspect.isclass(obj))
        and getattr(obj, "__module__", None) == module.__name__
    )


def variables_table() -> list[str]:
    """The results dataset's variables, made from the engine's declarations.

    Every per-time variable is an output the engine declares once (``Simulation.output_catalog``:
    name, dimension, units, long name, sign convention); the run-derived ones are
    ``floatdock.results.DERIVED_VARIABLES``. The declarations are read off the shipped undocking
    scenario, whose model has every component (vessel, blocks, girder, mooring, rail cranes).
    """
    from floatdock.assembly import build_simulation
    from floatdock.io.scenario import load_scenario
    from floatdock.reference import reference_scenario_path
    from floatdock.results import DERIVED_VARIABLES, long_name

    sim = build_simulation(load_scenario(reference_scenario_path("vessel_undocking")))[0]
    out = [
        "## Results variables",
        "",
        "The per-time variables of a results dataset and of `Simulation.record()` /",
        "`Simulation.current_outputs()`, as the engine declares them (`Simulation.output_catalog`;",
        "docs/architecture.md, \"Coupling components\"). Those of the vessel, the blocks and the",
        "girder exist only when the model has them. Dimension `time` comes first.",
        "",
        "| name | dimension | units | meaning |",
        "|---|---|---|---|",
    ]
    for spec in sim.output_catalog:
        dim = spec["dimension"] or "—"
        units = "1 (bool)" if spec["units"] == "bool" else spec["units"]
        out.append(f"| `{spec['name']}` | {dim} | {units} | {long_name(spec)} |")
    for name, (units, text) in DERIVED_VARIABLES.items():
        out.append(f"| `{name}` | — | {units} | {text} (derived from the whole run) |")
    return [*out, ""]


def generate() -> str:
    """The whole reference, Markdown."""
    import floatdock

    top = floatdock
    documented: dict[int, str] = {}
    out = [
        "# API reference",
        "",
        "Generated from the docstrings by `python scripts/generate_api_docs.py` (do not edit: a "
        "test fails when this file is stale). The stable public names are in "
        "[api_contract.md](api_contract.md); the user guide is [user_guide.md](user_guide.md). "
        "Units are SI, angles in degrees ([conventions.md](conventions.md)).",
        "",
        "## Contents",
        "",
        "- [`floatdock`](#floatdock): the top-level package",
    ]
    out += [f"- [`{m}`](#{anchor(m)}): {what}" for m, what in MODULES]
    out += ["- [Results variables](#results-variables): the dataset's variables", ""]
    out += variables_table()
    out += ["## `floatdock`", "", markdown_docstring(top.__doc__), ""]
    modules = {m for m, _ in MODULES}
    for name in public_names(top):
        obj = getattr(top, name)
        if isinstance(obj, types.ModuleType):
            if obj.__name__ in modules:
                link = f"[`{obj.__name__}`](#{anchor(obj.__name__)})"
                out += [f"### `{name}`", "", f"Module: see {link}.", ""]
            continue
        if name == "__version__":
            out += ["### `__version__`", "", "The package version string.", ""]
            continue
        out += describe(name, obj)
        documented[id(obj)] = name
    for module_name, _ in MODULES:
        module = importlib.import_module(module_name)
        out += [f"## `{module_name}`", "", markdown_docstring(module.__doc__), ""]
        for name in public_names(module):
            obj = getattr(module, name)
            if isinstance(obj, types.ModuleType):
                continue
            if id(obj) in documented and not isinstance(obj, (str, int, float, tuple)):
                top_name = documented[id(obj)]
                link = f"[`{top_name}`](#{anchor(top_name)})"
                out += [f"### `{module_name}.{name}`", "", f"See {link}.", ""]
                continue
            out += describe(f"{module_name}.{name}", obj)
            documented.setdefault(id(obj), f"{module_name}.{name}")
    text = "\n".join(out)
    text = re.sub(r"\n{3,}", "\n\n", text)
    return text.rstrip() + "\n"


def main() -> int:
    """Write the reference to --output."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", type=Path, default=DEFAULT)
    args = parser.parse_args()
    args.output.write_text(generate(), encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
