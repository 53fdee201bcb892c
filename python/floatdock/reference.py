"""Paths of the reference models shipped with floatdock (REFERENCE_DOCK.md)."""

from __future__ import annotations

from pathlib import Path

_INSTALLED = Path(__file__).resolve().parent / "data"
_SOURCE_TREE = Path(__file__).resolve().parents[2] / "data"


def _find(relative: str) -> Path:
    for root in (_INSTALLED, _SOURCE_TREE):
        path = root / relative
        if path.is_file():
            return path
    raise FileNotFoundError(f"reference model '{relative}' is not installed with floatdock")


def reference_dock_path() -> Path:
    """The FD150 dock model file (data/docks/fd150.toml)."""
    return _find("docks/fd150.toml")


def reference_vessel_path() -> Path:
    """The RV115 vessel model file (data/vessels/rv115.toml)."""
    return _find("vessels/rv115.toml")
