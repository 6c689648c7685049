"""``tactile validate``: the thesis reproduced, measurements predicted, with figures and a report."""

from __future__ import annotations

import sys
from pathlib import Path

from ..units import InputError
from ._args import add_calibration, add_format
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


def _listed(results, heading: str) -> list[str]:
    lines = [heading] if results else []
    for r in results:
        unit = f" {r.unit}" if r.unit != "1" else ""
        lines.append(f"  - {r.id}: computed {r.computed:.4g}{unit}; published "
                     f"{r.published.text} ({r.published.source})")
    return lines


def _prediction_groups(results) -> list[str]:
    """One line per model level: held-out points, mean |relative error|, how many agree."""
    groups: dict[str, list] = {}
    for r in results:
        if r.section == "prediction" and r.held_out and r.relative_error is not None:
            groups.setdefault(r.group, []).append(r)
    lines = ["  held-out predictions by level (mean |relative error|, agreeing):"] if groups else []
    width = max((len(g) for g in groups), default=0)
    for group, rs in groups.items():
        err = sum(abs(r.relative_error) for r in rs) / len(rs)
        lines.append(f"    {group:<{width}} {len(rs):>3} points  {err:>6.1%}  "
                     f"{sum(r.agrees for r in rs)} agree")
    return lines


def _count(results, what: str) -> str:
    return f"1 {what} does" if len(results) == 1 else f"{len(results)} {what}s do"


def run_validate(args) -> int:
    """``tactile validate``: exit 0 when every reproduction check agrees, 1 when one does not.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments, with ``argv`` (the command line after ``tactile``).
    """
    from tqdm import tqdm

    from ..calibration import read_calibration_file
    from ..report import all_checks, report_payload, run_checks, summary_line, write_report
    from ..report.figures import FIGURES

    calibration = (None if args.calibration is None
                   else read_calibration_file(args.calibration))
    specs = _selected(args.only, all_checks())
    command = provenance(args.argv)["command"]
    with tqdm(total=len(specs) + len(FIGURES), desc="tactile validate", unit="step",
              file=sys.stderr, disable=None if not args.progress else False) as bar:
        def tick(name):
            bar.set_postfix_str(name[:40])
            bar.update(1)

        results = run_checks(specs, progress=tick, calibration=calibration)
        from ..fileio import atomic_directory

        with atomic_directory(args.output, overwrite=args.overwrite,
                              provenance=provenance(args.argv)) as tmp:
            html_tmp, json_tmp = write_report(tmp, results, command=command,
                                              version=provenance(args.argv)["version"],
                                              figures_progress=tick, calibration=calibration)
        html_path = Path(args.output) / html_tmp.name
        json_path = Path(args.output) / json_tmp.name
    failing = [r for r in results if r.section == "reproduction" and not r.agrees]
    status = 1 if failing else 0
    if args.format == "json":
        emit_json({**report_payload(results), "report": str(html_path),
                   "validation_json": str(json_path)}, args.argv)
        return status
    lines = [f"tactile validate: {summary_line(results)}",
             f"  report: {html_path}", f"  checks: {json_path}"]
    if calibration is not None:
        lines.append(f"  calibration: {calibration.provenance} (the Ch 4.2 textures are not "
                     "counted as held out: the file's data are not known)")
    lines += _prediction_groups(results)
    lines += _listed(failing, f"  {_count(failing, 'reproduction check')} not agree (the notes "
                              "in the report say why):")
    context = [r for r in results if r.section == "context" and not r.agrees]
    lines += _listed(context, f"  {_count(context, 'context check')} not agree (they do not set "
                              "the exit status):")
    print("\n".join(lines))
    return status


def add_parsers(sub) -> None:
    """Add validate to the ``tactile`` parser.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of the ``tactile`` parser.
    """
    import argparse

    va = sub.add_parser("validate", help="reproduce the thesis, predict its measurements: checks, "
                                         "figures, HTML report",
                        description="Recompute the thesis's own computations and compare them at "
                                    "the printed precision (reproduction), predict its measured "
                                    "values with the default model, held out by leave-one-out "
                                    "where they are in the calibration data (prediction), and "
                                    "check its statements about literature values (context); "
                                    "regenerate the figures and write a self-contained HTML "
                                    "report and validation.json. Exit status 0 when every "
                                    "reproduction check agrees, 1 when one does not.",
                        formatter_class=argparse.RawDescriptionHelpFormatter,
                        epilog="Examples:\n"
                               "  tactile validate\n"
                               "  tactile validate --only skin.,probe. --output skin-check\n"
                               "  tactile validate --only texture. --format json")
    va.add_argument("--output", default="tactile-validation", metavar="DIR",
                    help="folder for report.html, validation.json and the figures "
                         "(default: ./%(default)s)")
    va.add_argument("--only", metavar="IDS",
                    help="comma-separated check ids or id prefixes, e.g. skin.,probe. "
                         "(default: every check; the ids are in validation.json)")
    va.add_argument("--progress", action="store_true",
                    help="show the progress bar even when stderr is not a terminal")
    add_calibration(va)
    add_format(va)
    va.set_defaults(run=run_validate)
