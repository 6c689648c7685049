"""``tactile campaign``: a measurement campaign's results store and its analyses (Paper E).

Subcommands: ``add`` (analyse recordings into the store with their conditions), ``set``
(change the conditions of a stored recording), ``list``, ``report`` (friction per group of
factors, the model beside it), ``variation`` (sources of variation, repeat trend, hydration)
and ``export`` (every stroke as Parquet or CSV).
"""

from __future__ import annotations

import csv
import io
import math
import sys
from pathlib import Path

from ..campaign.report import is_missing
from ..units import InputError
from ._output import check_output, emit_json, provenance, provenance_comment

__all__ = ["add_parsers", "run_campaign_add", "run_campaign_export", "run_campaign_list",
           "run_campaign_report", "run_campaign_set", "run_campaign_variation"]

_CONDITION_HELP = {
    "subject": ("NAME", "who the finger belongs to, any name, e.g. S1"),
    "digit": ("DIGIT", "the digit, a choice: index, middle, ring, little or thumb (Paper E Sec "
                       "3.2)"),
    "sample": ("NAME", "the sample touched, any name; a texture preset name (R5-L50 ...) links "
                       "the texture, its spacing and the model"),
    "skin": ("STATE", "skin state, a choice: cleaned, normal, damp or hydrated (Paper E Sec 3.1)"),
    "hydration": ("AU", "Corneometer reading [AU], e.g. 42AU (default: the recording's "
                        "hydration column, if any)"),
    "orientation": ("ANGLE", "finger orientation, 0deg (pad) to 80deg (tip), e.g. 30deg "
                             "(Paper E Sec 3.3)"),
    "load": ("FORCE", "nominal normal load of the condition, e.g. 1N (Paper E Sec 3.4)"),
    "repeat": ("N", "repeat number, a whole number 1, 2, ... (Paper E Sec 3.6)"),
    "day": ("YYYY-MM-DD", "day of the measurement, a date, e.g. 2026-03-14"),
    "speed": ("SPEED", "sliding speed, e.g. 10mm/s, when the recording has no position column "
                       "(for the texture fundamental v/lambda)"),
}


def _store(path, *, create=False):
    from ..campaign.store import CampaignStore

    return CampaignStore(path, create=create)


def _condition_args(args) -> dict:
    from ..campaign.conditions import CONDITION_OPTIONS, parse_conditions

    return parse_conditions({k: getattr(args, k, None) for k in CONDITION_OPTIONS})


def run_campaign_add(args) -> int:
    """``tactile campaign add``: analyse recordings into a campaign store, one transaction.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments, with ``argv`` (the command line after ``tactile``).
    """
    from ..campaign.conditions import match_metadata, merge_conditions, read_metadata
    from ..campaign.ingest import analyse_files
    from .measurement import analysis_options, reader_options

    ropts, aopts = reader_options(args), analysis_options(args)
    options = _condition_args(args)
    metadata, rows = None, {}
    if args.metadata:
        if not Path(args.metadata).is_file():
            raise InputError(f"--metadata {args.metadata!r}: no such file")
        metadata = read_metadata(args.metadata)
        rows = match_metadata(args.files, metadata)
    db = Path(args.store)
    for f in args.files:
        if Path(f).exists() and db.exists() and Path(f).resolve() == db.resolve():
            raise InputError(f"{f}: is the campaign store itself, not a recording")
    existing = _store(db) if db.exists() else None       # not created before it is needed
    try:
        known = existing.known_hashes if existing is not None else None
        entries, skipped = analyse_files(
            args.files, lambda path: merge_conditions(path, options, rows.get(path)), ropts,
            aopts, known=(lambda d: known([d]).get(d)) if known else None,
            progress=True if args.progress else None)
        store = existing or _store(db, create=True)
        existing = store
        summary = store.add(entries, command=provenance(args.argv)["command"])
    finally:
        if existing is not None:
            existing.close()
    summary.skipped[:0] = skipped
    unmatched = [f for f in args.files if metadata is not None and rows.get(f) is None]
    if args.format == "json":
        emit_json({"store": str(db), "added": [{"path": p, "recording": i}
                                               for p, i in summary.added],
                   "skipped": [{"path": p, "reason": r} for p, r in summary.skipped],
                   "strokes": summary.strokes, "without_metadata": unmatched}, args.argv)
        return 0
    print(f"{db}: added {len(summary.added)} recording(s) with {summary.strokes} strokes; "
          f"skipped {len(summary.skipped)}")
    for p, r in summary.skipped:
        print(f"  skipped {p}: {r}")
    for p in unmatched:
        print(f"  note: {p} has no row in --metadata (only the options apply)")
    return 0


def run_campaign_set(args) -> int:
    """``tactile campaign set``: change the conditions of recordings already in the store.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments, with ``argv``.
    """
    from ..campaign.ingest import feature_updates

    conditions = _condition_args(args)
    if not conditions:
        raise InputError("campaign set: give at least one condition to change (--sample, "
                         "--skin, --load ...)")
    with _store(args.store) as store:
        located = [store.locate(f) for f in args.files]
        rows = [r for r, _ in located]
        notes = [n for _, n in located if n]
        for row in rows:
            current = dict(store.conn.execute(
                "SELECT * FROM conditions WHERE recording_id=?", (row["id"],)).fetchone())
            merged = {**current, **conditions}
            if "sample" in conditions and "texture" not in conditions:
                merged["texture"] = conditions.get("texture")
            strokes = feature_updates(store.stroke_rows(row["id"]), merged,
                                      row["sample_rate"])
            store.set_conditions(row["id"], {k: merged[k] for k in conditions.keys()
                                             | ({"texture"} if "sample" in conditions else set())},
                                 strokes)
    if args.format == "json":
        emit_json({"store": str(args.store), "changed": [r["path"] for r in rows],
                   "conditions": conditions, "warnings": notes}, args.argv)
    else:
        print(f"{args.store}: conditions of {len(rows)} recording(s) changed: "
              + ", ".join(f"{k} = {_show(k, v)}" for k, v in conditions.items()))
        for n in notes:
            print(f"  note: {n}")
    return 0


def _show(name: str, value) -> str:
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "-"
    if name == "orientation":
        return f"{math.degrees(value):.4g} deg"
    if name == "hydration":
        return f"{value:.4g} AU"
    if name == "load":
        return f"{value:.4g} N"
    if name == "speed":
        return f"{value * 1e3:.4g} mm/s"
    if isinstance(value, float):
        return f"{value:.4g}"
    return str(value)


_LIST_COLUMNS = ("id", "path", "strokes", "friction_coefficient", "subject", "digit", "sample",
                 "skin", "hydration", "orientation", "load", "repeat", "day", "speed")


def run_campaign_list(args) -> int:
    """``tactile campaign list``: the recordings of a store with their conditions.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments, with ``argv``.
    """
    with _store(args.store) as store:
        recs = store.recordings()
    if args.format == "json":
        emit_json({"store": str(args.store), "recordings": recs}, args.argv)
        return 0
    if args.format == "csv":
        sys.stdout.write(provenance_comment(args.argv) + _csv(recs, list(recs[0]) if recs
                                                               else list(_LIST_COLUMNS)))
        return 0
    if not recs:
        print(f"{args.store}: no recordings yet (tactile campaign add {args.store} FILE ...)")
        return 0
    head = ["id", "path", "strokes", "mu", "subject", "digit", "sample", "skin", "hydration",
            "orient.", "load", "repeat", "day"]
    rows = [[str(r["id"]), r["path"], str(r["strokes"]),
             _show("mu", r["friction_coefficient"]), *(_show(k, r[k]) for k in (
                 "subject", "digit", "sample", "skin", "hydration", "orientation", "load",
                 "repeat", "day"))] for r in recs]
    print(_aligned(head, rows))
    return 0


def _aligned(head, rows) -> str:
    widths = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h)
              for i, h in enumerate(head)]
    out = ["  ".join(h.ljust(w) for h, w in zip(head, widths, strict=True))]
    out += ["  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)) for r in rows]
    return "\n".join(out)


def _csv(records, columns) -> str:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=columns, lineterminator="\n", extrasaction="ignore")
    w.writeheader()
    for r in records:
        w.writerow({k: ("" if is_missing(r.get(k)) else r.get(k)) for k in columns})
    return buf.getvalue()


def _records(frame) -> list[dict]:
    """DataFrame rows as plain dicts (NaN and pandas NA -> None)."""
    import pandas as pd

    out = []
    for rec in frame.to_dict("records"):
        out.append({k: (None if (v is None or (not isinstance(v, (list, tuple, str, bytes))
                                                and pd.isna(v))) else
                        (v.item() if hasattr(v, "item") else v)) for k, v in rec.items()})
    return out


def run_campaign_report(args) -> int:
    """``tactile campaign report``: friction per group of factors (Paper E Sec 3, Eq 3), and
    with ``--predict`` the shipped model beside it.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments, with ``argv``.
    """
    from ..campaign.report import (
        HYDRATION_BIN,
        group_statistics,
        parse_factors,
        predictions,
        select,
    )

    by = parse_factors(args.by)
    _check_output(args)
    with _store(args.store) as store:
        frame = select(store.strokes_frame(), args.select)
    groups = _records(group_statistics(frame, by, population=args.population_sd))
    preds = predictions(frame, by, population=args.population_sd) if args.predict else None
    payload = {"store": str(args.store), "by": by, "select": args.select,
               "sd": "population (n, Paper E Eq 3)" if args.population_sd else "sample (n - 1)",
               "hydration_bin": HYDRATION_BIN if "hydration" in by else None,
               "groups": groups}
    if preds is not None:
        payload["predictions"] = preds
        payload["predictions_note"] = (
            "held out: the shipped default model was calibrated on the thesis's Ch 4.2 "
            "measurements, none of this campaign's")
    if args.output:
        _write_report_dir(args, payload, by, frame, groups, preds)
    if args.format == "json":
        emit_json(payload, args.argv)
        return 0
    if not groups:
        print(f"{args.store}: no strokes to report")
        return 0
    head = [*by, "recordings", "strokes", "mean mu", "SD", "SD of rec. means", "CV",
            "stick-slip"]
    rows = [[*(_show(k, g[k]) for k in by), str(g["recordings"]), str(g["strokes"]),
             _show("mu", g["mean"]), _show("mu", g["sd"]),
             _show("mu", g["sd_of_recording_means"]),
             "-" if is_missing(g["cv"]) else f"{100 * g['cv']:.1f}%",
             f"{100 * g['stick_slip_share']:.0f}%"] for g in groups]
    print(f"{args.store}: mu by {', '.join(by)} ({payload['sd']} SDs)")
    print(_aligned(head, rows))
    if preds is not None:
        print("\nmodel beside measurement (held out: the default model was calibrated on the "
              "thesis's Ch 4.2 data, none of this campaign's)")
        ph = ["sample", "skin", *(["load"] if "load" in by else []), "Fz [N]", "measured",
              "SD", "predicted", "residual [SD]", "valid"]
        prow = [[_show("s", p["sample"]), _show("s", p["skin"]),
                 *([_show("load", p["load"])] if "load" in by else []),
                 f"{p['normal_load']:.3g}", _show("mu", p["measured"]),
                 f"{_show('mu', p['measured_sd'])} ({p['sd_basis']})",
                 _show("mu", p["predicted"]),
                 "-" if p["residual_sd"] is None else f"{p['residual_sd']:+.2f}",
                 "-" if p["valid"] is None else ("yes" if p["valid"] else "no")]
                for p in preds]
        print(_aligned(ph, prow) if prow else "  (no recording has a sample condition)")
        for p in preds:
            for note in ([p["note"]] if p["note"] else []) + p["warnings"]:
                print(f"  - {p['sample']} / {p['skin'] or 'normal'}: {note}")
    if args.output:
        print(f"written: {args.output}/ (groups.csv, report.json, report.html"
              + (", predictions.csv" if preds is not None else "") + ")")
    return 0


def _write_report_dir(args, payload, by, frame, groups, preds) -> None:
    from ..campaign.page import campaign_page
    from ..campaign.plots import plot_group_means, plot_parity
    from ..fileio import atomic_directory
    from ._output import write_json_file

    prov = provenance(args.argv)
    with atomic_directory(args.output, overwrite=args.overwrite,
                          inputs=_inputs(args, frame), provenance=prov) as out:
        cols = [*by, "recordings", "strokes", "mean", "sd", "sd_of_recording_means", "cv",
                "stick_slip_share"]
        (out / "groups.csv").write_text(provenance_comment(args.argv) + _csv(groups, cols),
                                        encoding="utf-8")
        figures = {"group_means.png": plot_group_means(groups, by)}
        if preds is not None:
            pcols = list(preds[0]) if preds else ["sample", "skin"]
            pcols = [c for c in pcols if c != "warnings"]
            (out / "predictions.csv").write_text(provenance_comment(args.argv)
                                                 + _csv(preds, pcols), encoding="utf-8")
            if any(p["predicted"] is not None for p in preds):
                figures["parity.png"] = plot_parity(preds)
        for name, png in figures.items():
            (out / name).write_bytes(png)
        write_json_file(out / "report.json", payload, args.argv)
        (out / "report.html").write_text(campaign_page(payload, list(figures), prov),
                                         encoding="utf-8")


def run_campaign_variation(args) -> int:
    """``tactile campaign variation``: sources of variation (Paper E Sec 3.7), the repeat
    trend (Sec 3.6, Fig 10) and the correlation with hydration (Sec 3.1).

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments, with ``argv``.
    """
    from ..campaign.report import parse_factors, select
    from ..campaign.variation import hydration_correlation, repeat_trend_by_repeat, variance_components

    _check_output(args)
    with _store(args.store) as store:
        frame = select(store.strokes_frame(), args.select)
    if frame.empty:
        raise InputError(f"{args.store}: no strokes" + (f" match --select {args.select}"
                                                       if args.select else " in the store yet"))
    factors = parse_factors(args.factors) if args.factors else None
    try:
        dec = variance_components(frame, factors)
    except InputError as exc:
        raise InputError(f"--factors: {exc}") from None
    trend = _or_reason(lambda: repeat_trend_by_repeat(frame))
    hyd = _or_reason(lambda: hydration_correlation(frame))
    payload = {"store": str(args.store), "select": args.select,
               "variance_components": dec.to_json(),
               "repeat_trend": trend.to_json() if hasattr(trend, "to_json") else trend,
               "hydration_correlation": hyd.to_json() if hasattr(hyd, "to_json") else hyd}
    if args.output:
        from ..campaign.plots import plot_hydration, plot_repeat_trend, plot_variance_shares
        from ..fileio import atomic_directory
        from ._output import write_json_file

        with atomic_directory(args.output, overwrite=args.overwrite,
                              inputs=_inputs(args, frame), provenance=provenance(args.argv)) as out:
            (out / "variance_shares.png").write_bytes(plot_variance_shares(dec))
            if hasattr(trend, "to_json"):
                (out / "repeat_trend.png").write_bytes(plot_repeat_trend(frame, trend))
            if hasattr(hyd, "to_json"):
                (out / "hydration.png").write_bytes(plot_hydration(frame, hyd))
            write_json_file(out / "variation.json", payload, args.argv)
    if args.format == "json":
        emit_json(payload, args.argv)
        return 0
    print(_variation_text(payload))
    if args.output:
        print(f"written: {args.output}/ (variation.json and plots)")
    return 0


def _check_output(args) -> None:
    if args.output is not None and not str(args.output).strip():
        raise InputError("--output is empty: give a folder name")


def _inputs(args, frame) -> list:
    """What an output folder must not hold: the store and the recordings it was made from."""
    return [args.store, *sorted(set(frame["path"]))] if "path" in frame else [args.store]


def _or_reason(fn):
    try:
        return fn()
    except InputError as exc:
        return {"reason": str(exc)}


def _variation_text(payload) -> str:
    """The variation payload as text (the JSON holds every number)."""
    lines = []
    vc = payload["variance_components"]
    lines.append(f"{payload['store']}: sources of variation of ln mu (Paper E Sec 3.7; "
                 f"{vc['n_strokes']} strokes, {vc['n_recordings']} recordings)")
    for name in vc["components"]:
        share, se = vc["shares"].get(name), vc["share_standard_errors"].get(name)
        sd = vc["standard_deviations"].get(name)
        lines.append(f"  {name:<12} share {_pct(share):>6}"
                     + (f" +- {_pct(se)}" if se is not None else "")
                     + (f"   SD {sd:.3g} in ln mu" if sd is not None else ""))
    for name, why in vc.get("dropped", {}).items():
        lines.append(f"  not in the model: {name}: {why}")
    for n in vc.get("notes", []) + [f"confounded: {c}" for c in vc.get("confounded", [])]:
        lines.append(f"  note: {n}")
    tr = payload["repeat_trend"]
    if tr.get("reason"):
        lines.append(f"repeat trend: {tr['reason']}")
    else:
        parts = [f"{k} = {tr[k]:.4g}" + (f" +- {tr[k + '_se']:.2g}" if tr.get(k + "_se")
                                         is not None else "")
                 for k in ("initial", "plateau", "decay_repeats") if tr.get(k) is not None]
        off = (f"levels off from repeat {tr['levels_off_at']:.3g}" if tr.get("levels_off")
               else "not levelled off")
        lines.append(f"repeat trend (Paper E Fig 10, {tr['model']}): " + ", ".join(parts)
                     + f"; {off}")
        lines += [f"  note: {n}" for n in tr.get("notes", [])]
    hy = payload["hydration_correlation"]
    if hy.get("reason") and "overall" not in hy:
        lines.append(f"hydration: {hy['reason']}")
    else:
        for label, st in [("all", hy["overall"]), *hy.get("by_skin", {}).items()]:
            if st.get("pearson_r") is None:
                lines.append(f"hydration ({label}): {st.get('reason') or 'not computed'}")
            else:
                lines.append(f"hydration ({label}, {st['n_recordings']} recording means): "
                             f"r = {st['pearson_r']:+.2f} (p = {st['pearson_p']:.2g}), slope "
                             f"{st['slope']:.3g} +- {st['slope_se']:.2g} per AU")
    return "\n".join(lines)


def _pct(v) -> str:
    return "-" if v is None else f"{100 * v:.1f}%"


def run_campaign_export(args) -> int:
    """``tactile campaign export``: every stroke with its recording's conditions, as Parquet
    or CSV (by the output's suffix), written whole or not at all.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed arguments, with ``argv``.
    """
    from ..fileio import atomic_path

    out = Path(args.output)
    suffix = out.suffix.lower()
    if suffix not in (".parquet", ".csv"):
        raise InputError(f"--output {args.output!r}: give a .parquet or .csv file")
    with _store(args.store) as store:
        frame = store.strokes_frame()
        stored = {Path(r["path"]).resolve() for r in store.recordings()}
    if out.exists() and out.resolve() in stored | {Path(args.store).resolve()}:
        raise InputError(f"--output {args.output!r} is an input (the store or one of its "
                         "recordings): an output never replaces an input")
    check_output(out)
    prov = provenance(args.argv)
    with atomic_path(out) as tmp:
        if suffix == ".parquet":
            import pyarrow.parquet as pq

            table = _arrow_table(frame)
            meta = {**(table.schema.metadata or {}),
                    b"tactile_version": prov["version"].encode(),
                    b"tactile_command": prov["command"].encode()}
            pq.write_table(table.replace_schema_metadata(meta), tmp)
        else:
            with open(tmp, "w", encoding="utf-8", newline="") as fh:
                fh.write(provenance_comment(args.argv))
                frame.to_csv(fh, index=False, lineterminator="\n")
    if args.format == "json":
        emit_json({"store": str(args.store), "output": str(out), "strokes": len(frame)},
                  args.argv)
    else:
        print(f"written: {out} ({len(frame)} strokes, {frame['recording'].nunique()} "
              "recordings)")
    return 0


#: Arrow types of the exported columns (the schema does not depend on which values are
#: missing); other columns are written as pyarrow infers them.
_ARROW_TYPES = {"recording": "int64", "stroke_index": "int64", "stick_slip_events": "int64",
                "repeat": "int64", "stick_slip": "bool", "fundamental_above_nyquist": "bool",
                "hydration_measured": "bool"}
_TEXT = ("path", "direction", "speed_source", "slip_times", "subject", "digit", "sample",
         "texture", "skin", "day")


def _arrow_table(frame):
    """The strokes as an Arrow table with a fixed schema (floats as float64, counts as int64,
    flags as bool, names as string; missing values null)."""
    import pandas as pd
    import pyarrow as pa

    columns, fields = [], []
    for name in frame.columns:
        col = frame[name]
        if name in _TEXT:
            typ = pa.string()
            values = [None if is_missing(v) else str(v) for v in col.astype(object)]
        elif name in _ARROW_TYPES:
            typ = pa.int64() if _ARROW_TYPES[name] == "int64" else pa.bool_()
            values = [None if pd.isna(v) else (int(v) if typ == pa.int64() else bool(v))
                      for v in col.astype(object)]
        else:
            typ = pa.float64()
            values = col.astype(float).to_numpy()
        columns.append(pa.array(values, type=typ, from_pandas=True))
        fields.append(pa.field(name, typ))
    return pa.Table.from_arrays(columns, schema=pa.schema(fields))


def _add_conditions(parser, *, changing: bool = False) -> None:
    for name, (metavar, text) in _CONDITION_HELP.items():
        if changing:                    # campaign set: a condition not given is left as it is
            text = text.split(" (default:")[0]
        flags = [f"--{name}"] + (["--normal-load"] if name == "load" else [])
        parser.add_argument(*flags, dest=name, metavar=metavar, help=text)


def _add_select(parser) -> None:
    parser.add_argument("--select", metavar="FACTOR=VALUE[,...]",
                        help="only the recordings with these conditions, e.g. "
                             "subject=S1,sample=R5-L50 or load=1N")


def add_parsers(sub) -> None:
    """Add ``campaign`` and its subcommands to the ``tactile`` parser.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of the ``tactile`` parser.
    """
    import argparse

    from ._args import add_format
    from .measurement import add_analysis_options, add_reader_options

    fmt = argparse.RawDescriptionHelpFormatter
    store_help = "the campaign store, an SQLite file (made by tactile campaign add)"
    camp = sub.add_parser(
        "campaign", help="a measurement campaign's results store (SQLite) and its analyses",
        description="Keep every analysed stroke of a campaign with its conditions in one "
                    "SQLite file, and report on it (Paper E Sec 3).", formatter_class=fmt,
        epilog="Examples:\n  tactile campaign add lab.db day1/*.csv --subject S1 --digit index "
               "--sample R5-L50 --skin normal --load 1N --towards=-x\n"
               "  tactile campaign report lab.db --by sample,skin --predict\n"
               "  tactile campaign variation lab.db --output variation")
    camp.set_defaults(help_parser=camp)
    cs = camp.add_subparsers(dest="campaign_command", metavar="SUBCOMMAND")

    add = cs.add_parser(
        "add", help="analyse recordings into the store with their conditions",
        description="Read and analyse recordings as tactile analyze does and add them, their "
                    "conditions and every stroke (with its signal features) to the store, in "
                    "one transaction: all files or none. A file whose content is already in "
                    "the store is skipped and named. The store is created if needed.",
        formatter_class=fmt,
        epilog="Examples:\n"
               "  tactile simulate --output rec1.csv --seed 1\n"
               "  tactile campaign add lab.db rec1.csv --subject S1 --digit index --sample R5-L50 "
               "--skin normal --load 1N --repeat 1 --day 2026-03-14 --towards=-x\n"
               "  tactile campaign add lab.db day2/*.csv --metadata day2-conditions.csv "
               "--towards=-x")
    add.add_argument("store", metavar="DB",
                     help="the campaign store, an SQLite file (created if it does not exist)")
    add.add_argument("files", nargs="+", metavar="FILE",
                     help="recordings: CSV files with time, Fx, Fy, Fz columns and their units in "
                          "the header, as tactile analyze reads them")
    _add_conditions(add)
    add.add_argument("--metadata", metavar="CSV",
                     help="a table with a 'file' column (paths as given or base names) and "
                          "condition columns (subject, digit, 'load [N]' ...)")
    add_analysis_options(add)
    add_reader_options(add)
    add.add_argument("--progress", action="store_true",
                     help="show the progress bar even when stderr is not a terminal")
    add_format(add)
    add.set_defaults(run=run_campaign_add)

    st = cs.add_parser(
        "set", help="change the conditions of recordings already in the store",
        description="Change conditions of stored recordings (found by the content of FILE, "
                    "else by its stored path or base name); the stroke features that depend "
                    "on the sample or speed are updated with them. A condition not given is "
                    "left as it is.", formatter_class=fmt,
        epilog="Examples:\n"
               "  tactile campaign set lab.db rec1.csv --sample R2-L20 --skin damp\n"
               "  tactile campaign set lab.db rec1.csv --hydration 97AU --repeat 2")
    st.add_argument("store", metavar="DB", help=store_help)
    st.add_argument("files", nargs="+", metavar="FILE",
                    help="recordings in the store: a file as added, or its stored path or base "
                         "name")
    _add_conditions(st, changing=True)
    add_format(st)
    st.set_defaults(run=run_campaign_set)

    ls = cs.add_parser(
        "list", help="the recordings of the store with their conditions",
        description="One row per recording of the store: its path, strokes, mean mu and "
                    "conditions (SI in JSON and CSV).", formatter_class=fmt,
        epilog="Examples:\n  tactile campaign list lab.db\n"
               "  tactile campaign list lab.db --format csv")
    ls.add_argument("store", metavar="DB", help=store_help)
    add_format(ls, choices=("table", "json", "csv"))
    ls.set_defaults(run=run_campaign_list)

    rp = cs.add_parser(
        "report", help="mu per group of factors, and the model beside it",
        description="Per group of the factors: recordings, strokes, mean mu over strokes, SD "
                    "over strokes and over recordings' means, CV and the stick-slip share "
                    "(Paper E Sec 3). Hydration groups are 10 AU bins.", formatter_class=fmt,
        epilog="Examples:\n  tactile campaign report lab.db --by sample,skin\n"
               "  tactile campaign report lab.db --by digit --population-sd --format json\n"
               "  tactile campaign report lab.db --by sample,skin --predict --output report")
    rp.add_argument("store", metavar="DB", help=store_help)
    rp.add_argument("--by", required=True, metavar="FACTOR[,FACTOR...]",
                    help="factors to group by (required): subject, digit, sample, skin, "
                         "hydration, orientation, load, repeat, day, direction")
    _add_select(rp)
    rp.add_argument("--population-sd", action="store_true",
                    help="population SDs (divide by n, Paper E Eq 3) instead of sample SDs")
    rp.add_argument("--predict", action="store_true",
                    help="add the shipped model's mu per sample and skin state and the "
                         "residual in measured SDs")
    rp.add_argument("--output", metavar="DIR",
                    help="folder to write groups.csv, report.json, report.html and plots into "
                         "(one set)")
    add_format(rp)
    rp.set_defaults(run=run_campaign_report)

    va = cs.add_parser(
        "variation", help="sources of variation, repeat trend and hydration (Paper E 3.1-3.7)",
        description="A variance decomposition of log mu over the recorded factors (random "
                    "effects), the repeat trend mu = mu_inf + A exp(-(k-1)/k0) (Paper E Fig "
                    "10) and the correlation of mu with the hydration reading.",
        formatter_class=fmt,
        epilog="Examples:\n  tactile campaign variation lab.db\n"
               "  tactile campaign variation lab.db --factors subject,digit,day --output var")
    va.add_argument("store", metavar="DB", help=store_help)
    va.add_argument("--factors", metavar="FACTOR[,FACTOR...]",
                    help="factors of the decomposition, e.g. subject,digit,day (default: every "
                         "recorded categorical factor with two or more levels)")
    _add_select(va)
    va.add_argument("--output", metavar="DIR",
                    help="folder to write variation.json and the plots into")
    add_format(va)
    va.set_defaults(run=run_campaign_variation)

    ex = cs.add_parser(
        "export", help="every stroke with its conditions, as Parquet or CSV",
        description="Every stroke of the store with its recording's conditions, in SI, as one "
                    "table: Parquet or CSV by the suffix of --output, written whole or not at "
                    "all.", formatter_class=fmt,
        epilog="Examples:\n  tactile campaign export lab.db --output strokes.parquet\n"
               "  tactile campaign export lab.db --output strokes.csv")
    ex.add_argument("store", metavar="DB", help=store_help)
    ex.add_argument("--output", required=True, metavar="FILE.parquet|FILE.csv",
                    help="the table to write (required): .parquet or .csv")
    add_format(ex)
    ex.set_defaults(run=run_campaign_export)
