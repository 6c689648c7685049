"""Common machinery of model results: units in field metadata, validity, JSON export."""

from __future__ import annotations

import dataclasses
import functools
from typing import ClassVar

import numpy as np

from .units import validated
from .validity import RESULT_FIELDS, describe, evaluate_results, is_valid

__all__ = ["ResultMixin", "derived_field", "quantity_field", "resolve_derived"]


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


def derived_field(unit: str, doc: str = ""):
    """A dataclass field computed from the others on first access (and then kept).

    A large chain result stores the few fields the others follow from (the fingerpad chain:
    its friction coefficient) and derives the others from them and its inputs when they are
    read, by the chain's own functions: a result over 10^6 points then writes one array to
    memory instead of sixteen, and a caller that reads a few fields pays for those only. The
    field is listed by ``dataclasses.fields`` with its unit, read like any other
    (``to_dict``, ``getattr``), and not an ``__init__`` argument; the class states how it is
    computed in ``DERIVED`` (see :func:`resolve_derived`).

    Parameters
    ----------
    unit : str
        Unit of the field's values.
    doc : str
        Short description, e.g. the equation the field comes from.
    """
    return dataclasses.field(init=False, compare=False,
                             metadata={"unit": unit, "doc": doc, "derived": True})


def resolve_derived(name: str, values, rules: dict):
    """Value ``name`` from ``values``, computing it (and what it needs) by ``rules`` if absent.

    The one place derived quantities are computed, for a chain's blocks (the validity checks)
    and for a result's fields read later: the same operations in the same order, so the same
    bits.

    Parameters
    ----------
    name : str
        The quantity.
    values : MutableMapping
        Known values; what is computed is added to it.
    rules : dict
        name -> (names of its arguments, function of them).
    """
    try:
        return values[name]
    except KeyError:
        pass
    arguments, function = rules[name]
    args = []
    for a in arguments:
        try:
            args.append(values[a])
        except KeyError:
            args.append(resolve_derived(a, values, rules))
    value = values[name] = function(*args)
    return value


class _Known:
    """The values a result's derived fields are computed from: the instance's own attributes
    (stored fields, derived fields already read), then its ``_sources`` (the checked chain
    inputs and the quantities the chain computed on the way), which are never written. What
    is computed on the way is kept in the instance's own scratch dict (in the shape it has);
    the field read is kept on the instance, in the result's shape, by
    ``ResultMixin.__getattr__``."""

    __slots__ = ("own", "sources", "scratch")

    def __init__(self, own: dict, sources: dict, scratch: dict):
        self.own, self.sources, self.scratch = own, sources, scratch

    def __getitem__(self, name):
        # the scratch first: it holds a value in the shape it was computed in (a number
        # where the result's field is its broadcast view), so a field read later computes
        # in that shape too, whichever was read first
        if name in self.scratch:
            return self.scratch[name]
        if name in self.own:
            return self.own[name]
        return self.sources[name]

    def __setitem__(self, name, value):
        self.scratch[name] = value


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


@functools.cache
def _derived_fields(cls) -> frozenset:
    """The :func:`derived_field` names of result class ``cls``."""
    return frozenset(f.name for f in dataclasses.fields(cls) if f.metadata.get("derived"))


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
    #: How each :func:`derived_field` is computed: name -> (names of its arguments, function)
    #: (:func:`resolve_derived`); the arguments are fields or keys of ``_sources``.
    DERIVED: ClassVar[dict] = {}

    def __getattr__(self, name):
        # only reached for an attribute that is not set: a derived field not yet read
        if name not in _derived_fields(type(self)):
            raise AttributeError(f"{type(self).__name__!r} object has no attribute {name!r}")
        rules = type(self).DERIVED
        own = self.__dict__           # written directly: the dataclass may be frozen
        scratch = own.get("_scratch")
        if scratch is None:
            scratch = own["_scratch"] = {}
        shape = np.shape(own.get("validity_flags"))
        if not shape and name in scratch:
            # a scalar result whose chain kept the floats it computed: every derived field
            # among them made a numpy scalar at once (one array), as the stored fields are
            names = [k for k in _derived_fields(type(self)) if k in scratch and k not in own]
            own.update(zip(names, np.array([scratch[k] for k in names], dtype=float), strict=True))
            return own[name]
        with validated():       # from checked inputs and the chain's own results
            value = resolve_derived(name, _Known(own, own.get("_sources") or {}, scratch),
                                    rules)
        if not shape:
            value = np.float64(value)       # a numpy scalar, as the stored fields are
        elif np.shape(value) != shape:
            value = np.broadcast_to(value, shape)
        own[name] = value
        return value

    @classmethod
    def with_known(cls, known: dict, **fields):
        """The result of ``fields`` whose derived fields in ``known`` are computed already
        (a chain that computed them on the way): they are set before ``__init__``, so that its
        checks read them rather than derive them again.

        Parameters
        ----------
        known : dict
            Derived fields (:func:`derived_field`) by name, each of the result's shape; and
            ``_results_checked``: True when the chain made the result checks
            (``validity.evaluate_results``) itself.
        **fields
            The ``__init__`` arguments.
        """
        result = cls.__new__(cls)
        result.__dict__.update(known)
        result.__init__(**fields)
        return result

    def __post_init__(self):
        flags = getattr(self, "validity_flags", None)
        # a chain that made the result checks itself says so (with_known; once: a copy made
        # by dataclasses.replace is checked again)
        if flags is None or self.__dict__.pop("_results_checked", False):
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
            if f.name in ("validity_flags", "inputs") or f.name.startswith("_"):
                continue
            out[f.name] = _jsonable(getattr(self, f.name))
        v = self.valid
        out["valid"] = bool(v) if np.ndim(v) == 0 else np.asarray(v).tolist()
        out["warnings"] = self.warnings
        out["inputs"] = {k: _jsonable(v) if not isinstance(v, str) else v
                         for k, v in self.inputs.items()}
        return out
