"""Finger files: a measured fingerpad stored as TOML, and the one place a finger is resolved.

A finger file (written by ``tactile finger-profile``, Thesis Ch 3.2.1 inkpad and replica
measurements) holds the fields of :class:`~tactile_friction.bodies.finger.Fingerpad` in SI, with
the version and command that made it. :func:`resolve_finger` turns what a user gives (a
Fingerpad, a preset name or a finger file) into a Fingerpad; every command and API function that
takes a finger calls it.
"""

from __future__ import annotations

import json
import os
import tomllib
from pathlib import Path

from ..fileio import write_atomic
from ..units import InputError, as_si
from .finger import FINGER_PRESETS, Fingerpad, finger_preset

__all__ = ["FINGER_FIELDS", "read_finger_file", "resolve_finger", "write_finger_file"]

#: Fields of a finger file and their SI units ("" for numbers).
FINGER_FIELDS = {"radius": "m", "area_exponent": "", "modulus_at_1N": "Pa",
                 "ridge_density": "1/m", "ridge_half_width": "m", "micro_coefficient": "",
                 "micro_exponent": ""}
_META = ("name", "source", "version", "command", "provenance", "standard_error")


def _toml_str(text: str) -> str:
    # a JSON string is a valid TOML basic string (quotes, backslashes, control characters)
    return json.dumps(str(text), ensure_ascii=False)


def write_finger_file(path, finger: Fingerpad, *, uncertainties: dict | None = None,
                      provenance: dict | None = None) -> Path:
    """Write a finger file (TOML, SI values with their units as comments), whole or not at all:
    the fingerpad parameters of Thesis Ch 3.2.1 and Paper C Table 3.

    Parameters
    ----------
    path : str or Path
        Destination ``.toml`` file.
    finger : Fingerpad
        The finger to store.
    uncertainties : dict, optional
        Standard errors by field name, stored in a ``[standard_error]`` table.
    provenance : dict, optional
        ``version`` and ``command`` that made the file (as every tactile output records them).
    """
    lines = ["# tactile-friction finger file (SI units). Use: tactile predict --finger FILE",
             f"name = {_toml_str(finger.name)}", f"source = {_toml_str(finger.source)}"]
    lines += [f"{k} = {_toml_str(v)}" for k, v in (provenance or {}).items()]
    for key, unit in FINGER_FIELDS.items():
        comment = f"  # {unit}" if unit else ""
        lines.append(f"{key} = {float(getattr(finger, key))!r}{comment}")
    if uncertainties:
        lines.append("\n[standard_error]")
        lines += [f"{k} = {float(v)!r}" for k, v in uncertainties.items()]
    return write_atomic(path, "\n".join(lines) + "\n")


def read_finger_file(path) -> Fingerpad:
    """Read a finger file (the fingerpad parameters of Thesis Ch 3.2.1, Paper C Table 3); values
    are SI numbers or texts with units (``"11 mm"``).

    Parameters
    ----------
    path : str or Path
        A ``.toml`` file as written by :func:`write_finger_file` (missing fields fall back to
        the thesis index finger).
    """
    p = Path(path)
    if p.exists() and not p.is_file():
        raise InputError(f"finger = {str(p)!r} is not a finger file (not a regular file)")
    if p.is_file() and p.stat().st_size > 1_000_000:
        raise InputError(f"finger = {str(p)!r} is not a finger file (over 1 MB; a finger file "
                         "is a few lines of TOML)")
    try:
        data = tomllib.loads(p.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise InputError(f"finger = {str(p)!r}: no such file") from None
    except (IsADirectoryError, UnicodeDecodeError):
        raise InputError(f"finger = {str(p)!r} is not a finger file (a TOML text file)") from None
    except tomllib.TOMLDecodeError as exc:
        raise InputError(f"finger = {str(p)!r} is not valid TOML: {exc}") from None
    unknown = set(data) - set(FINGER_FIELDS) - set(_META)
    if unknown:
        raise InputError(f"finger file {str(p)!r} has unknown keys: {', '.join(sorted(unknown))} "
                         f"(expected {', '.join(FINGER_FIELDS)})")
    base = finger_preset("thesis-index")
    values = {key: as_si(data[key], f"{p.name}: {key}", unit,
                         minimum=-3.0 if key == "micro_exponent" else 0.0)
              if key in data else getattr(base, key) for key, unit in FINGER_FIELDS.items()}
    return Fingerpad(**values, name=str(data.get("name", p.stem)),
                     source=str(data.get("source", f"finger file {p.name}")))


def resolve_finger(finger) -> Fingerpad:
    """A Fingerpad from an object, a preset name (``thesis-index``, Paper C Table 3) or a finger
    file.

    Parameters
    ----------
    finger : Fingerpad, str or os.PathLike
        A Fingerpad is returned as it is; a name of :data:`FINGER_PRESETS` gives the preset;
        anything else is read as a finger file written by ``tactile finger-profile``.
    """
    if isinstance(finger, Fingerpad):
        return finger
    if isinstance(finger, str) and finger in FINGER_PRESETS:
        return finger_preset(finger)
    if isinstance(finger, os.PathLike) or str(finger).endswith(".toml") or os.sep in str(finger):
        return read_finger_file(finger)
    return finger_preset(str(finger))     # an unknown name: its error lists the presets
