"""Bundled data tables with their provenance (CSV; SI units; a ``source`` column per row)."""

from __future__ import annotations

import csv
from functools import cache
from importlib import resources

__all__ = ["read_table"]


@cache
def _read(name: str) -> tuple[dict[str, str], ...]:
    text = resources.files(__package__).joinpath(f"{name}.csv").read_text(encoding="utf-8")
    lines = [line for line in text.splitlines() if line.strip() and not line.startswith("#")]
    return tuple(dict(row) for row in csv.DictReader(lines))


def read_table(name: str) -> list[dict[str, str]]:
    """Rows of the bundled table ``name`` (without ``.csv``) as dictionaries of text.

    Parameters
    ----------
    name : str
        Table name, e.g. ``textures`` for ``data/textures.csv``.
    """
    return [dict(row) for row in _read(name)]
