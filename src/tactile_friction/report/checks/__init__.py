"""The checks of ``tactile validate``: every published number the model computes.

Each check recomputes a number from the model and compares it with the value the thesis prints
(:mod:`..published` holds the agreement rules, ``data/published_values.csv`` the printed values).
Nothing here is tuned to agree: where the model does not reproduce a number the check says so,
and its note explains why. One module per model level builds its checks; :mod:`.registry` runs
them.
"""

from __future__ import annotations

from .registry import CheckResult, CheckSpec, Computed, all_checks, run_checks

__all__ = ["CheckResult", "CheckSpec", "Computed", "all_checks", "run_checks"]
