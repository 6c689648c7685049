"""Reference transcriptions, published values and helpers shared by several test files.

Everything here is written from the thesis text independently of the package code, so that a
test comparing the package against it can fail. Test files import from here (never from each
other); fixtures stay in ``conftest.py``.
"""

from __future__ import annotations

import subprocess
import sys

import numpy as np

#: Thesis Table 2.1 (average values), SI: (thickness, reduced modulus) per layer, then muscle.
TABLE_2_1 = {
    "dry": ([25e-6, 95e-6, 1.4e-3, 0.8e-3], [500e6, 1.5e6, 0.02e6, 2e3], 0.25e6),
    "wet": ([25e-6, 95e-6, 1.4e-3, 0.8e-3], [30e6, 1.5e6, 0.02e6, 2e3], 0.25e6),
}

#: The thesis index finger, SI: Paper C Table 3 (R0, ridge density eta, ridge half-width a1,
#: C_i, gamma) and Paper C Sec 4 / Thesis Ch 3.2.1 (inkpad area exponent n = 0.36 and
#: E_eff(1 N) = 47 kPa).
THESIS_FINGER = {
    "radius": 11e-3,
    "area_exponent": 0.36,
    "modulus_at_1N": 47e3,
    "ridge_density": 1680.0,
    "ridge_half_width": 175e-6,
    "micro_coefficient": 5000.0,
    "micro_exponent": -0.7,
}


def eq_2_9_literal(a, t, e, en):
    """Eq 2.9-2.10 transcribed term by term (independent of the weight form in the package).

    Parameters
    ----------
    a : float
        Length scale [m].
    t, e : sequence of float
        Layer thicknesses [m] and reduced moduli [Pa], from the surface down.
    en : float
        Reduced modulus of the substrate [Pa].
    """
    a = float(a)
    n = len(t) + 1
    total = 0.0
    for i in range(1, n):                       # layers i = 1 .. n-1
        s_prev = sum(t[: i - 1])
        s_here = sum(t[:i])
        if i == 1:
            f_i = 1 + 2 * t[0] / (np.pi * a)
        else:
            f_i = (1 + 2 / (np.pi * a) * s_prev) * (1 + 2 / (np.pi * a) * s_here)
        total += 2 * t[i - 1] / (f_i * np.pi * a * e[i - 1])
    f_n = 1 + 2 / (np.pi * a) * sum(t)
    total += 1 / (f_n * en)
    return 1 / total


#: Keys of a fingerpad-on-texture result's ``to_dict()`` (and of ``tactile predict`` JSON).
JSON_KEYS = {"friction_coefficient", "adhesion_friction_coefficient",
             "deformation_friction_coefficient", "friction_force", "apparent_contact_area",
             "ridge_contact_area", "real_contact_area", "contact_ratio", "relative_indentation",
             "asperity_contact_radius", "asperities_in_contact", "adhesion_force",
             "apparent_load", "valid", "warnings", "inputs"}


def run_cli(*args, cwd=None, timeout=180):
    """Run the ``tactile`` command line in a subprocess (``python -m tactile_friction.cli``).

    Parameters
    ----------
    *args : str
        Command-line arguments.
    cwd : path, optional
        Working directory.
    timeout : float
        Seconds before the subprocess is killed.
    """
    return subprocess.run([sys.executable, "-m", "tactile_friction.cli", *args],
                          capture_output=True, text=True, timeout=timeout, cwd=cwd)
