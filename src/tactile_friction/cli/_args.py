"""Reading command-line arguments: quantities with units, ranges, lists, shared flags."""

from __future__ import annotations

import argparse
import dataclasses
import re

import numpy as np

from ..friction import SHEAR_LAWS
from ..units import InputError, as_si, parse_values

__all__ = ["TactileParser", "add_calibration", "add_finger", "add_format", "add_law_parameters",
           "axis_values", "integer", "law_parameters", "quantity", "quantity_or_none",
           "quantity_or_range"]


class TactileParser(argparse.ArgumentParser):
    """An argument parser whose refusals are one line (conventions page: one line and exit
    status 2), naming the command and pointing to its ``--help``."""

    def error(self, message):
        """Print ``message`` as one line and exit with status 2.

        Parameters
        ----------
        message : str
            What argparse found wrong.
        """
        from ._output import stderr

        stderr().write(f"{self.prog}: error: {message} (see {self.prog} --help)\n")
        self.exit(2)


def integer(flag: str, minimum: int, maximum: int):
    """An argparse type: an integer from ``minimum`` to ``maximum``, else a message naming
    ``flag``, the text and the range (``--seed=-1``, ``--samples 1e12``).

    Parameters
    ----------
    flag : str
        The option, for the message.
    minimum, maximum : int
        The valid range (inclusive).
    """
    def parse(text: str) -> int:
        t = str(text).strip()
        if not re.fullmatch(r"[+]?\d+", t):
            raise argparse.ArgumentTypeError(f"{flag} = {text!r} is not a whole number "
                                             f"(expected {minimum} to {maximum})")
        v = int(t)
        if not minimum <= v <= maximum:
            raise argparse.ArgumentTypeError(f"{flag} = {v} is out of range: expected "
                                             f"{minimum} to {maximum}")
        return v

    parse.__name__ = "integer"
    return parse


def quantity(text: str, flag: str, unit: str, **limits):
    """A quantity flag in SI (``5um`` -> 5e-6); errors name the flag.

    Parameters
    ----------
    text : str
        The flag's text.
    flag : str
        The flag, for error messages (``--tip-radius``).
    unit : str
        SI unit of the result (``""`` for a plain number).
    **limits
        Valid range, as for :func:`tactile_friction.units.as_si`.
    """
    return as_si(text, flag, unit, **limits)


def quantity_or_none(text: str | None, flag: str, unit: str, **limits):
    """As :func:`quantity`, and None for an absent flag.

    Parameters
    ----------
    text : str or None
        The flag's text, None when not given.
    flag, unit : str
        As for :func:`quantity`.
    **limits
        Valid range.
    """
    return None if text is None else as_si(text, flag, unit, **limits)


def quantity_or_range(text: str, flag: str, unit: str, *, min_inclusive: bool = False,
                      **limits):
    """One quantity (a float), or a list or a range as an array (conventions page: a range
    ``START:STOP:COUNT`` is linear, ``START:STOP:COUNT:log`` logarithmic).

    Parameters
    ----------
    text : str
        ``5um``, ``5um,10um`` or ``1um:10mm:13:log``.
    flag, unit : str
        As for :func:`quantity`.
    min_inclusive : bool
        Whether zero is a valid value (a depth at the surface).
    **limits
        ``minimum``, ``maximum``, ``max_inclusive`` as for :func:`tactile_friction.units.as_si`.
    """
    return parse_values(text, flag, unit, log=False, min_inclusive=min_inclusive, **limits)


def axis_values(text: str, flag: str, unit: str, log: bool) -> np.ndarray:
    """A sweep axis: a range START:STOP:COUNT, a comma list, or a single value.

    Parameters
    ----------
    text : str
        The flag's text.
    flag, unit : str
        As for :func:`quantity`.
    log : bool
        Log-space a range whose text does not say ``:lin`` (``sweep --log``); otherwise a
        range is linear unless it ends in ``:log`` (conventions page).
    """
    zero_ok = unit in ("", "N/m", "AU")         # W12 = 0 (cleaned skin), a reading of 0 AU
    # a range, a list (every element with its unit), or one value: the strict grammar of
    # the conventions page (units.parse_values)
    return np.atleast_1d(parse_values(text, flag, unit, log=bool(log),
                                      min_inclusive=zero_ok)).astype(float)


def add_format(parser, choices=("table", "json")) -> None:
    """The ``--format`` flag every command takes.

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The command's parser.
    choices : tuple of str
        The formats the command writes.
    """
    parser.add_argument("--format", choices=choices, default="table",
                        help="output format, one of %(choices)s (default: %(default)s); json is "
                             "standard JSON in SI units with 'version' and 'command'")


def add_finger(parser) -> None:
    """The ``--finger`` flag: a preset or a finger file, resolved in one place.

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The command's parser.
    """
    parser.add_argument("--finger", default="thesis-index", metavar="PRESET|FILE",
                        help="the finger's geometry: a preset name (see tactile presets) or a "
                             "finger file (.toml) from tactile finger-profile "
                             "(default: %(default)s)")


def add_calibration(parser) -> None:
    """The ``--calibration`` flag: a calibration file from ``tactile fit --output``.

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The command's parser.
    """
    parser.add_argument("--calibration", metavar="FILE.json",
                        help="a calibration file (JSON) from 'tactile fit --output' (default: the "
                             "law with the lowest leave-one-out error on the thesis's dry-skin "
                             "textures)")


def _flag(name: str) -> str:
    return "--" + name.replace("_", "-")


def _first_sentence(doc: str) -> str:
    """The first sentence of a docstring, on one line and without its full stop."""
    text = " ".join(doc.split("\n\n")[0].split())
    match = re.match(r"(.+?)\.(\s|$)", text)
    return match.group(1) if match else text


def _law_parameter_help(parameter) -> str:
    """The help of a law parameter's flag: its unit (or plain number), the laws that take it
    and, where the law has one, its default."""
    laws = [name for name, cls in SHEAR_LAWS.items()
            if any(q.name == parameter.name for q in cls.PARAMETERS)]
    unit = f"[{parameter.unit}]" if parameter.unit else "(plain number)"
    text = f"{parameter.description} {unit}, for --shear-law {' or '.join(laws)}"
    defaults = {SHEAR_LAWS[name].__dataclass_fields__[parameter.name].default for name in laws}
    if len(defaults) == 1 and dataclasses.MISSING not in defaults:
        text += f" (default: {defaults.pop():.4g}{' ' + parameter.unit if parameter.unit else ''})"
    else:
        text += " (required by the law)"
    return text.replace("%", "%%")


def add_law_parameters(parser) -> None:
    """``--shear-law`` and one flag per parameter of every law of the registry
    (:data:`tactile_friction.friction.SHEAR_LAWS`); the constant law's parameter is
    ``--shear-strength``, which commands add themselves.

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The command's parser.
    """
    parser.add_argument("--shear-law", choices=tuple(SHEAR_LAWS),
                        help="interfacial shear-strength law, a choice (default: the law of "
                             "the calibration, --calibration or the shipped one): " + "; ".join(
                                 f"{name}: {_first_sentence(cls.__doc__)}"
                                 for name, cls in SHEAR_LAWS.items()).replace("%", "%%"))
    seen = {"shear_strength"}
    for cls in SHEAR_LAWS.values():
        for p in cls.PARAMETERS:
            if p.name in seen:
                continue
            seen.add(p.name)
            parser.add_argument(_flag(p.name), metavar="QUANTITY" if p.unit else "NUMBER",
                                help=_law_parameter_help(p))


def law_parameters(args) -> dict:
    """The parameters of ``args.shear_law`` that were given, in SI; a parameter of another law
    is refused.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments of a command with :func:`add_law_parameters`.
    """
    given = {p.name: (p, getattr(args, p.name)) for cls in SHEAR_LAWS.values()
             for p in cls.PARAMETERS if p.name != "shear_strength"
             and getattr(args, p.name, None) is not None}
    if args.shear_law is None:
        if given:
            raise InputError(f"{', '.join(_flag(k) for k in given)} needs --shear-law")
        return {}
    own = [p.name for p in SHEAR_LAWS[args.shear_law].PARAMETERS]
    foreign = [k for k in given if k not in own]
    if foreign:
        raise InputError(f"{', '.join(_flag(k) for k in foreign)} is not a parameter of the "
                         f"{args.shear_law!r} law (it takes {', '.join(_flag(k) for k in own)})")
    cls = SHEAR_LAWS[args.shear_law]
    missing = [p.name for p in cls.PARAMETERS if p.name not in given and p.name != "shear_strength"
               and cls.__dataclass_fields__[p.name].default is dataclasses.MISSING]
    if missing:
        raise InputError(f"--shear-law {args.shear_law} needs "
                         f"{', '.join(_flag(k) for k in missing)}")
    # one value, a list or a range (conventions page), each in SI
    return {k: parse_values(text, _flag(k), p.unit, log=False, min_inclusive=p.min_inclusive)
            for k, (p, text) in given.items()}


#: The skin states of the conventions page with their Corneometer readings.
SKIN_STATE_HELP = ("cleaned | normal | damp | hydrated: the Corneometer reading (42 / 42 / 97 / "
                   "110 AU) and from it the stratum-corneum modulus, beta and W12 (cleaned: "
                   "W12 = 0); see docs/hydration.md")


def add_skin_state(parser, default: str | None = "normal") -> None:
    """``--skin STATE`` and ``--hydration READING`` (the state's reading overridden).

    Parameters
    ----------
    parser : argparse.ArgumentParser
        The command's parser.
    default : str or None
        The state when ``--skin`` is not given (None: the command decides, e.g. a probe case).
    """
    parser.add_argument("--skin", default=default, metavar="STATE",
                        help=SKIN_STATE_HELP + ("" if default is None else
                                                " (default: %(default)s)"))
    parser.add_argument("--hydration", metavar="READING",
                        help="Corneometer reading [AU] overriding the state's, e.g. 97AU "
                             "(default: the state's reading)")


def hydration_of(args):
    """The ``--hydration`` reading [AU], or None.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed arguments of a command with :func:`add_skin_state`.
    """
    return quantity_or_none(args.hydration, "--hydration", "AU", min_inclusive=True)
