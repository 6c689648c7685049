"""``tactile validate``: the thesis's published numbers recomputed, with figures and a report."""

from __future__ import annotations

import sys

from ..units import InputError
from ._args import add_format
from ._output import emit_json, provenance

__all__ = ["add_parsers", "run_validate"]


def _selected(only: str | None, checks: list) -> list:
    """The checks whose id equals, or starts with, one of the comma-separated ``only``."""
    if not only:
        return checks
    wanted = [w.strip() for w in only.split(",") if w.strip()]
    unknown = [w for w in wanted if not any(c.id.startswith(w) for c in checks)]
    if unknown:
        raise InputError(f"--only = {', '.join(unknown)} matches no check id (see the ids in "
                         f"validation.json; a prefix such as 'skin.' selects a group)")
    return [c for c in checks if any(c.id.startswith(w) for w in wanted)]


def run_validate(args) -> int:
    """``tactile validate``: exit 0 when every check agrees, 1 when one does not.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments, with ``argv`` (the command line after ``tactile``).
    """
    from tqdm import tqdm

    from ..report import all_checks, run_checks, write_report

    specs = _selected(args.only, all_checks())
    command = provenance(args.argv)["command"]
    with tqdm(total=len(specs) + 8, desc="tactile validate", unit="step", file=sys.stderr,
              disable=None if not args.progress else False) as bar:
        def tick(name):
            bar.set_postfix_str(name[:40])
            bar.update(1)

        results = run_checks(specs, progress=tick)
        html_path, json_path = write_report(args.output, results, command=command,
                                            version=provenance(args.argv)["version"],
                                            figures_progress=tick)
    failing = [r for r in results if not r.agrees]
    if args.format == "json":
        emit_json({"checks": [r.as_json() for r in results], "agrees": not failing,
                   "report": str(html_path), "validation_json": str(json_path)}, args.argv)
        return 1 if failing else 0
    print(f"tactile validate: {len(results) - len(failing)} of {len(results)} checks agree "
          f"with the thesis")
    print(f"  report: {html_path}")
    print(f"  checks: {json_path}")
    if failing:
        print(f"  {len(failing)} checks do not agree (the notes in the report say why):")
        for r in failing:
            unit = f" {r.unit}" if r.unit != "1" else ""
            print(f"  - {r.id}: computed {r.computed:.4g}{unit}; published "
                  f"{r.published.text} ({r.published.source})")
    return 1 if failing else 0


def add_parsers(sub) -> None:
    """Add validate to the ``tactile`` parser.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of the ``tactile`` parser.
    """
    va = sub.add_parser("validate", help="reproduce the thesis: checks, figures, HTML report",
                        description="Recompute every published number the model computes, "
                                    "compare it with the thesis at its printed precision, "
                                    "regenerate the figures and write a self-contained HTML "
                                    "report and validation.json. Exit status 0 when every check "
                                    "agrees, 1 when any does not.")
    va.add_argument("--output", default="tactile-validation", metavar="DIR",
                    help="directory for report.html and validation.json "
                         "(default ./tactile-validation)")
    va.add_argument("--only", metavar="IDS", help="comma-separated check ids or id prefixes")
    va.add_argument("--progress", action="store_true",
                    help="show the progress bar even when stderr is not a terminal")
    add_format(va)
    va.set_defaults(run=run_validate)
