"""Property-based fuzzing (hypothesis): no input crashes the process; bad ones raise clear errors.

Every generated case runs in a separate worker process (tests/python/fuzz_worker.py), so that a
segfault or abort of the engine is seen as the worker dying — a crash, which fails the test —
instead of killing pytest. Each case must either work or raise a ValueError (the project's
InputError, ModelError, MeshError) with a message, naming the file for file inputs.

Inputs: the shipped dock, vessel and scenario files with mutated lines (values replaced by wrong
types, wrong units, NaN, huge or negative numbers, keys deleted or duplicated, files truncated);
mesh files (random bytes, truncated or corrupted STL, OBJ with bad indices, GDF with bad counts);
scenarios with random actions, loaded and run for a minute; public functions with random
arguments. CI runs a few hundred cases (``FLOATDOCK_FUZZ_EXAMPLES`` scales every test's count;
``FLOATDOCK_FUZZ_REPORT=path`` writes the counts as JSON); the counts are printed at the end.
"""

from __future__ import annotations

import json
import os
import selectors
import shutil
import subprocess
import sys
from collections import Counter
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import floatdock as fd

DATA = Path(__file__).resolve().parents[2] / "data"
WORKER = Path(__file__).with_name("fuzz_worker.py")
SCALE = float(os.environ.get("FLOATDOCK_FUZZ_EXAMPLES", "1"))
CASE_TIMEOUT = 120.0  # s: a case still running then counts as a hang
COUNTS: Counter[str] = Counter()


def examples(n: int) -> Any:
    """Hypothesis settings for n examples (times FLOATDOCK_FUZZ_EXAMPLES), deterministic."""
    return settings(
        max_examples=max(1, round(n * SCALE)),
        deadline=None,
        derandomize=True,
        database=None,
        suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture,
                               HealthCheck.data_too_large],
    )


class Worker:
    """A floatdock process that runs cases; restarted when a case kills it."""

    def __init__(self) -> None:
        self.process: subprocess.Popen[str] | None = None

    def start(self) -> None:
        """Start the worker process."""
        self.process = subprocess.Popen(
            [sys.executable, str(WORKER)], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
            stderr=subprocess.DEVNULL, text=True,
        )

    def run(self, case: dict[str, Any]) -> dict[str, Any]:
        """The worker's answer to a case, or its crash or hang."""
        if self.process is None or self.process.poll() is not None:
            self.start()
        assert self.process is not None and self.process.stdin and self.process.stdout
        self.process.stdin.write(json.dumps(case) + "\n")
        self.process.stdin.flush()
        with selectors.DefaultSelector() as selector:
            selector.register(self.process.stdout, selectors.EVENT_READ)
            if not selector.select(CASE_TIMEOUT):
                self.stop()
                return {"outcome": "hang"}
        line = self.process.stdout.readline()
        if not line:
            code = self.process.wait()
            self.process = None
            return {"outcome": "crash", "returncode": code}
        return json.loads(line)

    def stop(self) -> None:
        """Kill the worker process."""
        if self.process is not None:
            self.process.kill()
            self.process.wait()
            self.process = None


@pytest.fixture(scope="module")
def worker() -> Iterator[Worker]:
    w = Worker()
    yield w
    w.stop()
    total = sum(v for k, v in COUNTS.items() if k.endswith(":tried"))
    lines = [f"fuzz: {total} inputs tried"]
    for what in sorted({k.split(":")[0] for k in COUNTS}):
        lines.append(
            f"  {what:<10} tried {COUNTS[what + ':tried']:5d}  worked {COUNTS[what + ':ok']:5d}"
            f"  clear errors {COUNTS[what + ':error']:5d}  crashes {COUNTS[what + ':crash']}"
        )
    print("\n" + "\n".join(lines))
    report = os.environ.get("FLOATDOCK_FUZZ_REPORT")
    if report:
        Path(report).write_text(json.dumps(dict(COUNTS), indent=1), encoding="utf-8")


def check(worker: Worker, what: str, case: dict[str, Any]) -> None:
    """Run a case and require that it worked or raised a clear error; count it."""
    answer = worker.run(case)
    COUNTS[f"{what}:tried"] += 1
    outcome = answer["outcome"]
    if outcome in ("crash", "hang"):
        COUNTS[f"{what}:crash"] += 1
        pytest.fail(f"{what}: the worker {outcome}ed on {json.dumps(case)[:3000]}: {answer}")
    if outcome == "ok":
        COUNTS[f"{what}:ok"] += 1
        return
    assert answer["clear"], (
        f"{what}: not a clear error: {answer['type']}: {answer['message']}\n"
        f"{answer['traceback']}"
    )
    COUNTS[f"{what}:error"] += 1


# --- model files with mutated lines ----------------------------------------------------------

MUTANTS = [
    "-1", "0", "1e308", "-1e308", "nan", "inf", "-inf", '"nan"', '"abc"', '""', "true", "[]",
    "[1, 2]", "[[1], [2]]", "{}", '{ a = 1 }', '"5 kg"', '"5 m"', '"-5 m"', '"5 s"', '"5 deg"',
    '"5 m m"', '"5 furlong"', '"1e400 m"', "x", "1.0.0", '"P1P"', '"../nowhere.stl"',
    '"' + "a" * 300 + '"',
]

values = st.one_of(
    st.sampled_from(MUTANTS),
    st.floats(allow_nan=True, allow_infinity=True).map(repr).map(
        lambda r: {"nan": "nan", "inf": "inf", "-inf": "-inf"}.get(r, r)),
    st.integers(min_value=-(10**20), max_value=10**20).map(str),
    st.text(max_size=20).map(json.dumps),
)


@st.composite
def mutated(draw: Any, text: str) -> str:
    """The text with one to three lines changed, or cut off at a random point.

    A value replaced, a line deleted, doubled or preceded by a junk line.
    """
    lines = text.splitlines()
    assignments = [
        i for i, line in enumerate(lines) if "=" in line and not line.lstrip().startswith("#")
    ]
    for _ in range(draw(st.integers(1, 3))):
        how = draw(st.sampled_from(("value", "value", "value", "delete", "double", "cut", "junk")))
        i = draw(st.sampled_from(assignments))
        if how == "value":
            key = lines[i].split("=", 1)[0]
            lines[i] = f"{key}= {draw(values)}"
        elif how == "delete":
            lines[i] = ""
        elif how == "double":
            lines.insert(i, lines[i])
        elif how == "junk":
            lines.insert(i, draw(st.sampled_from(("[[", "]", "a = ", "= 1", "[hull]", "x.y = 1",
                                                  "[[phase]]", '"\\u0000" = 1'))))
        else:
            joined = "\n".join(lines)
            return joined[: draw(st.integers(0, len(joined)))]
    return "\n".join(lines) + "\n"


def _text(path: Path, replace: dict[str, str] | None = None) -> str:
    text = path.read_text(encoding="utf-8")
    for old, new in (replace or {}).items():
        text = text.replace(old, new)
    return text


DOCK = _text(DATA / "docks" / "fd150.toml")
VESSEL = _text(DATA / "vessels" / "rv115.toml")
SCENARIO = _text(DATA / "scenarios" / "vessel_docking.toml", {
    '"../docks/fd150.toml"': json.dumps(str(DATA / "docks" / "fd150.toml")),
    '"../vessels/rv115.toml"': json.dumps(str(DATA / "vessels" / "rv115.toml")),
})


def _case(kind: str, path: Path, data: bytes, **extra: Any) -> dict[str, Any]:
    return {"kind": kind, "path": str(path), "data": data.hex(), **extra}


@pytest.fixture(scope="module")
def folder(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("fuzz")
    for name in ("rv115.stl", "rv115_offsets.csv"):
        shutil.copy(DATA / "vessels" / name, path / name)
    return path


@examples(120)
@given(text=mutated(DOCK))
def test_mutated_dock_files(worker: Worker, folder: Path, text: str) -> None:
    check(worker, "dock", _case("dock", folder / "fuzz_dock.toml", text.encode("utf-8", "replace")))


@examples(60)
@given(text=mutated(VESSEL))
def test_mutated_vessel_files(worker: Worker, folder: Path, text: str) -> None:
    check(worker, "vessel",
          _case("vessel", folder / "fuzz_vessel.toml", text.encode("utf-8", "replace")))


@examples(60)
@given(text=mutated(SCENARIO))
def test_mutated_scenario_files(worker: Worker, folder: Path, text: str) -> None:
    check(worker, "scenario",
          _case("scenario", folder / "fuzz_scenario.toml", text.encode("utf-8", "replace")))


# --- meshes --------------------------------------------------------------------------------


def _box_file(folder: Path, suffix: str) -> bytes:
    path = folder / f"box{suffix}"
    if not path.exists():
        fd.Hull.box(10.0, 4.0, 2.0).to_file(path)
    return path.read_bytes()


@st.composite
def meshes(draw: Any, folder: Path) -> tuple[str, bytes]:
    suffix = draw(st.sampled_from((".stl", ".obj", ".gdf", ".off", ".ply")))
    how = draw(st.sampled_from(("random", "truncate", "flip", "obj", "gdf")))
    if how == "random":
        return suffix, draw(st.binary(max_size=600))
    if how in ("truncate", "flip"):
        data = bytearray(_box_file(folder, suffix))
        if how == "truncate":
            return suffix, bytes(data[: draw(st.integers(0, len(data)))])
        for _ in range(draw(st.integers(1, 8))):
            data[draw(st.integers(0, len(data) - 1))] = draw(st.integers(0, 255))
        return suffix, bytes(data)
    number = st.one_of(st.floats(allow_nan=True, allow_infinity=True).map(repr),
                       st.integers(-3, 12).map(str), st.sampled_from(("x", "", "1e999")))
    if how == "obj":
        rows = [f"v {draw(number)} {draw(number)} {draw(number)}"
                for _ in range(draw(st.integers(0, 8)))]
        rows += [f"f {draw(number)} {draw(number)} {draw(number)}"
                 for _ in range(draw(st.integers(0, 12)))]
        return ".obj", "\n".join(rows).encode()
    rows = ["fuzz", f"{draw(number)} {draw(number)}", f"{draw(number)} {draw(number)}",
            f"{draw(number)}"]
    rows += [" ".join(draw(number) for _ in range(3)) for _ in range(draw(st.integers(0, 12)))]
    return ".gdf", "\n".join(rows).encode()


@examples(150)
@given(data=st.data())
def test_mesh_files(worker: Worker, folder: Path, data: Any) -> None:
    suffix, content = data.draw(meshes(folder))
    check(worker, "mesh", _case("mesh", folder / f"fuzz_mesh{suffix}", content))


# --- scenario actions, loaded and run --------------------------------------------------------

TARGETS = ["tank_valves", "valves", "flooding_valves", "crossover_valves", "pumps", "pumps:AP",
           "tank_valves:FS", "P1P.valve", "AS.flood", "AP.pump", "P4S.hole", "holes", "P1P",
           "AP.j1", "nothing", "", "tanks"]
ACTION_VALUES = st.one_of(st.floats(-100.0, 200.0), st.booleans(), st.sampled_from(
    ('"45 deg"', '"1 rad"', '"0.01 m2"', '"5 m"', "nan", '"x"', "[]")))


@st.composite
def action_scenarios(draw: Any) -> str:
    rows = []
    for _ in range(draw(st.integers(0, 4))):
        kind = draw(st.sampled_from(("valve_opening", "pump_speed", "pump_failed", "valve_stuck",
                                     "power_loss", "hole_area", "hole_area", "bogus")))
        value = draw(ACTION_VALUES)
        value = ("true" if value else "false") if isinstance(value, bool) else (
            repr(value) if isinstance(value, float) else value)
        targets = json.dumps(draw(st.lists(st.sampled_from(TARGETS), min_size=0, max_size=3)))
        at = draw(st.sampled_from(("0", "10", "25.5", "59", "60", "-1", '"30 s"', '"1 min"')))
        row = f'[[phase.action]]\nat = {at}\nset = "{kind}"\n'
        if kind != "power_loss" or draw(st.booleans()):
            row += f"targets = {targets}\n"
        if draw(st.integers(0, 5)):
            row += f"value = {value}\n"
        rows.append(row)
    return (
        'kind = "scenario"\nname = "fuzz"\n'
        f"dock = {json.dumps(str(DATA / 'docks' / 'fd150.toml'))}\n"
        '[initial]\nballast = "volumes"\ntank_fill = { tanks = 0.5 }\n'
        '[[hole]]\nname = "P4S.hole"\ntank = "P4S"\narea = "0.05 m2"\n'
        '[solver]\noutput_interval = "10 s"\n'
        '[[phase]]\nname = "p"\nmax_duration = "60 s"\n' + "\n".join(rows)
    )


@examples(12)
@given(text=action_scenarios())
def test_scenario_actions_run(worker: Worker, folder: Path, text: str) -> None:
    check(worker, "actions",
          _case("scenario", folder / "fuzz_actions.toml", text.encode(), simulate=True))


# --- public functions with random arguments --------------------------------------------------

ARGUMENT = st.one_of(
    st.floats(allow_nan=False, allow_infinity=False, min_value=-1e6, max_value=1e6),
    st.sampled_from(("nan", "inf", "-inf")), st.sampled_from((0.0, -1.0, 1e-300, 1e300)),
)


@examples(80)
@given(
    function=st.sampled_from(("box", "wigley", "u_dock", "catenary", "hydrostatics",
                              "equilibrium")),
    args=st.lists(ARGUMENT, min_size=5, max_size=5),
)
def test_public_functions(worker: Worker, function: str, args: list[Any]) -> None:
    count = {"box": 3, "wigley": 4, "u_dock": 5, "catenary": 5, "hydrostatics": 3,
             "equilibrium": 4}[function]
    check(worker, "api", {"kind": "api", "function": function, "args": args[:count]})


def test_binary_ply_with_a_nul_in_its_header(worker: Worker, folder: Path) -> None:
    """Regression case of the offline run: the box's PLY with its comment line ended by NUL.

    CGAL's binary PLY reader segfaulted on it; the mesh reader now checks the header first
    (cpp/src/geometry/mesh_io.cpp) and raises a MeshError.
    """
    data = _box_file(folder, ".ply")
    start = data.index(b"comment")
    end = data.index(b"\n", start)
    case = _case("mesh", folder / "nul_header.ply", data[:end] + b"\x00" + data[end + 1 :])
    result = worker.run(case)
    assert result["outcome"] != "crash", result
