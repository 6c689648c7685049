"""Units at the boundaries and checked numeric input.

Inside the package every quantity is a float or a numpy array in SI units. At the boundaries
(the command line, the Python API, the small objects) a value may also be a :mod:`pint`
quantity or a text with its unit (``"5 um"``, ``"20mN/m"``, ``"1N"``); :func:`as_si` converts
it and checks it, and raises :class:`InputError` naming the parameter, the value and the valid
range when it is unusable.

NaN policy (documented in ``docs/nomenclature.md``): the pure functions of the physics modules
let NaN through so that an array with missing entries gives NaN in those places (as pvlib
does); the model chains do the same for their array inputs and mark those elements invalid
with a warning naming the parameter (:func:`tactile_friction.validity.flag_non_finite`); the
objects, the API boundary (``predict``) and the command line reject NaN with an error.

Reading a text (conventions page, "Values")
-------------------------------------------
A text is read by a strict grammar, never by pint's expression parser (which drops commas,
evaluates ``5 - 3`` and reads ``5.5.5`` as a product):

* **One value** is ``NUMBER [spaces] UNIT``. NUMBER is
  ``[sign] (digits [. digits] | . digits) [(e|E) [sign] digits]`` in ASCII digits; a sign is
  ``+``, ``-`` or the Unicode minus ``−`` (U+2212, read as ``-``). ``nan`` and ``inf`` are read
  as numbers so that the range check names them (and refuses them unless NaN is allowed).
  Accepted, for example: ``5um``, ``5 um``, ``5 µm``, ``5e-6 m``, ``1e-3 m``, ``.5mm``,
  ``0.005mm``, ``20 mN/m``, ``47kPa``, ``97AU``, ``30deg``, ``1.5 N``, ``10 mm/s``,
  ``0.17 Pa*s``, ``0.17 Pa·s``, ``1.68 /mm``, ``1 N/m^(1/2)``, ``60 mm^2``, ``60 mm**2``,
  ``+3``, ``-0.7``, ``−0.7``.
  Refused, with the parameter, the text, what is wrong and an example: ``5.um`` and ``5.``
  (a decimal point needs a digit after it), ``5,5um`` and ``1,000 m`` (decimal comma: use a
  decimal point; a comma never groups digits), ``5.5.5um`` (two decimal points), ``5 − 3``,
  ``5*2 um``, ``2 um + 3 um``, ``5 um/2`` (an expression), ``5 um 3`` (a second number),
  ``0.2N,0.5N`` (a list: give one value), ``1N:2N`` (a range: give one value), ``5 um)`` and
  ``5 um;`` (text left over), ``1_000 m``, ``5`` for a quantity (no unit) and ``0.5 um`` for a
  dimensionless parameter.
* **UNIT** is a unit expression only: unit words (letters, ``_``, ``°``; ``µ`` and ``μ`` read
  as ``u``) joined by ``*``, ``·``, ``/`` or spaces, parentheses, and powers ``^`` or ``**``
  followed by a number (``m^2``, ``m^-1``, ``m^(1/2)``, ``m^(−1/2)``); a leading ``/`` is a
  reciprocal (``/mm``). No number outside a power, no ``+`` or ``-`` outside a power, no comma.
  The value is ``float(NUMBER) * factor``, the factor from that unit to the SI unit computed
  once per pair (cached); a factor 1/10^k (a prefix: ``um``, ``mm^2``) divides by 10^k
  instead, so that ``5um`` is ``5e-06`` as written, not ``5 * 1e-06 =
  4.9999999999999996e-06``, and a factor within 1e-13 of 10^k is 10^k exactly.
* **Without pint** (issue 14): a unit made of the SI symbols ``m g s N Pa J W Hz K`` with the
  prefixes ``P T G M k h d c m u n p f`` (``µ``, ``μ``: ``u``), joined as above with whole or
  dyadic powers (``m^2``, ``m^-1``, ``m^(1/2)``), and a target unit of that kind, are
  converted by a table of powers of ten and a dimension check over m, kg, s and K, without
  importing pint (which costs about half a second): ``5 um``, ``20 mN/m``, ``1N``, ``47kPa``,
  ``1.5e-8 kg/m^2``. The result is the one pint gives, bit for bit. Any other word (``meter``,
  ``micrometer``, ``inch``, ``min``, ``h``, ``AU``, ``deg``, ``degC``, ``cd``), prefix
  (``da``, ``E``, ``a``) or power (``m^(1/3)``), or a factor that is not a whole power of ten
  (``mm^(1/2)`` to ``m^(1/2)``), goes to pint as a unit (parsed once per text, cached).
  An offset unit (``degC``, ``degF``) is converted by pint itself (``20 degC`` is 293.15 K);
  no parameter of the package is a temperature, so this matters only for a ``K`` target.
* A **dimensionless** parameter (unit ``""`` or ``"1"``) takes a plain NUMBER (``0.55``,
  ``-0.7``, ``−0.7``, ``+3``, ``1e-3``): no unit, no percent, no expression.
* One value is at most 200 characters (its unit at most 64); a longer text is refused at once,
  so reading is linear in the length of the text.
* A **list** (:func:`parse_list`) separates values with commas, each a value as above; in a
  quantity parameter every element carries its unit (``0.2N,0.5N,1N``), so ``5,5um`` is
  refused (its first element has no unit), never read as 55 um. An empty element (``1N,,2N``,
  ``1N,``) is refused. In a dimensionless parameter ``0,5`` is the list (0, 5): a comma always
  separates values there.
* A **range** (:func:`parse_range`) is ``START:STOP[:COUNT[:lin|log]]``, START and STOP each
  one value as above, COUNT a whole number (ASCII digits) from 2 to 10^8. It is linearly
  spaced (``1N:3N:3`` is 1, 2, 3 N) unless the fourth field says ``log``
  (``1N:100N:3:log`` is 1, 10, 100 N), in every command.
* :func:`parse_values` reads any of the three: a range when the text holds ``:``, a list when
  it holds ``,``, else one value.
"""

from __future__ import annotations

import contextvars
import math
import re
from functools import lru_cache
from typing import Any

import numpy as np

__all__ = ["InputError", "as_si", "check_array", "format_range", "grid_shape", "length_pair",
           "lookup", "parse_list", "parse_range", "parse_values", "ureg", "validated"]


class InputError(ValueError):
    r"""An input that cannot be used: wrong unit, out of range, NaN, unknown name.

    Its message is one line (the conventions page): a line break that a quoted input brings
    into a suggestion is written as ``\n``.
    """

    def __init__(self, message="", *args):
        if isinstance(message, str) and ("\n" in message or "\r" in message):
            message = message.replace("\r", "\\r").replace("\n", "\\n")
        super().__init__(message, *args)


@lru_cache(maxsize=1)
def _registry():
    import pint

    reg = pint.UnitRegistry(on_redefinition="ignore")
    # Corneometer readings (Ch 4.1.2) in arbitrary units, a dimension of their own so that a
    # hydration is never taken for a plain number; pint's own "AU" (absorbance) is replaced.
    reg.define("corneometer_unit = [hydration] = AU")
    return reg


def ureg():
    """The package's pint unit registry (created on first use)."""
    return _registry()


def format_range(minimum: float | None, maximum: float | None, unit: str,
                 min_inclusive: bool = False, max_inclusive: bool = True) -> str:
    """Human-readable text of a valid range, e.g. ``> 0 m`` or ``0 to 1``.

    Parameters
    ----------
    minimum, maximum : float or None
        Bounds (None: unbounded on that side).
    unit : str
        Unit appended to the bounds (none for ``""`` and ``"1"``).
    min_inclusive, max_inclusive : bool
        Whether each bound is allowed.
    """
    u = f" {unit}" if unit and unit != "1" else ""
    if minimum is not None and maximum is not None:
        lo = ">=" if min_inclusive else ">"
        hi = "<=" if max_inclusive else "<"
        return f"{lo} {minimum:g}{u} and {hi} {maximum:g}{u}"
    if minimum is not None:
        return f"{'>=' if min_inclusive else '>'} {minimum:g}{u} (finite)"
    if maximum is not None:
        return f"{'<=' if max_inclusive else '<'} {maximum:g}{u}"
    return "a finite number"


#: True inside :class:`validated`: the inputs were checked at a model chain's boundary.
_VALIDATED = contextvars.ContextVar("tactile_friction_validated", default=False)


class validated:
    """Context in which :func:`check_array` trusts its input: checked once, at the boundary.

    A model chain checks each of its inputs once (``validity.ChainInputs``) and then computes
    through the level functions, each of which checks its own arguments with
    :func:`check_array` when called on its own. Inside this context those checks are skipped:
    ``check_array`` returns its argument as a float array (a ``numpy.float64`` for a 0-d
    array; a plain ``float`` as it is, so that a scalar chain computes in Python floats) and
    raises nothing. The values
    a chain derives from checked inputs are in range by construction (positive loads, radii,
    areas); a NaN passes through as it does anyway. The state is a context variable: other
    threads and tasks are unaffected.

    Examples
    --------
    >>> with validated():
    ...     check_array(-1.0, "radius", "m")      # no check here: the caller vouches for it
    -1.0
    """

    __slots__ = ("_token",)

    @staticmethod
    def active() -> bool:
        """True inside the context: a function may then skip the checks of its arguments'
        values too (not only of their ranges), e.g. the pull-off margin of Eq 2.25."""
        return _VALIDATED.get()

    def __enter__(self):
        self._token = _VALIDATED.set(True)
        return self

    def __exit__(self, *exc):
        _VALIDATED.reset(self._token)
        return False


def _in_range(lo: float, hi: float, minimum, maximum, min_inclusive, max_inclusive) -> bool:
    """True when every value within [lo, hi] is finite and in range (False for a NaN bound)."""
    if not (-math.inf < lo and hi < math.inf):           # also False for NaN
        return False
    if minimum is not None and not (lo >= minimum if min_inclusive else lo > minimum):
        return False
    return maximum is None or (hi <= maximum if max_inclusive else hi < maximum)


def check_array(x: Any, name: str, unit: str = "", *, minimum: float | None = 0.0,
                maximum: float | None = None, min_inclusive: bool = False,
                max_inclusive: bool = True, allow_nan: bool = True) -> np.ndarray:
    """Return ``x`` as a float array after checking its range.

    Used by the pure physics functions: NaN passes through when ``allow_nan`` (it yields NaN
    results); infinities and finite values outside the range raise :class:`InputError`.

    Parameters
    ----------
    x : array_like
        Value in SI.
    name : str
        Parameter name used in error messages.
    unit : str
        SI unit, for messages.
    minimum, maximum : float or None
        Valid range (exclusive minimum by default: quantities are positive).
    min_inclusive, max_inclusive : bool
        Whether each bound is allowed.
    allow_nan : bool
        Let NaN through (default) or raise.

    Notes
    -----
    Inside :class:`validated` the check is skipped (the input was checked at a chain's
    boundary), and a plain ``float`` is returned as it is. Otherwise an array whose smallest
    and largest elements are finite and in range is accepted after two reductions (no
    temporaries); anything else takes the element-wise path that finds the offending element.
    """
    if _VALIDATED.get():
        if type(x) is float:        # a plain number stays one (a scalar chain computes
            return x                # in Python floats: docs/performance.md)
        arr = np.asarray(x, dtype=float)
        return arr if arr.ndim else arr[()]
    arr = np.asarray(x, dtype=float)
    if arr.ndim == 0:
        v = float(arr)
        if _in_range(v, v, minimum, maximum, min_inclusive, max_inclusive):
            return arr
    elif arr.size and _in_range(float(arr.min()), float(arr.max()), minimum, maximum,
                                min_inclusive, max_inclusive):
        return arr
    nan = np.isnan(arr)
    if nan.any() and not allow_nan:
        raise InputError(f"{name} = nan is not a number: expected "
                         f"{format_range(minimum, maximum, unit, min_inclusive, max_inclusive)}")
    bad = np.isinf(arr)
    if minimum is not None:
        bad |= (arr < minimum) if min_inclusive else (arr <= minimum)
    if maximum is not None:
        bad |= (arr > maximum) if max_inclusive else (arr >= maximum)
    bad &= ~nan
    if bad.any():
        value = arr[bad].flat[0] if arr.ndim else float(arr)
        u = f" {unit}" if unit and unit != "1" else ""
        raise InputError(f"{name} = {value:g}{u} is out of range: expected "
                         f"{format_range(minimum, maximum, unit, min_inclusive, max_inclusive)}")
    return arr


_EXAMPLES = {"m": "5 um", "N": "1 N", "Pa": "47 kPa", "N/m": "20 mN/m", "m/s": "10 mm/s",
             "Pa*s": "0.17 Pa*s", "kg/m^3": "900 kg/m^3", "kg/m^2": "1.5e-8 kg/m^2",
             "1/m": "1.68 /mm", "1/m^2": "11.7 /mm^2", "s": "1 s", "m^2": "60 mm^2",
             "N/m^(1/2)": "1 N/m^(1/2)", "AU": "97 AU", "": "0.5", "1": "0.5", "rad": "30 deg",
             "Hz": "1 kHz", "byte": "10 MB"}
_NAMES = {"m": "length", "N": "force", "Pa": "pressure or modulus", "N/m": "surface energy",
          "m/s": "velocity", "1/m": "line density", "1/m^2": "areal density", "s": "time",
          "m^2": "area", "AU": "Corneometer reading", "rad": "angle", "Hz": "frequency",
          "byte": "size"}


def _example(unit: str) -> str:
    return _EXAMPLES.get(unit, f"1 {unit}")


def _example_unit(unit: str) -> str:
    return _example(unit).split(" ", 1)[1] if " " in _example(unit) else unit


def _dimension_name(unit: str) -> str:
    return f"{_NAMES.get(unit, 'quantity')} in units convertible to {unit}"


# --- reading a text: the strict grammar of the module docstring -------------------------------

#: The longest text of one value, and of its unit, that is read (a longer one is refused at once).
_MAX_TEXT = 200
_MAX_UNIT = 64
_MINUS = "\u2212"

_NUMBER = re.compile(r"[+\-\u2212]?(?:(?:[0-9]+(?:\.[0-9]+)?|\.[0-9]+)(?:[eE][+\-\u2212]?[0-9]+)?"
                     r"|(?i:nan|inf(?:inity)?)(?![^\W\d_]))")
#: The leading run of digits and points (two points in it: "5.5.5um").
_HEAD = re.compile(r"[+\-\u2212]?[0-9.]*")
#: One comma between a whole number and a digit: "5,5um", "2,5 um", "0,5 N", ",5 um".
_DECIMAL_COMMA = re.compile(r"[+\-\u2212]?[0-9]*,[0-9]")
_WHOLE = re.compile(r"[+\-\u2212]?[0-9]+")
_COUNT = re.compile(r"[0-9]+")

_TOKEN = re.compile(r"""\s*(?:
      (?P<word>(?:[^\W\d_]|°)(?:[^\W\d]|°)*)      # a unit word: letters, _, °, ², µ ...
    | (?P<pow>\*\*|\^)
    | (?P<mul>[*·⋅])
    | (?P<div>/)
    | (?P<lp>\()
    | (?P<rp>\))
    | (?P<num>[0-9]+(?:\.[0-9]+)?)
    | (?P<sign>[+\-\u2212])
    | (?P<other>\S))""", re.VERBOSE)


class _Refusal(Exception):
    """Why a text is not a value: the words that follow ``NAME = 'TEXT'`` in the message."""

    def __init__(self, problem: str, kind: str = ""):
        super().__init__(problem)
        self.kind = kind


class _UnitSyntax(Exception):
    def __init__(self, kind: str, at: int):
        super().__init__(kind)
        self.kind = kind            # "expression", "incomplete" or "leftover"
        self.at = at                # where in the unit text


def _unit_syntax(text: str) -> str:
    """The unit text checked against the unit grammar and spelled for pint.

    Grammar: ``expr := ['/'] term ((['*' | '/']) term)*``, ``term := (word | '(' expr ')')
    [('^' | '**') exponent]``, ``exponent := number | '(' number ['/' number] ')'`` with
    ``number := [sign] digits ['.' digits]``. Raises :class:`_UnitSyntax` (``expression`` for
    a number or sign out of place or an operator before one, ``incomplete`` for a unit that
    ends too early, ``leftover`` for anything else).
    """
    toks: list[tuple[str, str, int]] = []
    pos = 0
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if m is None:                       # only trailing whitespace is left
            break
        kind = m.lastgroup or "other"
        toks.append((kind, m.group(kind), m.start(kind)))
        pos = m.end()
    out: list[str] = []
    i = 0

    def peek() -> str | None:
        return toks[i][0] if i < len(toks) else None

    def fail():
        if i >= len(toks):
            raise _UnitSyntax("incomplete", len(text))
        k = toks[i][0]
        after = toks[i + 1][0] if i + 1 < len(toks) else None
        numeric = k in ("num", "sign") or k in ("mul", "div", "pow") and after in ("num", "sign")
        raise _UnitSyntax("expression" if numeric else "leftover", toks[i][2])

    def take() -> str:
        nonlocal i
        i += 1
        return toks[i - 1][1]

    def number():
        sign = ""
        if peek() == "sign":
            sign = "" if take() == "+" else "-"
        if peek() != "num":
            fail()
        out.append(sign + take())

    def exponent():
        if peek() == "lp":
            out.append(take())
            number()
            if peek() == "div":
                out.append(take())
                number()
            if peek() != "rp":
                fail()
            out.append(take())
        else:
            number()

    def term():
        k = peek()
        if k == "word":
            out.append(take().replace("µ", "u").replace("μ", "u"))
        elif k == "lp":
            out.append(take())
            expr(top=False)
            if peek() != "rp":
                fail()
            out.append(take())
        else:
            fail()
        if peek() == "pow":
            take()
            out.append("**")
            exponent()

    def expr(top: bool):
        if top and peek() == "div":
            out.append("1")
            out.append(take())
        term()
        while True:
            k = peek()
            if k in ("mul", "div"):
                out.append("*" if take() != "/" else "/")
                term()
            elif k in ("word", "lp"):       # a space between unit words: a product
                term()
            else:
                break

    expr(top=True)
    if i < len(toks):
        fail()
    return " ".join(out)


@lru_cache(maxsize=4096)
def _syntax(text: str) -> tuple[str, str, int]:
    """``(pint spelling, "", 0)`` of a unit text, or ``("", kind, position)`` (cached)."""
    try:
        return _unit_syntax(text), "", 0
    except _UnitSyntax as exc:
        return "", exc.kind, exc.at


@lru_cache(maxsize=1024)
def _pint_unit(text: str) -> Any:
    """The pint unit of a unit text (``"1"`` and ``""``: dimensionless); cached by text."""
    return ureg().Unit(text if text not in ("", "1") else "dimensionless")


# --- the pint-free fast path (issue 14) -------------------------------------------------------
#
# Units made of SI symbols with SI prefixes are 10^k times a product of SI base units, so their
# factor to another such unit is a power of ten and a dimension check over (m, kg, s, K):
# no need to import pint (~0.3 s) and build its registry (~0.3 s) for "5 um" or "20 mN/m".
# Anything else (unit names, non-SI units, offsets, other prefixes) goes to pint unchanged.

#: Symbols read without pint: (power of ten to the SI unit, exponents of the SI base units
#: m, kg, s and K: the dimension vector).
_FAST_SYMBOLS: dict[str, tuple[int, tuple[int, int, int, int]]] = {
    "m": (0, (1, 0, 0, 0)), "g": (-3, (0, 1, 0, 0)), "s": (0, (0, 0, 1, 0)),
    "N": (0, (1, 1, -2, 0)), "Pa": (0, (-1, 1, -2, 0)), "J": (0, (2, 1, -2, 0)),
    "W": (0, (2, 1, -3, 0)), "Hz": (0, (0, 0, -1, 0)), "K": (0, (0, 0, 0, 1)),
}

#: SI prefixes read without pint (``µ`` and ``μ`` are spelled ``u`` by :func:`_unit_syntax`);
#: ``da``, ``E``, ``a`` and the rest go to pint.
_FAST_PREFIXES = {"P": 15, "T": 12, "G": 9, "M": 6, "k": 3, "h": 2, "d": -1, "c": -2, "m": -3,
                  "u": -6, "n": -9, "p": -12, "f": -15}

#: Every word the fast path reads: a symbol, or one prefix and a symbol ("mm", "ms", "kPa",
#: "kg"). No entry is ambiguous: "Pa" is pascal (no symbol "a"), "min", "cd", "Gy", "h", "T" are
#: not here and go to pint.
_FAST_WORDS: dict[str, tuple[int, tuple[int, int, int, int]]] = {
    **{p + s: (kp + ks, dims) for p, kp in _FAST_PREFIXES.items()
       for s, (ks, dims) in _FAST_SYMBOLS.items()},
    **_FAST_SYMBOLS,
}

#: A unit text as the fast path tokenizes it: the pint spelling of :func:`_unit_syntax`
#: (``"mN / m"``, ``"N / m ** ( -1 / 2 )"``, ``"1 / mm"``) and the targets the code passes
#: (``"J/m^2"``, ``"1/m"``, ``"Pa*s"``). Anything else (``°``, ``²``, ``_``) goes to pint.
_FAST_TEXT = re.compile(r"(?:\s*(?:\*\*|\^|[*/()]|[A-Za-z]+|[+\-]?[0-9]+(?:\.[0-9]+)?))*\s*")
_FAST_TOKEN = re.compile(r"\*\*|\^|[*/()]|[A-Za-z]+|[+\-]?[0-9]+(?:\.[0-9]+)?")

#: The largest power of ten the fast path returns (10^300 is a finite float).
_FAST_MAX_POWER = 300


class _NotFast(Exception):
    """The fast path cannot read a unit text: pint reads it."""


def _fast_exponent(text: str) -> float:
    """An exponent as pint reads it (a float); only a dyadic one (denominator at most 256,
    ``2``, ``-1``, ``0.5``, ``1/4``, ``2.5``) is taken, so that every sum and product of the
    exponents is exact in floats as it is in pint; ``1/3`` or ``0.1`` go to pint."""
    e = float(text)
    if not (abs(e) <= 64 and (e * 256).is_integer()):
        raise _NotFast(text)
    return e


@lru_cache(maxsize=1024)
def _fast_unit(text: str) -> tuple[float, tuple[float, ...]] | None:
    """A unit text as ``(k, dims)``, the unit being ``10^k m^dims[0] kg^dims[1] s^dims[2]
    K^dims[3]``, read without pint; None when the fast path cannot read it (cached by text).

    Parameters
    ----------
    text : str
        The pint spelling of a unit text (:func:`_unit_syntax`, ``"mN / m"``) or a target unit
        as the code writes it (``"J/m^2"``, ``"1/m"``, ``""`` and ``"1"`` for none).

    Returns
    -------
    tuple or None
        ``k`` (a float, an integer where the unit is a power of ten of SI) and the exponents
        of m, kg, s and K (floats); None for a word not in the table, another number than
        ``1`` as a factor, an exponent that is not dyadic, or text out of this grammar.

    Notes
    -----
    Operators bind as in pint: ``**`` and ``^`` (exponent: a signed number, or ``(a)`` or
    ``(a/b)``) tighter than ``*``, ``/`` and a space, which are applied left to right
    (``J / m s`` is ``J s / m``, as pint reads it).
    """
    if text in ("", "1"):
        return 0.0, (0.0, 0.0, 0.0, 0.0)
    if _FAST_TEXT.fullmatch(text) is None:
        return None
    toks = _FAST_TOKEN.findall(text)
    n = len(toks)
    i = 0

    def primary() -> tuple[float, list[float]]:
        nonlocal i
        if i >= n:
            raise _NotFast(text)
        tok = toks[i]
        i += 1
        if tok == "(":
            k, dims = product()
            if i >= n or toks[i] != ")":
                raise _NotFast(text)
            i += 1
            return k, dims
        if tok == "1":
            return 0.0, [0.0, 0.0, 0.0, 0.0]
        entry = _FAST_WORDS.get(tok)
        if entry is None:
            raise _NotFast(text)
        return float(entry[0]), [float(d) for d in entry[1]]

    def exponent() -> float:
        nonlocal i
        if i < n and toks[i] == "(":
            if i + 2 < n and toks[i + 2] == ")":
                e = _fast_exponent(toks[i + 1])
                i += 3
                return e
            if i + 4 < n and toks[i + 2] == "/" and toks[i + 4] == ")":
                den = float(toks[i + 3])
                if den == 0:
                    raise _NotFast(text)
                e = _fast_exponent(repr(float(toks[i + 1]) / den))
                i += 5
                return e
            raise _NotFast(text)
        if i < n:
            e = _fast_exponent(toks[i])
            i += 1
            return e
        raise _NotFast(text)

    def power() -> tuple[float, list[float]]:
        nonlocal i
        k, dims = primary()
        if i < n and toks[i] in ("**", "^"):
            i += 1
            e = exponent()
            k, dims = k * e, [d * e for d in dims]
        return k, dims

    def product() -> tuple[float, list[float]]:
        nonlocal i
        k, dims = power()
        while i < n and toks[i] != ")":
            sign = 1.0
            if toks[i] in ("*", "/"):
                sign = -1.0 if toks[i] == "/" else 1.0
                i += 1
            k2, dims2 = power()
            k += sign * k2
            dims = [d + sign * d2 for d, d2 in zip(dims, dims2, strict=True)]
        return k, dims

    try:
        k, dims = product()
    except (_NotFast, ValueError):
        return None
    if i != n:                              # an unmatched ")"
        return None
    return k, tuple(d + 0.0 for d in dims)  # -0.0 -> 0.0


def _power_of_ten(k: int) -> tuple[str, float]:
    """The conversion of a factor 10^k: ``("divisor", 10^-k)`` for k < 0 (``5 um`` is then
    5 / 10^6 = 5e-06 exactly as written), ``("factor", 10^k)`` otherwise; 10^k is the float
    nearest to it (``float("1e23")``: ``10.0 ** 23`` is one unit in the last place off)."""
    if k < 0:
        return "divisor", float(f"1e{-k}")
    return "factor", float(f"1e{k}")


def _fast_factor(spelling: str, target: str) -> tuple[str, Any] | None:
    """:func:`_factor` without pint for units of SI symbols with SI prefixes, else None.

    Parameters
    ----------
    spelling : str
        The pint spelling of the unit of a value (:func:`_unit_syntax`).
    target : str
        The SI unit of the result, as the code writes it (``"m"``, ``"N/m"``, ``"J/m^2"``).

    Returns
    -------
    tuple or None
        ``("dimension", None)`` when the dimensions (exponents of m, kg, s, K) differ,
        :func:`_power_of_ten` of the factor when it is a whole power of ten (all these units
        are), None when either text is out of the fast path or the factor is not a whole power
        of ten (``mm^(1/2)`` to ``m^(1/2)``): pint converts those.
    """
    if spelling == "AU" and target == "AU":     # a Corneometer reading as such (--hydration)
        return "factor", 1.0
    src = _fast_unit(spelling)
    if src is None:
        return None
    tgt = _fast_unit(target)
    if tgt is None:
        return None
    if src[1] != tgt[1]:
        return "dimension", None
    k = src[0] - tgt[0]
    if not (k.is_integer() and abs(k) <= _FAST_MAX_POWER):
        return None
    return _power_of_ten(int(k))


@lru_cache(maxsize=4096)
def _factor(spelling: str, target: str) -> tuple[str, Any]:
    """How a unit (pint spelling) converts to ``target``, computed once per pair.

    ``("factor", f)`` (value * f), ``("divisor", d)`` (value / d, when the factor is 1/d for a
    whole d: ``5 um`` is then 5e-06, the float nearest to 5 * 10^-6, not 5 * 1e-06 =
    4.9999999999999996e-06), ``("offset", unit)`` (pint converts each value), ``("unknown",
    pint's message)`` or ``("dimension", None)``.

    Units of SI symbols with SI prefixes (``um``, ``mN/m``, ``kg*m/s^2``, ``J/m^2``) are
    converted without pint (:func:`_fast_factor`); anything else by pint
    (:func:`_pint_factor`), with the same result for the same unit.
    """
    fast = _fast_factor(spelling, target)
    if fast is not None:
        return fast
    return _pint_factor(spelling, target)


def _pint_factor(spelling: str, target: str) -> tuple[str, Any]:
    """:func:`_factor` by pint (imported here, on first use).

    A factor within 1e-13 of a power of ten 10^k is that power exactly (:func:`_power_of_ten`):
    pint's products of prefixes (``fm^2``: 1e-15 * 1e-15) can be a unit in the last place off,
    and the fast path and pint must give the same value for the same unit.
    """
    import pint

    try:
        u = _pint_unit(spelling)
    except Exception as exc:                # pint raises several exception types for bad text
        return "unknown", " ".join(str(exc).split())
    reg = ureg()
    tgt = _pint_unit(target)
    try:
        one = reg.Quantity(1.0, u).to(tgt).magnitude
        zero = reg.Quantity(0.0, u).to(tgt).magnitude
    except pint.DimensionalityError:
        return "dimension", None
    except Exception as exc:                # e.g. an offset unit in a product (degC/s)
        return "unknown", " ".join(str(exc).split())
    if zero != 0:
        return "offset", u
    one = float(one)
    if 10.0 ** -_FAST_MAX_POWER <= one <= 10.0 ** _FAST_MAX_POWER:
        k = round(math.log10(one))
        exact = float(f"1e{k}")
        if abs(one - exact) <= 1e-13 * exact:
            return _power_of_ten(k)
    if 0 < one < 1:           # a factor 1/d for a whole d (mm/min): divide by d
        inverse = round(1.0 / one)
        if inverse >= 2 and abs(1.0 / inverse - one) <= 1e-15 * one:
            return "divisor", float(inverse)
    return "factor", one


def _read(text: str, unit: str) -> float:
    """One value of the strict grammar in SI ``unit``; raises :class:`_Refusal`."""
    s = text.strip()
    dimensionless = unit in ("", "1")
    ex = _example(unit)
    one = "one plain number" if dimensionless else "one number followed by its unit"
    if not s:
        raise _Refusal(f"is empty: give a value, e.g. '{ex}'", "empty")
    if len(s) > _MAX_TEXT:
        raise _Refusal(f"is too long for one value ({len(s)} characters, at most {_MAX_TEXT}): "
                       f"give {one}, e.g. '{ex}'")
    if "," in s:
        if s.count(",") == 1 and _DECIMAL_COMMA.match(s):
            raise _Refusal(f"has a decimal comma: use a decimal point: "
                           f"'{s.replace(',', '.')}' (a comma never groups digits)")
        first = s.split(",", 1)[0].strip() or ex
        raise _Refusal(f"is a list where one value is expected: give one value, e.g. '{first}'")
    if ":" in s:
        first = s.split(":", 1)[0].strip() or ex
        raise _Refusal(f"is a range where one value is expected: give one value, "
                       f"e.g. '{first}'")
    if _HEAD.match(s).group().count(".") > 1:
        raise _Refusal(f"has two decimal points: give one number with one decimal point, "
                       f"e.g. '{ex}'")
    m = _NUMBER.match(s)
    if m is None:
        if dimensionless:
            raise _Refusal(f"is not a number: give a plain number, e.g. '{ex}'")
        raise _Refusal(f"is not a quantity with a unit: it must start with a number (expected "
                       f"a {_dimension_name(unit)}, e.g. '{ex}')")
    num = m.group()
    after = s[m.end():]
    if after[:1] == "." and not after[1:2].isdigit() and num[-1:].isdigit() \
            and "e" not in num.lower():
        raise _Refusal(f"has a decimal point with no digit after it: write "
                       f"'{num}.0{after[1:]}' or '{num}{after[1:]}'")
    value = float(num.replace(_MINUS, "-"))
    rest = after.strip()
    if not rest:
        if dimensionless:
            return value
        if value != value or value in (float("inf"), float("-inf")):
            raise _Refusal(f"is not a finite quantity: give a number with its unit, e.g. "
                           f"'{ex}'", "no unit")
        raise _Refusal(f"has no unit: give a quantity such as '{s} {_example_unit(unit)}' "
                       f"(expected a {_dimension_name(unit)})", "no unit")
    if len(rest) > _MAX_UNIT:
        raise _Refusal(f"has a unit too long to read ({len(rest)} characters, at most "
                       f"{_MAX_UNIT}): give {one}, e.g. '{ex}'")
    spelling, kind, at = _syntax(rest)
    if kind == "expression":
        raise _Refusal(f"is an expression or holds a second number ({rest[at:]!r}): "
                       f"give {one}, e.g. '{ex}'")
    if kind == "incomplete":
        raise _Refusal(f"has an incomplete unit ({rest!r}): give {one}, e.g. '{ex}'")
    if kind:
        tail = rest[at:]
        raise _Refusal(f"has text left over ({tail!r}) that is not part of a unit: "
                       f"give {one}, e.g. '{ex}'")
    if dimensionless:
        raise _Refusal(f"takes a plain number, without a unit: e.g. '{num}'", "unit")
    how, data = _factor(spelling, unit)
    if how == "factor":
        return value * data
    if how == "divisor":
        return value / data
    if how == "offset":
        return float(ureg().Quantity(value, data).to(_pint_unit(unit)).magnitude)
    if how == "dimension":
        raise _Refusal(f"has the wrong dimension: expected a {_dimension_name(unit)} "
                       f"(e.g. '{ex}')", "dimension")
    raise _Refusal(f"is not a quantity with a unit: {rest!r} is not a known unit ({data}; "
                   f"expected a {_dimension_name(unit)}, e.g. '{ex}')", "unknown")


def _quote(text: Any) -> str:
    """``repr`` of a value for a message; a text longer than 100 characters is shortened."""
    if isinstance(text, str) and len(text) > 100:
        return f"{text[:60]!r}... ({len(text)} characters)"
    return repr(text)


_ORDINALS = ("first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth",
             "ninth", "tenth")


def _ordinal(i: int) -> str:
    """``first`` for index 0, ... ``tenth``, then ``11th``, ``21st``, ``22nd`` ..."""
    if i < len(_ORDINALS):
        return _ORDINALS[i]
    n = i + 1
    suffix = "th" if 10 <= n % 100 <= 20 else {1: "st", 2: "nd", 3: "rd"}.get(n % 10, "th")
    return f"{n}{suffix}"


def _is_text_or_quantity_type(kind: type) -> bool:
    """True for ``str`` (and its subclasses, ``numpy.str_``) and pint quantity types."""
    return issubclass(kind, str) or hasattr(kind, "magnitude") and hasattr(kind, "units")


def _holds_texts(value: Any) -> bool:
    """True for a list, tuple or numpy ``str``/``object`` array holding, at any depth, a text
    or a pint quantity: :func:`as_si` reads such a value element by element.

    The types of a sequence's elements are collected in one pass at C speed
    (``set(map(type, ...))``); only nested sequences are looked into, so that a list of plain
    numbers costs no Python loop.
    """
    if isinstance(value, np.ndarray):
        if value.dtype.kind == "U":
            return True
        if value.dtype.kind != "O":
            return False
        items = value.ravel()
    elif isinstance(value, (list, tuple)):
        items = value
    else:
        return False
    kinds = set(map(type, items))
    if any(_is_text_or_quantity_type(k) for k in kinds):
        return True
    if not kinds & {list, tuple, np.ndarray}:
        return False
    return any(_holds_texts(v) for v in items if type(v) in (list, tuple, np.ndarray))


def _quote_elements(value: Any, count: int) -> str:
    """A list (or array) of values for a message, on one line; shortened past 100 characters."""
    text = repr(value.tolist() if isinstance(value, np.ndarray) else value)
    if len(text) > 100:
        return f"{text[:60]}... ({count} elements)"
    return text


def _position(i: int, shape: tuple[int, ...]) -> str:
    """Words for the element at flat index ``i``: ``its second element`` (one dimension),
    ``its element [1][0]`` (more)."""
    if len(shape) <= 1:
        return f"its {_ordinal(i)} element"
    return "its element " + "".join(f"[{int(j)}]" for j in np.unravel_index(i, shape))


def _elements_si(value: Any, name: str, unit: str, limits: dict) -> np.ndarray:
    """A list, tuple or array of texts, pint quantities and numbers as an SI float array.

    Parameters
    ----------
    value : list, tuple or numpy.ndarray
        The elements, nested for more dimensions (``[["1 um", "2 um"], ["3 um", "4 um"]]``).
        A text is one value of the strict grammar (module docstring), a quantity is
        converted to ``unit``, a number is in SI already.
    name : str
        Parameter name used in error messages.
    unit : str
        SI unit of the result (``""`` for plain numbers).
    limits : dict
        Valid range of every element, as for :func:`as_si`.

    Returns
    -------
    numpy.ndarray
        The elements in SI ``unit``, of the shape of ``value``.

    Raises
    ------
    InputError
        Naming the parameter, the element's position and its text, and what is wrong.
    """
    objs = np.asarray(value, dtype=object)      # texts and quantities are not sequences to it
    flat = objs.ravel()
    shown = _quote_elements(value, flat.size)
    target = unit if unit not in ("",) else "dimensionless"
    out = np.empty(flat.size)

    def where(i: int) -> str:
        v = flat[i]
        text = _quote(v) if isinstance(v, str) else repr(v) if type(v) is float else str(v)
        return f"{name} = {shown}: {_position(i, objs.shape)} {text}"

    for i, v in enumerate(flat):            # the user's elements: a loop over texts is fine
        if isinstance(v, str):
            try:
                out[i] = _read(v, unit)
            except _Refusal as exc:
                raise InputError(f"{where(i)} {exc}") from None
            continue
        if hasattr(v, "units") and hasattr(v, "magnitude"):
            try:
                v = v.to(target).magnitude
            except Exception:
                raise InputError(f"{where(i)} has the wrong dimension: expected a "
                                 f"{_dimension_name(unit)} (e.g. '{_example(unit)}')") from None
        if isinstance(v, (list, tuple, np.ndarray)) and np.ndim(v):
            raise InputError(f"{where(i)} is not one value: give one value per element (rows "
                             f"of one length for more dimensions)")
        try:
            x = np.asarray(v, dtype=float)
        except (TypeError, ValueError):
            raise InputError(f"{where(i)} is not a number: expected a "
                             f"{_dimension_name(unit)} (e.g. '{_example(unit)}')") from None
        if x.ndim:
            raise InputError(f"{where(i)} is not one value: give one value per element (rows "
                             f"of one length for more dimensions)")
        out[i] = x
    values = out.reshape(objs.shape)
    _limits_check(values, where, name, unit, limits)
    return values


def as_si(value: Any, name: str, unit: str, *, minimum: float | None = 0.0,
          maximum: float | None = None, min_inclusive: bool = False,
          max_inclusive: bool = True, allow_nan: bool = False) -> np.ndarray | float:
    """Convert a boundary input to SI and check it.

    Parameters
    ----------
    value : float, array, str, pint.Quantity or a list of them
        A number or array is taken as already in SI ``unit``; text is one value of the strict
        grammar of the module docstring and must carry its unit (``"5 um"``) unless ``unit`` is
        dimensionless (then a plain number, ``"−0.7"``); a pint quantity is converted. A list
        or a range in the text is refused (:func:`parse_values` reads those). A list or tuple
        (nested for more dimensions) or a numpy ``str`` or ``object`` array that holds texts
        or quantities (``["20 um", "50um"]``, ``["20 um", Q_(50, "um")]``) is read element by
        element, each text one value of the grammar and each number in SI, into a float
        array of its shape; an error names the element's position and its text.
    name : str
        Parameter name used in error messages (``tip_radius``).
    unit : str
        SI unit of the result (``"m"``, ``"N"``, ``"N/m"``, ``"Pa"``, ``""`` for none).
    minimum, maximum : float or None
        Valid range in SI (exclusive minimum by default: quantities are positive).
    min_inclusive, max_inclusive : bool
        Whether each bound is allowed.
    allow_nan : bool
        Objects and chains reject NaN (default); pass True to let it through.

    Returns
    -------
    float or numpy.ndarray
        The value in SI: a float for scalar input, an array otherwise.

    Examples
    --------
    >>> as_si("5 um", "tip_radius", "m")
    5e-06
    >>> as_si(["20 um", "50um"], "tip_radius", "m")
    array([2.e-05, 5.e-05])
    """
    if type(value) is float or type(value) is int:      # plain numbers: no pint, no arrays
        v = float(value)
        if _in_range(v, v, minimum, maximum, min_inclusive, max_inclusive):
            return v
    if isinstance(value, np.ndarray) and value.ndim == 0 and value.dtype.kind in "UO":
        value = value.item()                 # a 0-d array of a text: the text
    if _holds_texts(value):
        return _elements_si(value, name, unit,
                            dict(minimum=minimum, maximum=maximum, min_inclusive=min_inclusive,
                                 max_inclusive=max_inclusive, allow_nan=allow_nan))
    original = value
    if isinstance(value, str):
        try:
            value = _read(value, unit)
        except _Refusal as exc:
            raise InputError(f"{name} = {_quote(original)} {exc}") from None
    if hasattr(value, "units") and hasattr(value, "magnitude"):
        target = unit if unit not in ("",) else "dimensionless"
        try:
            value = value.to(target).magnitude
        except Exception as exc:
            raise InputError(
                f"{name} = {original!s} has the wrong dimension: expected a "
                f"{_dimension_name(unit)} (e.g. '{_example(unit)}')") from exc
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise InputError(f"{name} = {original!r} is not a number") from exc
    token = _VALIDATED.set(False)       # a boundary: it checks even inside validated()
    try:
        arr = check_array(arr, name, unit, minimum=minimum, maximum=maximum,
                          min_inclusive=min_inclusive, max_inclusive=max_inclusive,
                          allow_nan=allow_nan)
    except InputError as exc:
        if isinstance(original, str):
            msg = str(exc).split(" is ", 1)[1] if " is " in str(exc) else str(exc)
            raise InputError(f"{name} = {_quote(original)} is {msg}") from None
        raise
    finally:
        _VALIDATED.reset(token)
    if arr.ndim == 0:
        return float(arr)
    return arr


def lookup(table: dict, name: str, parameter: str):
    """``table[name]``, or an :class:`InputError` naming the parameter and the valid names.

    Parameters
    ----------
    table : dict
        Presets by name.
    name : str
        The name to look up.
    parameter : str
        Parameter name used in the error message.
    """
    try:
        return table[name]
    except KeyError:
        raise InputError(f"{parameter} = {name!r} is unknown: expected one of "
                         f"{', '.join(table)}") from None


def _limits_check(values: np.ndarray, where, name: str, unit: str, limits: dict) -> None:
    """Range-check the elements of a list; an error names the element and its text.

    Parameters
    ----------
    values : numpy.ndarray
        The elements in SI, any shape.
    where : callable
        ``where(i)``: the start of the message for the element at flat index ``i``,
        ``"NAME = TEXT: its second element '-2N'"``.
    name, unit : str
        Parameter name and SI unit.
    limits : dict
        ``minimum``, ``maximum``, ``min_inclusive``, ``max_inclusive``, ``allow_nan``, as for
        :func:`check_array`.

    Notes
    -----
    The array is checked at once (two reductions); only when that fails are its elements
    checked one by one, to name the first one out of range.
    """
    token = _VALIDATED.set(False)       # a boundary: it checks even inside validated()
    try:
        try:
            check_array(values, name, unit, **limits)
            return
        except InputError:
            pass
        for i, v in enumerate(values.ravel()):
            try:
                check_array(v, name, unit, **limits)
            except InputError as exc:
                msg = str(exc).split(" is ", 1)[1] if " is " in str(exc) else str(exc)
                raise InputError(f"{where(i)} is {msg}") from None
    finally:
        _VALIDATED.reset(token)


#: A bare NaN or infinity (no unit to add in an example).
_NON_FINITE = re.compile(r"[+\-\u2212]?(nan|inf|infinity)", re.IGNORECASE)


def _list_example(parts: list[str], unit: str) -> str:
    """The list with the unit of its first element that has one added to every element
    without one (``5,5um`` -> ``5um,5um``); a generic example when none has a unit."""
    suffix = ""
    for p in parts:
        m = _NUMBER.match(p)
        if m and p[m.end():].strip():
            suffix = p[m.end():]
            break
    if not suffix:
        suffix = " " + _example_unit(unit)
    return ",".join(p if (m := _NUMBER.match(p)) is None or p[m.end():].strip() else p + suffix
                    for p in parts)


def parse_list(text: str, name: str, unit: str, *, minimum: float | None = 0.0,
               maximum: float | None = None, min_inclusive: bool = False,
               max_inclusive: bool = True, allow_nan: bool = False) -> np.ndarray:
    """Parse a comma-separated list of values (each with its unit) into an array of SI values.

    Every element is one value of the strict grammar (module docstring): in a quantity
    parameter each carries its unit (``"0.2N,0.5N,1N"``), so ``"5,5um"`` is refused (its first
    element has no unit, and the message suggests ``'5.5um'`` too), never read as 55 um; in a
    dimensionless parameter the elements are plain numbers (``"0.1,0.2,−0.3"``). An empty
    element is refused. One value without a comma is a list of one.

    Parameters
    ----------
    text : str
        The list, e.g. ``"0.2N,0.5N,1N"``.
    name : str
        Parameter name used in error messages.
    unit : str
        SI unit of the result (``""`` for plain numbers).
    minimum, maximum, min_inclusive, max_inclusive, allow_nan
        Valid range of every element, as for :func:`as_si`.

    Returns
    -------
    numpy.ndarray
        The values in SI, one per element.

    Examples
    --------
    >>> parse_list("0.2N, 500mN,1 N", "--load", "N")
    array([0.2, 0.5, 1. ])
    """
    if not isinstance(text, str):
        raise InputError(f"{name} = {_quote(text)} is not a text: expected values separated "
                         f"by commas, e.g. '{_list_example([], unit)}'")
    parts = [p.strip() for p in text.split(",")]
    values = np.empty(len(parts))
    for i, part in enumerate(parts):
        where = f"{name} = {_quote(text)}: its {_ordinal(i)} element"
        if not part:
            example = _list_example([p for p in parts if p] or ["0.2", "0.5"], unit)
            raise InputError(f"{where} is empty: give values separated by commas, "
                             f"e.g. '{example}'")
        try:
            values[i] = _read(part, unit)
        except _Refusal as exc:
            problem = str(exc)
            if exc.kind == "no unit" and _NON_FINITE.fullmatch(part):
                finite = [p for p in parts if p and not _NON_FINITE.fullmatch(p)]
                problem = (f"is not a finite quantity: give a number with its unit, e.g. "
                           f"'{_list_example(finite or ['1'], unit)}'")
            elif exc.kind == "no unit":
                problem = (f"has no unit: in a list every element carries its unit, "
                           f"e.g. '{_list_example(parts, unit)}'")
                if len(parts) == 2 and _WHOLE.fullmatch(parts[0]) and parts[1][:1].isdigit():
                    problem += (f"; if {_quote(text.strip())} is one number, use a decimal point: "
                                f"'{text.strip().replace(',', '.')}'")
            raise InputError(f"{where} {_quote(part)} {problem}") from None
    _limits_check(values, lambda i: f"{name} = {_quote(text)}: its {_ordinal(i)} element "
                  f"{_quote(parts[i])}", name, unit,
                  dict(minimum=minimum, maximum=maximum, min_inclusive=min_inclusive,
                       max_inclusive=max_inclusive, allow_nan=allow_nan))
    return values


def parse_range(text: str, name: str, unit: str, *, default_count: int = 50,
                log: bool | None = False, min_inclusive: bool = False,
                minimum: float | None = 0.0, maximum: float | None = None,
                max_inclusive: bool = True, max_count: int | None = None,
                max_count_hint: str = "") -> np.ndarray:
    """Parse ``START:STOP[:COUNT[:lin|log]]`` (each with its unit) into an array of SI values.

    START and STOP are each one value of the strict grammar (module docstring), STOP > START;
    COUNT is a whole number (ASCII digits) from 2 to 10^8, ``default_count`` when it is left
    out or empty (``0.01N:2N``, ``0.01N:2N::log``). The spacing is linear
    (``START:STOP:COUNT``, the conventions page, in every command) unless a fourth field says
    ``log`` (``START:STOP:COUNT:log``: logarithmic, START > 0); the fourth field ``lin`` or
    ``log`` decides over the caller's ``log``, which decides without it.

    Parameters
    ----------
    text : str
        The range, e.g. ``"0.01N:2N:20"``.
    name : str
        Parameter name used in error messages (``NAME start`` and ``NAME stop`` for the ends).
    unit : str
        SI unit of the result.
    default_count : int
        COUNT when the text gives none.
    log : bool
        Spacing without a fourth field: linear (False, the default) or logarithmic (True).
        None, which used to choose log spacing over two decades, is read as False.
    min_inclusive : bool
        Whether START may be ``minimum`` (0: a depth, a work of adhesion); a log-spaced range
        needs START > 0 whatever the limits.
    minimum, maximum, max_inclusive
        Valid range of START and STOP, as for :func:`as_si` (default: positive).
    max_count, max_count_hint : int or None, str
        The largest COUNT this caller takes (below the grammar's 10^8), checked before the
        values are made, and words added to its message (where to go instead).
    """
    example = f"'{_range_example(unit)}'"
    if not isinstance(text, str):
        raise InputError(f"{name} = {_quote(text)} is not a range: expected START:STOP:COUNT, "
                         f"e.g. {example}")
    parts = [p.strip() for p in text.split(":")]
    if len(parts) < 2 or len(parts) > 4:
        raise InputError(f"{name} = {_quote(text)} is not a range: expected START:STOP[:COUNT], "
                         f"e.g. {example}")
    for part, what in zip(parts[:2], ("START", "STOP"), strict=True):
        if not part:
            raise InputError(f"{name} = {_quote(text)}: {what} is empty: expected "
                             f"START:STOP[:COUNT], e.g. {example}")
    limits = dict(minimum=minimum, maximum=maximum, max_inclusive=max_inclusive)
    start = as_si(parts[0], f"{name} start", unit, min_inclusive=min_inclusive, **limits)
    stop = as_si(parts[1], f"{name} stop", unit, **limits)
    count = default_count
    if len(parts) >= 3 and parts[2]:
        if not _COUNT.fullmatch(parts[2]):
            raise InputError(f"{name} = {_quote(text)}: COUNT {_quote(parts[2])} is not a whole "
                             f"number (expected an integer >= 2 and <= 10^8, e.g. {example})")
        count = int(parts[2]) if len(parts[2]) <= 10 else _MAX_COUNT + 1
        if not 2 <= count <= _MAX_COUNT:
            shown = parts[2] if len(parts[2]) <= 20 else f"{parts[2][:12]}... ({len(parts[2])} digits)"
            raise InputError(f"{name} = {_quote(text)}: COUNT = {shown} is out of range: "
                             f"expected an integer >= 2 and <= 10^8")
        if max_count is not None and count > max_count:
            raise InputError(f"{name} = {_quote(text)}: COUNT = {count} is out of range here: "
                             f"expected an integer >= 2 and <= {max_count}{max_count_hint}")
    if len(parts) == 4:
        if parts[3] not in ("lin", "log"):
            raise InputError(f"{name} = {_quote(text)}: spacing {_quote(parts[3])} must be 'lin' "
                             f"or 'log'")
        log = parts[3] == "log"
    if not stop > start:
        raise InputError(f"{name} = {_quote(text)}: STOP must be larger than START")
    log = bool(log)                     # None (the old automatic choice) is linear
    if log and not start > 0:
        raise InputError(f"{name} = {_quote(text)}: a log-spaced range needs START > 0")
    if log:
        return np.geomspace(start, stop, count)
    return np.linspace(start, stop, count)


#: The largest COUNT of a range (conventions page).
_MAX_COUNT = 10**8


def _range_example(unit: str) -> str:
    ex = _example(unit)
    m = _NUMBER.match(ex)
    if unit in ("", "1") or m is None:
        return "0.1:0.9:9"
    u = ex[m.end():].strip()
    return f"1{u}:10{u}:10"


def parse_values(text: str, name: str, unit: str, *, default_count: int = 50,
                 log: bool | None = False, minimum: float | None = 0.0,
                 maximum: float | None = None, min_inclusive: bool = False,
                 max_inclusive: bool = True, allow_nan: bool = False,
                 max_count: int | None = None, max_count_hint: str = "") -> np.ndarray | float:
    """One value, a list or a range, as the text says: a range (:func:`parse_range`) when it
    holds ``:``, a list (:func:`parse_list`) when it holds ``,``, else one value
    (:func:`as_si`).

    Parameters
    ----------
    text : str
        ``"5um"``, ``"0.2N,0.5N,1N"`` or ``"1um:10mm:13:log"``.
    name : str
        Parameter name used in error messages.
    unit : str
        SI unit of the result (``""`` for plain numbers).
    default_count, log
        COUNT and spacing of a range without a fourth field, as for :func:`parse_range`
        (linear by default; ``START:STOP:COUNT:log`` is logarithmic whatever ``log`` says).
    minimum, maximum, min_inclusive, max_inclusive, allow_nan
        Valid range of every value, as for :func:`as_si` (``allow_nan`` does not apply to a
        range).
    max_count, max_count_hint
        The largest COUNT of a range, as for :func:`parse_range`.

    Returns
    -------
    float or numpy.ndarray
        A float for one value, an array for a list or a range.
    """
    if not isinstance(text, str):
        raise InputError(f"{name} = {_quote(text)} is not a text: expected a value, a list or "
                         f"a range")
    if ":" in text:
        return parse_range(text, name, unit, default_count=default_count, log=log,
                           min_inclusive=min_inclusive, minimum=minimum, maximum=maximum,
                           max_inclusive=max_inclusive, max_count=max_count,
                           max_count_hint=max_count_hint)
    limits = dict(minimum=minimum, maximum=maximum, min_inclusive=min_inclusive,
                  max_inclusive=max_inclusive, allow_nan=allow_nan)
    if "," in text:
        return parse_list(text, name, unit, **limits)
    return float(as_si(text, name, unit, **limits))


def length_pair(value: Any, name: str = "physical_sizes", unit: str = "m",
                factor: float = 1.0) -> tuple[float, float]:
    """Two lengths in metres from a number, a text, a pint quantity or a pair of them.

    A plain number is in ``unit`` (``factor`` metres); a text or quantity carries its unit (a
    text of two lengths is a list, :func:`parse_list`: ``"1 mm,0.8 mm"``).

    Parameters
    ----------
    value : float, str, quantity or pair of them
        One length (a square) or two, ``"1 mm,0.8 mm"`` as text.
    name : str
        Parameter name for error messages.
    unit : str
        Unit of a plain number (metres by default: SI).
    factor : float
        Metres per unit of a plain number.
    """
    if isinstance(value, str):
        if value.count(",") > 1:
            raise InputError(f"{name} = {_quote(value)} must give two lengths (Lx, Ly) or one "
                             f"for a square, e.g. '100 um,80 um'")
        sizes = parse_list(value, name, "m")        # every element with its unit
        return float(sizes[0]), float(sizes[-1])
    if np.ndim(value) == 0 or hasattr(value, "magnitude") and np.ndim(value.magnitude) == 0:
        parts = [value]
    else:
        parts = list(value)
    if len(parts) == 1:
        parts = parts * 2
    if len(parts) != 2:
        raise InputError(f"{name} = {_quote(value)} must give two lengths (Lx, Ly) or one for a "
                         f"square, e.g. ('100 um', '80 um')")
    out = []
    for p in parts:
        if isinstance(p, str) or hasattr(p, "magnitude"):
            out.append(float(as_si(p, name, "m")))
        else:
            out.append(float(as_si(p, name, unit)) * factor)
    return out[0], out[1]


def grid_shape(nb_grid_pts: Any, name: str = "nb_grid_pts") -> tuple[int, int]:
    """Grid points (nx, ny), each a whole number >= 4, from one number or two.

    Parameters
    ----------
    nb_grid_pts : int or pair of int
        One number (a square grid) or two.
    name : str
        Parameter name for error messages.
    """
    values = [nb_grid_pts] * 2 if np.ndim(nb_grid_pts) == 0 else list(nb_grid_pts)
    if len(values) != 2:
        raise InputError(f"{name} = {nb_grid_pts!r} must be one or two whole numbers (nx, ny)")
    out = []
    for v in values:
        if isinstance(v, bool) or not float(v) == int(v) or int(v) < 4:
            raise InputError(f"{name} = {nb_grid_pts!r} is out of range: expected whole numbers "
                             f">= 4")
        out.append(int(v))
    return out[0], out[1]
