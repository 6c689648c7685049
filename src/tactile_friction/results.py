"""Common machinery of model results: units in field metadata, validity, JSON export."""

from __future__ import annotations

import dataclasses
import functools

import numpy as np

from .validity import RESULT_FIELDS, describe, evaluate_results, is_valid

__all__ = ["ResultMixin", "quantity_field"]


_NO_DEFAULT = object()


def quantity_field(unit: str, doc: str = "", default=_NO_DEFAULT):
    """A dataclass field whose metadata states its unit (pvlib style).

    Parameters
    ----------
    unit : str
        Unit of the field's values (``"m"``, ``"1"`` for dimensionless).
    doc : str
        Short description, e.g. the equation the field comes from.
    default : optional
        A default value (a field added after the required ones).
    """
    if default is _NO_DEFAULT:
        return dataclasses.field(metadata={"unit": unit, "doc": doc})
    return dataclasses.field(default=default, metadata={"unit": unit, "doc": doc})


def _jsonable(value):
    arr = np.asarray(value)
    if arr.dtype.kind in "fc":
        if arr.ndim == 0:
            v = float(arr)
            return v if np.isfinite(v) else None
        return [(_jsonable(v)) for v in arr.tolist()] if arr.ndim > 1 else \
            [float(v) if np.isfinite(v) else None for v in arr.tolist()]
    if arr.dtype.kind in "iub":
        return arr.tolist()
    return value


@functools.cache
def _checked_fields(cls) -> tuple[str, ...]:
    """The fields of result class ``cls`` that :func:`~tactile_friction.validity.evaluate_results`
    checks (those named in ``validity.RESULT_FIELDS``)."""
    names = {f.name for f in dataclasses.fields(cls)}
    return tuple(name for name in RESULT_FIELDS if name in names)


class ResultMixin:
    """Shared behaviour: ``valid``, ``warnings``, ``units()`` and ``to_dict()``.

    Constructing a result (a dataclass with this mixin) adds the result checks of
    :func:`tactile_friction.validity.evaluate_results` to its ``validity_flags``: a key result
    (``validity.RESULT_FIELDS``) that is not finite although the inputs are, a friction
    coefficient above 5, a contact ratio at or beyond 1. Every model chain gets them here, in
    one place.
    """

    validity_flags: np.ndarray
    inputs: dict

    def __post_init__(self):
        flags = getattr(self, "validity_flags", None)
        if flags is None:
            return
        fields = {name: getattr(self, name) for name in _checked_fields(type(self))}
        checked = evaluate_results(flags, **fields)
        if checked is not flags:
            object.__setattr__(self, "validity_flags", checked)     # frozen dataclasses too

    @property
    def valid(self):
        """True where no model assumption of severity 'invalid' is violated."""
        return is_valid(self.validity_flags)

    @property
    def warnings(self):
        """Reasons per result: a list of strings for a scalar result, nested lists for arrays."""
        f = np.asarray(self.validity_flags)
        if f.ndim == 0:
            return describe(int(f))
        return [describe(int(v)) for v in f.ravel()]

    @classmethod
    def units(cls) -> dict[str, str]:
        """Unit of every numeric field."""
        return {f.name: f.metadata["unit"] for f in dataclasses.fields(cls)
                if "unit" in f.metadata}

    def to_dict(self) -> dict:
        """Plain-Python dictionary of every field, ``valid`` and ``warnings`` (SI values)."""
        out = {}
        for f in dataclasses.fields(self):
            if f.name in ("validity_flags", "inputs"):
                continue
            out[f.name] = _jsonable(getattr(self, f.name))
        v = self.valid
        out["valid"] = bool(v) if np.ndim(v) == 0 else np.asarray(v).tolist()
        out["warnings"] = self.warnings
        out["inputs"] = {k: _jsonable(v) if not isinstance(v, str) else v
                         for k, v in self.inputs.items()}
        return out
