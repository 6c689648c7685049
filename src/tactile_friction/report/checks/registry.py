"""The registry of ``tactile validate``: what a check is, what it computes, how it is run.

A :class:`CheckSpec` pairs a printed value (:class:`~..published.Published`) with a function
returning :class:`Computed`. The level modules (``skin``, ``probe``, ``texture``, ``scaling``,
``paper_a``, ``literature``) each build their checks in ``checks()``; :func:`all_checks`
assembles them on first use, so importing this package evaluates no model and reads no table.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache

from ..published import Published, published_for

__all__ = ["CheckResult", "CheckSpec", "Computed", "all_checks", "printed_check", "run_checks"]


@dataclass(frozen=True)
class Computed:
    """What a check computes.

    ``agrees`` is set by checks that decide agreement themselves (a measured value inside a
    band the model computes); otherwise the published rule decides. ``reference`` is set where
    the value compared with is itself computed from the model (the layered curve the Ch 2.3
    power laws are said to describe): it takes the place of the published ``value``, which the
    printed entry then leaves blank.
    """

    value: float
    note: str
    agrees: bool | None = None
    reference: float | None = None


@dataclass(frozen=True)
class CheckSpec:
    """A published number and the function that recomputes it."""

    id: str
    description: str
    unit: str
    published: Published
    compute: Callable[[], Computed]
    group: str


@dataclass(frozen=True)
class CheckResult:
    """A check evaluated: the computed value against the published one."""

    id: str
    description: str
    published: Published
    computed: float
    unit: str
    agrees: bool
    note: str
    group: str

    def as_json(self) -> dict:
        return {"id": self.id, "description": self.description,
                "published": self.published.as_json(), "computed": self.computed,
                "unit": self.unit, "agrees": self.agrees, "note": self.note,
                "group": self.group}


def printed_check(id: str, description: str, unit: str, compute: Callable[[], Computed], *,
                  group: str) -> CheckSpec:
    """A check whose published value is the row ``id`` of ``data/published_values.csv``.

    Parameters
    ----------
    id, description, unit : str
        Identifier, what is computed, unit of the computed value.
    compute : callable
        Returns the :class:`Computed` value and note.
    group : str
        Model level the check belongs to (a section of the report).
    """
    return CheckSpec(id, description, unit, published_for(id), compute, group)


@cache
def _assembled() -> tuple[CheckSpec, ...]:
    from . import literature, paper_a, probe, scaling, skin, texture

    levels = (skin, probe, texture, scaling, paper_a, literature)
    return tuple(spec for level in levels for spec in level.checks())


def all_checks() -> list[CheckSpec]:
    """Every check, level by level (built once, on first call; a new list each call)."""
    return list(_assembled())


def _evaluate(spec: CheckSpec) -> CheckResult:
    out = spec.compute()
    published = spec.published
    if out.reference is not None:
        if published.value is not None:
            raise ValueError(f"{spec.id}: a computed reference and a printed value")
        published = dataclasses.replace(published, value=out.reference)
    computed = float(out.value)
    agrees = published.agrees(computed) if out.agrees is None else bool(out.agrees)
    return CheckResult(spec.id, spec.description, published, computed, spec.unit, agrees,
                       out.note, spec.group)


def run_checks(specs: list[CheckSpec] | None = None, progress=None) -> list[CheckResult]:
    """Evaluate checks in order.

    Parameters
    ----------
    specs : list of CheckSpec, optional
        The checks to run; all of :func:`all_checks` by default.
    progress : callable, optional
        Called with each check's id after it is evaluated.
    """
    results = []
    for spec in all_checks() if specs is None else specs:
        results.append(_evaluate(spec))
        if progress is not None:
            progress(spec.id)
    return results
