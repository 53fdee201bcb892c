"""Fixtures and collection hooks shared by both pytest suites (tests/python, tests/validation).

Shipped scenarios that several test modules run to their end (the controlled docking is run by
test_ballast_control, test_coupled_conservation and test_report) are run once per test session
(once per pytest-xdist worker) through the session fixture ``shipped_runs``; each module makes
its own dataset from the shared run (``ScenarioRun.dataset``), the one ``fd.simulate`` returns,
so its assertions see what they saw before.

Under pytest-xdist (``scripts/quickstart`` runs ``-n auto --dist loadgroup``) each test module
stays on one worker, so that its module-scoped fixtures run once, and the modules that use
``shipped_runs`` stay together on one worker, so that each shared run is made once: see
``pytest_collection_modifyitems``.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any

import pytest

import floatdock as fd
from floatdock.results import results_dataset

SCENARIOS = Path(__file__).resolve().parents[1] / "data" / "scenarios"


@dataclasses.dataclass(frozen=True)
class ScenarioRun:
    """A scenario and what ``fd.run_scenario`` returned for it (the simulation is not re-run)."""

    scenario: fd.Scenario
    sim: Any
    assembly: Any
    phases: list[Any]
    status: str
    message: str

    def dataset(self, **kwargs: Any) -> Any:
        """A new results dataset of the run: ``fd.simulate``'s (``results_dataset`` options)."""
        return results_dataset(
            self.sim, self.scenario, self.phases, self.status, self.message, **kwargs
        )


class ShippedRuns:
    """Shipped scenarios (data/scenarios) run to their end, each once: ``runs("ballasting")``."""

    def __init__(self) -> None:
        self._runs: dict[Path, ScenarioRun] = {}

    def __call__(self, name: str | Path) -> ScenarioRun:
        """The run of data/scenarios/NAME.toml (or of that file's path)."""
        path = Path(name) if Path(name).suffix == ".toml" else SCENARIOS / f"{name}.toml"
        path = path.resolve()
        if path not in self._runs:
            scenario = fd.load_scenario(path)
            self._runs[path] = ScenarioRun(scenario, *fd.run_scenario(scenario))
        return self._runs[path]


@pytest.fixture(scope="session")
def shipped_runs() -> ShippedRuns:
    """The session's shared runs of shipped scenarios (module docstring)."""
    return ShippedRuns()


#: The longest xdist groups, started first under pytest-xdist (scripts/quickstart passes
#: --no-loadscope-reorder, so the workers take the groups in collection order): the pump-failure
#: study (a 13-case sweep on 2 processes, about 10 CPU-minutes) and the shared runs.
FIRST_GROUPS = ("tests/validation/test_pump_failure_study.py", "shipped_runs")


@pytest.hookimpl(tryfirst=True)  # before pytest-xdist's own hook, which reads the groups
def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """Give every test its xdist group: its module's, or "shipped_runs" (module docstring).

    Only ``--dist loadgroup`` reads the marks; without pytest-xdist they change nothing. In an
    xdist worker the longest groups (FIRST_GROUPS) are moved to the front, so that they do not
    start last and hold the run up alone.
    """
    sharing = {item.path for item in items if "shipped_runs" in item.fixturenames}
    groups: dict[int, str] = {}
    for item in items:
        group = "shipped_runs" if item.path in sharing else item.nodeid.split("::")[0]
        item.add_marker(pytest.mark.xdist_group(group))
        groups[id(item)] = group
    if hasattr(config, "workerinput"):
        rank = {group: k for k, group in enumerate(FIRST_GROUPS)}
        items.sort(key=lambda item: rank.get(groups[id(item)], len(rank)))  # stable
