"""Reference transcriptions, published values and helpers shared by several test files.

Everything here is written from the thesis text independently of the package code, so that a
test comparing the package against it can fail. Test files import from here (never from each
other); fixtures stay in ``conftest.py``.
"""

from __future__ import annotations

import contextlib
import io
import os
import subprocess
import sys
import traceback
import warnings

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


#: The warnings filters of a fresh interpreter (no ``-W``, no ``PYTHONWARNINGS``, not ``-X dev``),
#: most recent first as in ``warnings.filters``: what ``python -m tactile_friction.cli`` starts
#: with, instead of the filters pytest runs the tests under.
_PROCESS_WARNING_FILTERS = (
    ("default", DeprecationWarning, "__main__"),
    ("ignore", DeprecationWarning, ""),
    ("ignore", PendingDeprecationWarning, ""),
    ("ignore", ImportWarning, ""),
    ("ignore", ResourceWarning, ""),
)


def _exit_status(code) -> tuple[int, str]:
    """The exit status, and what is printed on stderr, when a process ends with
    ``sys.exit(code)`` (``None`` 0, an integer itself modulo 256, anything else printed and 1)."""
    if code is None:
        return 0, ""
    if isinstance(code, int):
        return code & 0xFF, ""
    return 1, f"{code}\n"


def run_cli(*args, cwd=None, input=None, timeout=None):  # noqa: A002 - subprocess.run's name
    """Run the ``tactile`` command line in this process: ``tactile_friction.cli.main(args)``
    with its standard streams captured, as ``python -m tactile_friction.cli`` would run it.

    Returns a :class:`subprocess.CompletedProcess` (``args``, ``returncode``, ``stdout``,
    ``stderr``) like :func:`run_cli_process`. What the process would do is reproduced here, so
    no test has to: ``print()`` and the command's :func:`~tactile_friction.cli._output.stdout`
    and ``stderr()`` streams are both captured; stdin reads ``input`` (or nothing, as from
    ``/dev/null``); Python warnings are shown on stderr under the filters of a fresh
    interpreter (not pytest's); an exception escaping ``main`` is a traceback on stderr and
    status 1, a ``SystemExit`` its status, as the interpreter makes them. ``main`` itself picks
    the Agg backend, sets numpy's error state and the warnings it ignores, and resets the
    output policy. Tests of the process boundary (signals, pipes, interpreter exit statuses,
    imports at start-up, environment, memory limits, concurrent processes) use
    :func:`run_cli_process`.

    Parameters
    ----------
    *args : str or os.PathLike
        Command-line arguments.
    cwd : path, optional
        Working directory during the call (restored afterwards).
    input : str, optional
        Text on stdin.
    timeout : float, optional
        Accepted for the signature of :func:`run_cli_process`; not enforced in process.
    """
    from tactile_friction import cli
    from tactile_friction.cli import _output

    argv = [os.fspath(a) for a in args]
    out, err = io.StringIO(), io.StringIO()

    def show(message, category, filename, lineno, file=None, line=None):
        err.write(warnings.formatwarning(message, category, filename, lineno, line))

    here = os.getcwd()
    stdin = sys.stdin
    try:
        if cwd is not None:
            os.chdir(cwd)
        sys.stdin = io.StringIO(input or "")
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err), \
                _output.captured_streams(out, err), warnings.catch_warnings():
            warnings.resetwarnings()
            for action, category, module in reversed(_PROCESS_WARNING_FILTERS):
                warnings.filterwarnings(action, category=category, module=module)
            warnings.showwarning = show
            try:
                status, note = _exit_status(cli.main(argv))
            except SystemExit as exc:
                status, note = _exit_status(exc.code)
            except Exception:               # noqa: BLE001 - the interpreter's traceback
                status, note = 1, traceback.format_exc()
            err.write(note)
    finally:
        sys.stdin = stdin
        os.chdir(here)
    return subprocess.CompletedProcess(["tactile", *argv], status, out.getvalue(),
                                       err.getvalue())


def run_cli_process(*args, cwd=None, input=None, timeout=180, env=None):  # noqa: A002
    """Run the ``tactile`` command line in a subprocess (``python -m tactile_friction.cli``),
    for tests of the process boundary (see :func:`run_cli`).

    Parameters
    ----------
    *args : str or os.PathLike
        Command-line arguments.
    cwd : path, optional
        Working directory.
    input : str, optional
        Text on stdin.
    timeout : float
        Seconds before the subprocess is killed.
    env : mapping, optional
        The environment (the current one by default).
    """
    return subprocess.run([sys.executable, "-m", "tactile_friction.cli", *args],
                          capture_output=True, text=True, timeout=timeout, cwd=cwd,
                          input=input, env=env)
