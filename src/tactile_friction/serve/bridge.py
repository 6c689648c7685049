"""The web API's bridge to the command line: a query becomes the command's arguments, and the
command runs in this process, so every number the API returns is what ``tactile ... --format
json`` prints for the same inputs.

Query parameters take the command's option names, with dashes or underscores
(``tip-radius`` or ``tip_radius``), and the same texts with units (``5um``, ``1N``); a flag
without a value (``--band``) takes ``true``/``false``. Options that name files on the server or
write files (``--output``, ``--plot``, ``--csv``, ``--calibration``, ``--topography``,
``--metadata``, a finger file, a dask scheduler address) are not accepted from a query: the
server reads only the files uploaded to it.
"""

from __future__ import annotations

import argparse
import io
import json
import threading
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

__all__ = ["CommandResult", "QueryError", "argv_from_query", "run_command", "subparser"]

#: Options a query may not set (they name server files, write files or reach other hosts).
FORBIDDEN = frozenset({"output", "plot", "csv", "calibration", "topography", "metadata",
                       "scheduler", "progress", "plot_axes", "format", "help", "overwrite",
                       "workers", "chunk_points"})

_LOCK = threading.Lock()
_PARSER: argparse.ArgumentParser | None = None


class QueryError(ValueError):
    """A query that does not make a valid command (HTTP 422)."""


@dataclass(frozen=True)
class CommandResult:
    """What a command printed and its exit status."""

    status: int
    stdout: str
    stderr: str

    def json(self) -> dict:
        """The JSON the command printed."""
        return json.loads(self.stdout)

    @property
    def message(self) -> str:
        """The command's one-line error, without the ``tactile: error:`` prefix."""
        lines = [ln for ln in self.stderr.splitlines() if ln.strip()]
        errors = [ln[len("tactile: error: "):] for ln in lines
                  if ln.startswith("tactile: error: ")]
        if errors:
            return "; ".join(errors)
        text = lines[-1] if lines else f"exit status {self.status}"
        return text[len("tactile: "):] if text.startswith("tactile: ") else text


def _parser() -> argparse.ArgumentParser:
    global _PARSER
    if _PARSER is None:
        from ..cli import build_parser

        _PARSER = build_parser()
    return _PARSER


def subparser(path: Sequence[str]) -> argparse.ArgumentParser:
    """The parser of a (sub)command: ``["predict"]``, ``["skin", "modulus"]``.

    Parameters
    ----------
    path : sequence of str
        The command words.
    """
    p = _parser()
    for word in path:
        sub = next(a for a in p._actions if isinstance(a, argparse._SubParsersAction))
        p = sub.choices[word]
    return p


def _options(path: Sequence[str]) -> dict[str, argparse.Action]:
    """Query names (option strings without dashes, with ``-`` and ``_``) to their actions."""
    out = {}
    for action in subparser(path)._actions:
        if not action.option_strings or action.dest in FORBIDDEN:
            continue
        for opt in action.option_strings:
            if opt.startswith("--"):
                name = opt[2:]
                out[name] = action
                out[name.replace("-", "_")] = action
        out[action.dest] = action
    return out


_TRUE = {"", "1", "true", "yes", "on"}
_FALSE = {"0", "false", "no", "off"}


def argv_from_query(path: Sequence[str], query: Iterable[tuple[str, str]],
                    positionals: Sequence[str] = ()) -> list[str]:
    """The command line of a query: ``predict?texture=R5-L50&load=1N`` ->
    ``["predict", "--texture", "R5-L50", "--load", "1N", "--format", "json"]``.

    Parameters
    ----------
    path : sequence of str
        The command words.
    query : iterable of (str, str)
        The query's parameters, in order.
    positionals : sequence of str
        Positional arguments (uploaded files' server paths).
    """
    options = _options(path)
    argv = [*path, *positionals]
    seen = set()
    for key, value in query:
        action = options.get(key)
        if action is None:
            known = sorted({k for k in options if "_" not in k})
            raise QueryError(f"unknown parameter {key!r} for {' '.join(path)}: expected one "
                             f"of {', '.join(known)}")
        if action.dest in seen:
            raise QueryError(f"parameter {key!r} is given twice")
        seen.add(action.dest)
        spelled = "--" + key.replace("_", "-")
        opt = spelled if spelled in action.option_strings else next(
            o for o in action.option_strings if o.startswith("--"))
        if action.nargs == 0:
            v = value.strip().lower()
            if v in _TRUE:
                argv.append(opt)
            elif v not in _FALSE:
                raise QueryError(f"parameter {key!r} = {value!r}: expected true or false")
            continue
        if action.dest == "finger":
            from ..bodies import FINGER_PRESETS

            if value not in FINGER_PRESETS:
                raise QueryError(f"finger = {value!r}: the web API takes a finger preset "
                                 f"({', '.join(FINGER_PRESETS)}), not a file")
        argv.append(f"{opt}={value}")      # "=": a value may start with "-"
    return argv + ["--format", "json"]


def run_command(argv: Sequence[str]) -> CommandResult:
    """Run ``tactile ARGV`` in this process and collect what it printed.

    Commands run one at a time, their output collected from this thread's streams
    (:func:`tactile_friction.cli._output.captured_streams`).

    Parameters
    ----------
    argv : sequence of str
        The arguments after ``tactile``.
    """
    from ..cli import captured_streams, main

    out, err = io.StringIO(), io.StringIO()
    # the command's streams are this thread's own (a context variable), not sys.stdout,
    # which other threads (the server, a test runner) may swap while it runs
    with _LOCK, captured_streams(out, err):
        try:
            status = main(list(argv))
        except SystemExit as exc:           # argparse refusing an argument
            status = int(exc.code) if isinstance(exc.code, int) else 2
    return CommandResult(status, out.getvalue(), err.getvalue())


def parse_only(argv: Sequence[str]) -> argparse.Namespace:
    """The parsed arguments of ``argv`` (``QueryError`` when argparse refuses them).

    Parameters
    ----------
    argv : sequence of str
        The arguments after ``tactile``.
    """
    from ..cli import captured_streams

    err = io.StringIO()
    with _LOCK, captured_streams(io.StringIO(), err):
        try:
            return _parser().parse_args(list(argv))
        except SystemExit:
            lines = [ln for ln in err.getvalue().splitlines() if ln.strip()]
            raise QueryError(lines[-1].replace("tactile: error: ", "") if lines else
                             "invalid arguments") from None


def query_items(params: Mapping | Iterable) -> list[tuple[str, str]]:
    """``(key, value)`` pairs of a query (a Starlette ``QueryParams`` or a dict).

    Parameters
    ----------
    params : mapping or iterable of pairs
        The query.
    """
    if hasattr(params, "multi_items"):
        return list(params.multi_items())
    if isinstance(params, Mapping):
        return [(str(k), str(v)) for k, v in params.items()]
    return [(str(k), str(v)) for k, v in params]
