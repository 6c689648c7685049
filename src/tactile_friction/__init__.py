"""tactile-friction: predict and explain the friction a finger feels on a product surface.

A mechanistic model after J. van Kuilenburg, *A mechanistic approach to tactile friction*
(PhD thesis, University of Twente): layered skin with a scale-dependent effective modulus,
Hertz/JKR contact level by level, and two-term (adhesion + deformation) friction.

Three layers (see docs/architecture.md): pure functions (``contact``, ``skin``,
``friction``), small objects (``bodies``) and model chains (``models``, :func:`predict`).

Importing the package is light: :func:`predict` and :func:`predict_surface` are loaded on
first use (PEP 562), so ``tactile --help`` and ``import tactile_friction`` pull in numpy only.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from ._version import __version__
from .units import InputError

if TYPE_CHECKING:                                    # pragma: no cover - for type checkers
    from .api import predict, predict_surface

__all__ = ["InputError", "__version__", "predict", "predict_surface"]

_LAZY = {"predict": "api", "predict_surface": "api"}


def __getattr__(name: str) -> Any:
    """Load :func:`predict` and :func:`predict_surface` on first use (PEP 562)."""
    if name in _LAZY:
        from importlib import import_module

        value = getattr(import_module(f".{_LAZY[name]}", __name__), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'tactile_friction' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
