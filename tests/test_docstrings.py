"""Every public function cites its source and documents only parameters it really has."""

import importlib
import inspect
import pkgutil
import re

import numpy as np
import pytest

import tactile_friction

MODULES = [importlib.import_module(m.name) for m in pkgutil.walk_packages(
    tactile_friction.__path__, "tactile_friction.") if m.name != "tactile_friction.cli"]


def public_functions():
    seen = set()
    for mod in MODULES:
        for name, obj in vars(mod).items():
            if name.startswith("_") or not inspect.isfunction(obj):
                continue
            if obj.__module__ != mod.__name__ or obj in seen:
                continue
            seen.add(obj)
            yield pytest.param(obj, id=f"{mod.__name__}.{name}")


def documented_parameters(doc: str) -> list[str]:
    m = re.search(r"\n\s*Parameters\n\s*-+\n(.*?)(\n\s*\n\s*(Returns|Raises|Notes|Examples)\n|\Z)",
                  doc, re.S)
    if not m:
        return []
    names = []
    for line in m.group(1).splitlines():
        hit = re.match(r"^    ([A-Za-z_][\w, ]*?)(\s*:.*)?$", line)
        if hit and not line.startswith("     "):
            names += [n.strip() for n in hit.group(1).split(",")]
    return names


def _documented(func):
    return documented_parameters("\n" + inspect.getdoc(func).replace("\n", "\n    ")
                                 .replace("\n    Parameters", "\nParameters"))


def test_parser_reads_a_real_docstring():
    from tactile_friction.contact import hertz_contact_radius
    assert _documented(hertz_contact_radius) == ["radius", "normal_load", "reduced_modulus"]


@pytest.mark.parametrize("func", list(public_functions()))
def test_docstring_parameters_match_signature(func):
    doc = inspect.getdoc(func) or ""
    assert doc, f"{func.__qualname__} has no docstring"
    params = set(inspect.signature(func).parameters)
    for name in _documented(func):
        assert name in params, f"{func.__qualname__} documents {name!r} not in its signature"


PHYSICS_MODULES = ("contact.", "skin.layered.", "skin.powerlaw.", "skin.indentation.",
                   "friction.", "models.ball", "models.finger", "models.probe", "models.scaling")


@pytest.mark.parametrize("func", [p for p in public_functions()
                                  if p.id.split("tactile_friction.", 1)[1].startswith(
                                      PHYSICS_MODULES)])
def test_physics_functions_cite_an_equation(func):
    doc = inspect.getdoc(func) or ""
    module_doc = inspect.getmodule(func).__doc__ or ""
    assert re.search(r"Eq|Paper|Table|Ch \d", doc + module_doc), func.__qualname__


def test_documented_parameters_parser():
    def f(a, b, c):
        """X.

        Parameters
        ----------
        a : float
            Thing.
        b, c : float
            Things.
        """
    doc = "\n" + inspect.getdoc(f).replace("\n", "\n    ").replace("\n    Parameters",
                                                                     "\nParameters")
    assert documented_parameters(doc) == ["a", "b", "c"]
    assert np.all([n in inspect.signature(f).parameters for n in documented_parameters(doc)])
