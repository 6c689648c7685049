"""Start-up (issue 14): ``tactile --help``, every subcommand's ``--help`` and a plain
``tactile predict`` import none of the heavy packages. What is imported is checked here (a
process boundary: each check runs in a fresh interpreter); how long it takes is a benchmark
(benchmarks/test_startup.py), never a timed test."""

import json
import subprocess
import sys

import pytest

HEAVY = ("scipy", "pint", "pandas", "dask", "matplotlib", "xarray", "statsmodels", "SALib",
         "SurfaceTopography", "fastapi", "pyarrow", "h5netcdf")


def _imported_after(code: str) -> dict:
    """Run ``code`` in a fresh interpreter; the heavy packages it left in ``sys.modules``."""
    probe = (f"import sys, json, io, contextlib\n{code}\n"
             f"print(json.dumps(sorted(m for m in {HEAVY!r} if m in sys.modules)))")
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                         timeout=120)
    assert out.returncode == 0, out.stderr
    return json.loads(out.stdout.strip().splitlines()[-1])


def _commands():
    from tactile_friction.cli import build_parser

    def walk(parser, prefix):
        subs = [a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction"]
        if not subs:
            yield prefix
            return
        for name, p in subs[0].choices.items():
            yield from walk(p, prefix + [name])

    return list(walk(build_parser(), []))


def test_every_help_imports_no_heavy_package():
    commands = _commands()
    assert len(commands) >= 20 and ["predict"] in commands and ["skin", "modulus"] in commands
    code = ("from tactile_friction.cli import main\n"
            f"for cmd in {[[*c, '--help'] for c in commands] + [['--help']]!r}:\n"
            "    with contextlib.redirect_stdout(io.StringIO()):\n"
            "        assert main(cmd) == 0, cmd")
    assert _imported_after(code) == []


@pytest.mark.parametrize("argv", [
    ["predict", "--texture", "R5-L20", "--load", "1N"],
    ["predict", "--tip-radius", "5um", "--spacing", "50um", "--load", "500mN", "--format",
     "json"],
    ["predict", "--texture", "R5-L50", "--skin", "damp", "--work-of-adhesion", "30 mN/m"],
    ["predict", "--texture", "R5-L20", "--hydration", "42AU,97AU", "--load", "0.2N:5N:2:log"],
])
def test_plain_predict_imports_no_heavy_package(argv):
    code = ("from tactile_friction.cli import main\n"
            "buf = io.StringIO()\n"
            "with contextlib.redirect_stdout(buf):\n"
            f"    assert main({argv!r}) == 0\n"
            "assert 'friction' in buf.getvalue()")
    assert _imported_after(code) == []


def test_package_import_is_light_and_predict_loads_on_use():
    assert _imported_after("import tactile_friction as tf\nassert tf.__version__") == []
    got = _imported_after("import tactile_friction as tf\n"
                          "r = tf.predict(tip_radius=5e-6, spacing=50e-6, normal_load=1.0)\n"
                          "assert 0.1 < r.friction_coefficient < 2")
    assert got == []


def test_only_dunder_version():
    import tactile_friction as tf

    assert isinstance(tf.__version__, str) and tf.__version__[0].isdigit()
    assert not hasattr(tf, "version")
    with pytest.raises(AttributeError, match="no attribute 'version'"):
        tf.version  # noqa: B018


def test_stored_default_calibration_is_the_refit():
    """The bundled calibration (predict's default, read without refitting) equals a fit now;
    regenerate with ``python -m tactile_friction.calibration`` when this fails."""
    from tactile_friction.calibration import best_calibration, fit_default

    stored, fresh = best_calibration().as_json(), fit_default().as_json()
    assert set(stored) == set(fresh)

    def same(a, b, where):
        if isinstance(b, dict):
            assert isinstance(a, dict) and set(a) == set(b), where
            for k in b:
                same(a[k], b[k], f"{where}.{k}")
        elif isinstance(b, float):
            assert a == pytest.approx(b, rel=1e-9), where
        else:
            assert a == b, where

    same(stored, fresh, "calibration")
    assert stored["shear_law"] == "effective-load" and stored["points"] == 5
