"""The engine stays legible: no C++ source over 700 lines, and the coupled system thin.

The coupled DAE is stacked from components (docs/architecture.md, "Coupling components"): the
class that stacks them must not grow back into the system itself, so its implementation stays
under 400 lines; a subsystem that needs more lines needs more files.
"""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
LARGEST = 700
COUPLED_SYSTEM = 400


def _lines(path: Path) -> int:
    return len(path.read_text(encoding="utf-8").splitlines())


def test_no_cpp_source_is_over_700_lines() -> None:
    sources = [
        p
        for folder in ("cpp", "tests/cpp", "benchmarks")
        for p in (ROOT / folder).rglob("*")
        if p.suffix in (".cpp", ".hpp", ".h")
    ]
    assert sources
    long = {str(p.relative_to(ROOT)): _lines(p) for p in sources if _lines(p) >= LARGEST}
    assert not long, f"C++ files of {LARGEST} lines or more: {long}"


def test_the_coupled_system_only_stacks_its_components() -> None:
    path = ROOT / "cpp" / "src" / "simulation" / "coupled_system.cpp"
    assert _lines(path) < COUPLED_SYSTEM
