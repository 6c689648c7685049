"""The command-line reference, ``docs/cli.md``, generated from the parser so that it cannot drift.

Every command and subcommand of :func:`tactile_friction.cli.build_parser` gets a section: its
description, a synopsis, its options with their help (defaults filled in) and the examples of
its epilog as a code block. The text is built here, not by argparse's formatter, so it does
not depend on the terminal's width or on the Python version. Regenerate the page with::

    python -m tactile_friction.cli._docs --output docs/cli.md

(or ``python -m tactile_friction.cli._docs > docs/cli.md``); ``tests/test_cli_help.py``
fails when the page and the parser differ.
"""

from __future__ import annotations

import argparse
import re
import sys
from collections.abc import Iterator, Sequence

__all__ = ["JSON_KEYS", "REGENERATE", "commands", "examples", "expanded_help", "is_leaf", "main",
           "markdown", "options"]

#: The command that regenerates ``docs/cli.md``.
REGENERATE = "python -m tactile_friction.cli._docs --output docs/cli.md"

_INTRO = f"""\
# Command line

<!-- Generated from the parser by `{REGENERATE}`; do not edit by hand. -->

`tactile --help` lists the commands and `tactile COMMAND --help` explains one, with every
option's unit and default and two or three examples; this page is the same text, generated
from the parser. `python -m tactile_friction` is the same command as `tactile`.

## Conventions

- **Quantities** are one number followed by its unit: `5um`, `5 um`, `0.005mm`, `20mN/m`,
  `1N`, `47kPa`, `97AU`, `30deg`. A decimal comma, two decimal points, an expression or
  anything left over is refused with the option, the text and an example of the accepted
  form. Options without a dimension take a plain number (`--loss-fraction 0.55`). A negative
  value is written with `=`: `--tip-radius=-5um` (and refused: a radius is positive).
- **Lists** separate values with commas, every element with its unit: `0.2N,0.5N,1N`
  (`5,5um` is refused, never read as 55 um).
- **Ranges** are `START:STOP:COUNT`, linearly spaced, or `START:STOP:COUNT:log`,
  logarithmically spaced, in every command; COUNT is a positive whole number, at most 10^8.
  In `predict`, `skin modulus`, `skin contact` and `probe` several list or range options
  broadcast element by element (each of the same length or of length 1); `sweep` forms the
  grid of all combinations.
- **Skin states** (`--skin`): `cleaned`, `normal` (42 AU), `damp` (97 AU), `hydrated`
  (110 AU); `--hydration 70AU` gives a Corneometer reading directly. **Moduli** (`--modulus`,
  `--layer`, `--substrate`) are reduced moduli, `E* = E/(1 - nu^2)`; an option taking Young's
  modulus says `young` in its name. **Loads** are `--load` (`--normal-load` is an alias).
- **Output**: `--format json` writes standard JSON in SI to stdout (a missing or non-finite
  value is `null`, with the reason in `warnings`) that carries `version` and `command`; the
  keys are the Python field names (`friction_coefficient`, `contact_radius`, `normal_load`,
  `valid`, `warnings` ...). Every JSON, netCDF, CSV header and TOML output records the package
  version and the command that made it.
- **Files**: an input is never replaced; output that tactile wrote before is replaced whole,
  anything else only with `--overwrite`. Outputs are written beside the target under a
  temporary name and moved into place, a folder of outputs as one set.
- **Errors** are one line on stderr, e.g. `tactile: error: --tip-radius = '5' has no unit:
  give a quantity such as '5 um' (expected a length in units convertible to m)`, never a
  traceback. **Exit status**: 0 the job ran (`validate`: every reproduction check agrees); 1
  the job ran and found that what it checks for does not hold; 2 bad input (an argument, an
  input file, an output path that cannot be used as given); 3 the environment failed
  (permission denied, disk full, out of memory, a port that cannot be bound); 130 after
  Ctrl-C; 141 on a closed pipe; 70 for an unexpected error (a bug), printed as one line.
"""

#: The keys of each command's ``--format json`` output. The parser does not know them, so
#: they are kept here, by hand; tests/test_cli_help.py checks that every command named exists.
JSON_KEYS = {
    "predict": "`friction_coefficient`, `adhesion_friction_coefficient`, "
               "`deformation_friction_coefficient`, `friction_force`, `apparent_contact_area`, "
               "`ridge_contact_area`, `real_contact_area`, `contact_ratio`, "
               "`relative_indentation`, `asperity_contact_radius`, `asperity_indentation`, "
               "`asperity_modulus`, `asperities_in_contact`, `adhesion_force`, `apparent_load`, "
               "`shear_strength`, `valid`, `warnings`, `inputs` (and `friction_coefficient_band` "
               "with `--samples`). With `--topography` or `--sandpaper` the same keys without "
               "`asperity_*`, with `mean_contact_radius`, `summits_in_contact`, "
               "`summits_in_contact_scan`, `summit_density`, `summit_scale`, `separation` and "
               "`summits` (`count`, `density`, `detection_scale`, `curvature_scale`, "
               "`height_mean`, `height_std`, `height_max`, `radius_median`, "
               "`radius_geometric_mean`, `in_contact`).",
    "skin modulus": "`length_scale`, `effective_modulus`, `local_exponent` (and "
                    "`effective_modulus_min`, `effective_modulus_max` with `--band`), `inputs`.",
    "skin contact": "`contact_radius`, `indentation`, `normal_load`, `effective_modulus` "
                    "(3RF/(4a^3)), `method`, `valid`, `warnings`, `inputs`.",
    "probe": "`normal_load` (`loads` is a deprecated alias), `apparent_contact_area`, "
             "`real_contact_area`, `friction_force`, `friction_coefficient`, `exponent_n`, "
             "`coefficient_k`, the power-law constants, `valid`, `warnings`, `inputs`.",
    "presets": "`textures`, `fingers`, `skin_conditions` (with `hydration`, `loss_fraction`, "
               "`micro_modulus_factor`), `countersurfaces`, `skin_presets`.",
    "validate": "`checks` (each `id`, `section` reproduction / prediction / context, "
                "`description`, `published`, `computed`, `unit`, `agrees`, `note`, `group`; "
                "predictions also `held_out`, `calibration`, `measured`, `relative_error`, "
                "`error_in_sd` or `in_range`), `held_out_error`, `sections`, `summary`, `agrees`, "
                "`report`, `validation_json`.",
    "analyze": "`files` (each `path`, `strokes` [`index`, `direction`, `start_time`, "
               "`end_time`, `steady_start`, `steady_end`, `friction_coefficient`, "
               "`normal_load`, `normal_load_sd`, `peak_friction_coefficient`, "
               "`stick_slip_events`, ...], `friction_coefficient`, `friction_coefficient_sd`, "
               "`warnings`), `repeats`, `options`.",
    "finger-profile": "`inkpad`, `replica`, `finger`, `standard_error`, `output`.",
    "indentation": "`oliver_pharr_modulus`, `hertz_modulus`, `length_scale`, "
                   "`model_effective_modulus`, `model_band`, `inputs`, ...",
    "simulate": "`output`, `truth`, `samples`, `strokes`, `sample_rate`, `duration`.",
    "fit": "`laws` (each `name`, `parameters` {value, standard_error, unit}, `rmse`, "
           "`loo_mean_abs_relative_error`, ...), `best`, `data`, `options`, `output`.",
    "sweep": "`output`, `points`, `valid_points`, `dimensions`, `written`, `calibration`, "
             "`workers` (`count` and `on`: where the blocks ran).",
    "design": "`designs` (each `tip_radius`, `spacing`, `asperity_height`, `saddle_height`, "
              "`friction_coefficient`, `probability_in_target`, `band`, `by_skin`, ...).",
    "variability": "`friction_coefficient_median`, `friction_coefficient_p05`, "
                   "`friction_coefficient_p95`, `sensitivity`.",
    "stresses": "`max_pressure`, `contact_radius`, `max_von_mises_stress`, "
                "`max_von_mises_depth`, `max_von_mises_x`, `max_von_mises_y`, `max_shear_stress` "
                "(`_depth`, `_x`, `_y`), `max_principal_stress` (`_depth`, `_x`, `_y`), "
                "`max_surface_tensile_stress`, `trailing_edge_von_mises_shear_stress`, "
                "`profile` (with `--depth`: `x`, `y`, `depth`, `von_mises_stress`, "
                "`max_shear_stress`, `principal_stresses`), `plot`, `inputs`.",
    "topography": "`surface`, `statistics`, `power_spectrum` (`wavevector`, `psd`, "
                  "`hurst_exponent`), `prediction` (as `predict --topography`), `plot`.",
    "campaign add": "`store`, `added` (`path`, `recording`), `skipped` (`path`, `reason`), "
                    "`strokes`, `without_metadata`.",
    "campaign set": "`store`, `changed`, `conditions`, `warnings`.",
    "campaign list": "`store`, `recordings` (conditions in SI).",
    "campaign report": "`store`, `by`, `select`, `sd`, `hydration_bin`, `groups` (the factors "
                       "and `recordings`, `strokes`, `mean`, `sd`, `sd_of_recording_means`, "
                       "`cv`, `stick_slip_share`), `predictions` with `--predict`.",
    "campaign variation": "`store`, `select`, `variance_components`, `repeat_trend`, "
                          "`hydration_correlation`.",
    "campaign export": "`store`, `output`, `strokes`.",
    "serve": "the API under `/api/` answers the JSON of `presets`, `predict`, `sweep`, "
             "`skin modulus`, `variability`, `analyze` and `topography` (see "
             "[web explorer](serve.md)).",
}


def _subcommands(parser: argparse.ArgumentParser) -> list[tuple[str, str, argparse.ArgumentParser]]:
    """(name, one-line help, parser) of each subcommand of ``parser``, in the order added."""
    out = []
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            helps = {a.dest: a.help or "" for a in action._choices_actions}
            seen = set()
            for name, sub in action.choices.items():
                if id(sub) not in seen:             # an alias names the same parser
                    seen.add(id(sub))
                    out.append((name, helps.get(name, ""), sub))
    return out


def commands(parser: argparse.ArgumentParser | None = None,
             path: tuple[str, ...] = ()) -> Iterator[tuple[tuple[str, ...], str,
                                                            argparse.ArgumentParser]]:
    """Every command of the ``tactile`` parser, depth first: (path, one-line help, parser),
    ``()`` being ``tactile`` itself and ``("skin", "modulus")`` a sub-subcommand.

    Parameters
    ----------
    parser : argparse.ArgumentParser, optional
        The parser (default: :func:`tactile_friction.cli.build_parser`).
    path : tuple of str
        The words of ``parser``'s command (for the recursion).
    """
    if parser is None:
        from . import build_parser

        parser = build_parser()
    if not path:
        yield (), "", parser
    for name, text, sub in _subcommands(parser):
        yield (*path, name), text, sub
        yield from commands(sub, (*path, name))


def is_leaf(parser: argparse.ArgumentParser) -> bool:
    """Whether ``parser`` runs a command (it has no subcommands of its own).

    Parameters
    ----------
    parser : argparse.ArgumentParser
        A command's parser.
    """
    return not _subcommands(parser)


def options(parser: argparse.ArgumentParser) -> list[argparse.Action]:
    """The arguments of a command the reference documents: all but ``-h/--help`` and the
    subcommand group.

    Parameters
    ----------
    parser : argparse.ArgumentParser
        A command's parser.
    """
    return [a for a in parser._actions
            if not isinstance(a, argparse._HelpAction | argparse._SubParsersAction)]


def expanded_help(action: argparse.Action, prog: str = "tactile") -> str:
    """An argument's help with ``%(default)s``, ``%(choices)s`` ... filled in, as argparse
    prints it (an empty string for an argument without help).

    Parameters
    ----------
    action : argparse.Action
        The argument.
    prog : str
        The command, for ``%(prog)s``.
    """
    if not action.help or action.help is argparse.SUPPRESS:
        return ""
    params = {k: v for k, v in vars(action).items() if v is not argparse.SUPPRESS}
    params["prog"] = prog
    for k, v in list(params.items()):
        if hasattr(v, "__name__"):
            params[k] = v.__name__
    if params.get("choices") is not None:
        params["choices"] = ", ".join(str(c) for c in params["choices"])
    return action.help % params


def examples(parser: argparse.ArgumentParser) -> list[str]:
    """The example command lines of a command's epilog (its lines that start with
    ``tactile``, after ``Examples:``).

    Parameters
    ----------
    parser : argparse.ArgumentParser
        A command's parser.
    """
    return [line.strip() for line in (parser.epilog or "").splitlines()
            if line.strip().startswith("tactile ")]


def _epilog_text(parser: argparse.ArgumentParser) -> str:
    """The epilog without its examples and their heading (usually empty)."""
    lines = [line for line in (parser.epilog or "").splitlines()
             if not line.strip().startswith("tactile ")
             and line.strip() not in ("Examples:", "Example:")]
    return _paragraphs("\n".join(lines))


#: What Markdown could read as markup in help texts: backslashes, backticks, asterisks, an
#: HTML tag's "<", an underscore at the edge of a word (one inside a word, mu_real, is text)
#: and the "](" of a link.
_SPECIAL = re.compile(r"[\\`*<]|(?<![A-Za-z0-9])_|_(?![A-Za-z0-9])|\](?=\()")


def _escape(text: str) -> str:
    """Text with the characters Markdown would read as markup escaped."""
    return _SPECIAL.sub(lambda m: "\\" + m.group(0), text)


def _paragraphs(text: str | None) -> str:
    """Prose as Markdown paragraphs: lines joined, blank lines kept, markup escaped."""
    if not text:
        return ""
    paras = [" ".join(p.split()) for p in re.split(r"\n\s*\n", text.strip())]
    return "\n\n".join(_escape(p) for p in paras if p)


def _metavar(action: argparse.Action) -> str:
    """What an argument takes, as argparse shows it (``FORCE``, ``{table,json}``, ``FILE
    [FILE ...]``); empty for a flag without a value."""
    if action.nargs == 0:
        return ""
    if action.metavar is not None:
        mv = action.metavar if isinstance(action.metavar, str) else " ".join(action.metavar)
    elif action.choices is not None:
        mv = "{" + ",".join(str(c) for c in action.choices) + "}"
    else:
        mv = action.dest if not action.option_strings else action.dest.upper()
    if action.nargs == "+":
        return f"{mv} [{mv} ...]"
    if action.nargs == "*":
        return f"[{mv} ...]"
    if action.nargs == "?":
        return f"[{mv}]"
    if isinstance(action.nargs, int) and action.nargs > 1:
        return " ".join([mv] * action.nargs)
    return mv


def _synopsis(words: tuple[str, ...], parser: argparse.ArgumentParser) -> str:
    """``tactile WORDS [options] POSITIONAL ...`` with the required options written out."""
    parts = ["tactile", *words]
    opts = options(parser)
    required = [a for a in opts if a.option_strings and a.required]
    if any(a.option_strings and not a.required for a in opts) or not words:
        parts.append("[options]")
    for a in required:
        parts.append(" ".join(x for x in (a.option_strings[0], _metavar(a)) if x))
    for a in opts:
        if not a.option_strings:
            parts.append(_metavar(a))
    if not is_leaf(parser):
        parts.append("COMMAND" if not words else "SUBCOMMAND")
    return " ".join(parts)


def _option_line(action: argparse.Action, prog: str) -> str:
    """One list item: the flag and what it takes, its aliases, its help."""
    mv = _metavar(action)
    if action.option_strings:
        first, *aliases = action.option_strings
        head = f"`{first} {mv}`" if mv else f"`{first}`"
        if aliases:
            head += " (also " + ", ".join(f"`{a}`" for a in aliases) + ")"
    else:
        head = f"`{mv}`"
    text = " ".join(expanded_help(action, prog).split())
    if action.option_strings and action.required and "required" not in text:
        text += " (required)"
    return f"- {head}: {_escape(text)}" if text else f"- {head}"


def _anchor(words: tuple[str, ...]) -> str:
    return "#" + "-".join(("tactile", *words)).lower()


def _section(words: tuple[str, ...], short: str, parser: argparse.ArgumentParser) -> str:
    title = " ".join(("tactile", *words))
    level = "#" * min(2 + max(len(words) - 1, 0), 6)
    out = [f"{level} `{title}`", ""]
    if short:
        out += [_paragraphs(short[:1].upper() + short[1:]) + ".", ""]
    if parser.description:
        out += [_paragraphs(parser.description), ""]
    out += ["```", _synopsis(words, parser), "```", ""]
    subs = _subcommands(parser)
    if subs and words:                  # tactile's own commands are listed at the top
        out += ["Subcommands:", ""]
        out += [f"- [`{' '.join(('tactile', *words, name))}`]({_anchor((*words, name))}): "
                f"{_escape(text)}" for name, text, _ in subs]
        out.append("")
    opts = options(parser)
    for heading, group in (("Arguments:", [a for a in opts if not a.option_strings]),
                           ("Options:", [a for a in opts if a.option_strings])):
        if group:
            out += [heading, "", *(_option_line(a, parser.prog) for a in group), ""]
    rest = _epilog_text(parser)
    if rest:
        out += [rest, ""]
    lines = examples(parser)
    if lines:
        out += ["Examples:", "", "```sh", *lines, "```", ""]
    key = " ".join(words)
    if key in JSON_KEYS:
        out += [f"JSON keys: {JSON_KEYS[key]}", ""]
    return "\n".join(out)


def markdown(parser: argparse.ArgumentParser | None = None) -> str:
    """The command-line reference (``docs/cli.md``) of ``parser``, as Markdown.

    Parameters
    ----------
    parser : argparse.ArgumentParser, optional
        The ``tactile`` parser (default: :func:`tactile_friction.cli.build_parser`).

    Returns
    -------
    str
        The page; the same parser always gives the same text (no terminal width, no date,
        no version).
    """
    if parser is None:
        from . import build_parser

        parser = build_parser()
    found = list(commands(parser))
    toc = ["## Commands", ""]
    for words, short, _ in found[1:]:
        indent = "  " * (len(words) - 1)
        toc.append(f"{indent}- [`{' '.join(('tactile', *words))}`]({_anchor(words)}): "
                   f"{_escape(short)}")
    sections = [_section(words, short, sub) for words, short, sub in found]
    text = "\n".join([_INTRO, "\n".join(toc), "", *sections])
    return text.rstrip("\n") + "\n"


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m tactile_friction.cli._docs [--output docs/cli.md]``: print the reference,
    or write it atomically to a file.

    Parameters
    ----------
    argv : sequence of str, optional
        The arguments (``sys.argv[1:]`` by default).
    """
    ap = argparse.ArgumentParser(prog="python -m tactile_friction.cli._docs",
                                 description="Generate docs/cli.md from the tactile parser.")
    ap.add_argument("--output", metavar="FILE.md",
                    help="write the page to this file, atomically (default: standard output)")
    args = ap.parse_args(argv)
    text = markdown()
    if args.output:
        from ..fileio import write_atomic

        try:
            write_atomic(args.output, text)
        except OSError as exc:
            print(f"{ap.prog}: error: {exc.filename or args.output}: {exc.strerror or exc}",
                  file=sys.stderr)
            return 2
        return 0
    sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
