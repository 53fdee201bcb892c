"""Regenerate python/floatdock/_core.pyi from the installed module with pybind11-stubgen.

Usage: python scripts/generate_stubs.py [--output PATH]   (default: the committed stub file)
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

DEFAULT = Path(__file__).resolve().parents[1] / "python" / "floatdock" / "_core.pyi"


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
        shutil.copyfile(Path(tmp) / "floatdock" / "_core.pyi", args.output)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
