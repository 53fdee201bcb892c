"""The status of a run: :class:`RunStatus`, a ``str``-valued enum.

A run ends ``completed`` (every phase ended by its stop condition or its time limit) or with
a terminal status of the engine: ``dock_sank``, ``capsized``, ``solver_failure`` or
``vessel_slid_off_blocks`` (checked by the engine at every output time; the criteria are
:class:`floatdock.safety.SlideCheck`'s). ``running`` and ``stop_condition`` are the engine's
statuses during a run (``Simulation.status``, ``run_until``'s result).

A member is its string: it compares equal to it (``status == "completed"``), hashes like it,
and ``str()`` and f-strings give the bare value, which is what a results dataset stores in its
``status`` attribute (datasets and files keep plain strings).
"""

from __future__ import annotations

import enum


class RunStatus(str, enum.Enum):
    """The status of a run, or of the engine's simulation while it runs.

    Members are named as their values, like the engine's enums (``RunStatus.completed``).
    """

    running = "running"
    stop_condition = "stop_condition"
    completed = "completed"
    dock_sank = "dock_sank"
    capsized = "capsized"
    solver_failure = "solver_failure"
    vessel_slid_off_blocks = "vessel_slid_off_blocks"

    def __str__(self) -> str:
        return str(self.value)

    def __format__(self, spec: str) -> str:
        return format(str(self.value), spec)

    @property
    def terminal(self) -> bool:
        """Whether the run ended badly (the dock sank, capsized, the solver failed, a slide)."""
        return self in TERMINAL


#: The statuses that end a run before its phases are done.
TERMINAL: frozenset[RunStatus] = frozenset(
    {
        RunStatus.dock_sank,
        RunStatus.capsized,
        RunStatus.solver_failure,
        RunStatus.vessel_slid_off_blocks,
    }
)

__all__ = ["TERMINAL", "RunStatus"]
