"""The ``tactile`` command line: the parser, and the one place where errors become messages.

Every command is a function ``run_<command>(args) -> int`` in the module of its theme
(:mod:`.model`, :mod:`.validate`, :mod:`.design`, :mod:`.measurement`) that returns its exit
status; :func:`main` turns exceptions into one-line messages and the exit statuses of the
conventions page: 0 the job ran, 1 it found what it checks for does not hold, 2 bad input
(an argument, an input file, an unusable output path), 3 the environment failed (permission,
disk full, memory), 130 after Ctrl-C, 141 on a closed pipe, 70 for an unexpected error (a bug).
"""

from __future__ import annotations

import argparse
import errno
import os
import sys
import warnings
from collections.abc import Sequence

import numpy as np

from .. import __version__
from ..units import InputError
from . import campaign, design, measurement, model, serve, stresses, surface, validate
from ._args import TactileParser
from ._output import (
    captured_streams,
    output_policy,
    reset_output_policy,
    stderr,
    use_agg_backend,
)

__all__ = ["build_parser", "captured_streams", "main"]

#: OSError numbers that mean the path the user gave cannot be used as given (exit 2); every
#: other OSError is the environment failing (exit 3).
_BAD_PATH = {errno.ENOENT, errno.EISDIR, errno.ENOTDIR, errno.ENAMETOOLONG, errno.EEXIST}


def build_parser() -> argparse.ArgumentParser:
    """The ``tactile`` parser with every subcommand."""
    parser = TactileParser(
        prog="tactile",
        description="Predict and explain the friction a finger feels on a surface "
                    "(mechanistic model after van Kuilenburg's thesis). Quantities take "
                    "units: 5um, 20mN/m, 1N, 47kPa.",
        epilog="Examples:\n  tactile validate\n  tactile predict --texture R5-L50\n"
               "  tactile predict --tip-radius 5um --spacing 50um --load 1N --format json\n"
               "  tactile skin modulus --length-scale 1um:10mm:13\n"
               "  tactile probe --case 6\n"
               "  tactile predict --sandpaper P400 --skin damp\n"
               "  tactile topography scan.x3p --load 1N --plot spots.png",
        formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--version", action="version", version=f"tactile {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    model.add_parsers(sub)
    validate.add_parsers(sub)
    measurement.add_parsers(sub)
    design.add_parsers(sub)
    stresses.add_parsers(sub)
    surface.add_parsers(sub)
    campaign.add_parsers(sub)
    serve.add_parsers(sub)
    _add_overwrite(sub)
    return parser


def _add_overwrite(sub) -> None:
    """``--overwrite`` on every command that writes files (conventions page, Files)."""
    for p in sub.choices.values():
        inner = [a for a in p._actions if isinstance(a, argparse._SubParsersAction)]
        if inner:
            _add_overwrite(inner[0])
            continue
        dests = {a.dest for a in p._actions}
        if dests & {"output", "plot", "csv"} and "overwrite" not in dests:
            p.add_argument("--overwrite", action="store_true",
                           help="replace existing output files that tactile did not write "
                                "(an input is never replaced)")


def _error(message: str, status: int) -> int:
    print(f"tactile: error: {message}", file=stderr())
    return status


def _os_error(exc: OSError) -> int:
    where = f"{exc.filename}: " if exc.filename else ""
    text = f"{where}{exc.strerror or exc}"
    if exc.errno in _BAD_PATH:
        return _error(text, 2)
    return _error(text, 3)


def run() -> None:
    """The ``tactile`` executable (and ``python -m tactile_friction``): :func:`main` in a
    process of its own, which it leaves with the exit status."""
    sys.exit(main(own_process=True))


def main(argv: Sequence[str] | None = None, *, own_process: bool = False) -> int:
    """Entry point of the ``tactile`` command; returns the exit status.

    Parameters
    ----------
    argv : sequence of str, optional
        The arguments after ``tactile`` (``sys.argv[1:]`` by default).
    own_process : bool
        True when the process is the command's (the ``tactile`` executable, :func:`run`): a
        command may then make process-wide settings (``tactile sweep``:
        ``sweep.reuse_freed_memory``). False (the default) in a caller's process (a Python
        program, the tests, ``tactile serve``), which the command leaves as it found it.
    """
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        args = build_parser().parse_args(argv)
    except SystemExit as exc:           # --help, --version, or a refused argument (one line)
        return exc.code if isinstance(exc.code, int) else 2
    if not getattr(args, "run", None):
        getattr(args, "help_parser", build_parser()).print_help(sys.stderr)
        return 2
    args.argv = argv
    args.own_process = own_process
    use_agg_backend()
    policy = output_policy(args)
    try:
        # non-finite results are flagged in the output, not warned about on stderr
        with np.errstate(all="ignore"), warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)
            return int(args.run(args))
    except InputError as exc:
        return _error(str(exc), 2)
    except KeyboardInterrupt:
        print("tactile: interrupted", file=stderr())
        return 130
    except BrokenPipeError:
        # the reader went away (| head): say nothing, and keep Python from failing on exit
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 141
    except MemoryError:
        return _error("out of memory: try a smaller grid or --chunk-points", 3)
    except OSError as exc:
        return _os_error(exc)
    except Exception as exc:  # noqa: BLE001 - the one place unexpected errors are reported
        return _error(f"unexpected {type(exc).__name__}: {exc} (this is a bug; please report "
                      "it with the command that caused it)", 70)
    finally:
        reset_output_policy(policy)
