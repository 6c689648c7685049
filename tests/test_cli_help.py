"""Help that teaches: every option of every command says its unit (or that it is a plain number,
a file, a choice) and its default, every command ends its help with two or three examples that
parse, and docs/cli.md is the parser's own text (``tactile_friction.cli._docs``)."""

import argparse
import contextlib
import io
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

from tactile_friction.cli import build_parser, main
from tactile_friction.cli._docs import (
    JSON_KEYS,
    REGENERATE,
    commands,
    examples,
    expanded_help,
    is_leaf,
    markdown,
    options,
)
from tactile_friction.cli._docs import main as docs_main

DOCS = Path(__file__).resolve().parents[1] / "docs" / "cli.md"

#: Every command, ``()`` being ``tactile`` itself: (words, parser).
COMMANDS = [(words, parser) for words, _, parser in commands(build_parser())]
LEAVES = [(words, parser) for words, parser in COMMANDS if is_leaf(parser)]
#: Every documented argument of every leaf command: (words, action).
ARGUMENTS = [(words, action) for words, parser in LEAVES for action in options(parser)]

#: Metavars of options that take a quantity with a unit.
QUANTITY_METAVARS = {"LENGTH", "FORCE", "PRESSURE", "TIME", "FREQUENCY", "ANGLE", "SPEED",
                     "ENERGY", "QUANTITY", "SIZE", "AU", "READING", "MODULUS", "THICKNESS",
                     "VELOCITY", "VISCOSITY", "STRESS", "AREA", "TENSION", "STIFFNESS"}
#: Metavars of options that take a plain number.
NUMBER_METAVARS = {"NUMBER", "FRACTION", "MU", "N", "COUNT", "SEED", "SAMPLES", "PORT"}


def _name(words) -> str:
    return " ".join(("tactile", *words))


def _arg_id(item) -> str:
    words, action = item
    return f"{_name(words)} {action.option_strings[0] if action.option_strings else action.dest}"


def _meaningful_default(action) -> bool:
    """A default worth stating: not absent, off (False, 0, empty) or suppressed."""
    d = action.default
    if d is None or d is argparse.SUPPRESS or isinstance(d, bool):
        return False
    if isinstance(d, (int, float)) and d == 0:
        return False
    if isinstance(d, (str, list, tuple, dict, set)) and not d:
        return False
    return True


def _kind(action) -> str:
    """The first word of an option's metavar (``LENGTH[:STOP:COUNT]`` -> ``LENGTH``)."""
    mv = action.metavar if isinstance(action.metavar, str) else ""
    return re.split(r"[^A-Z_]", mv.upper(), maxsplit=1)[0]


def test_the_walk_covers_every_command():
    names = {_name(w) for w, _ in COMMANDS}
    assert {"tactile", "tactile analyze", "tactile skin modulus", "tactile campaign add",
            "tactile serve"} <= names
    assert len(LEAVES) >= 20 and len(ARGUMENTS) >= 200


# (a) the help of every argument of every leaf command


@pytest.mark.parametrize("item", ARGUMENTS, ids=_arg_id)
def test_every_argument_has_help(item):
    words, action = item
    text = expanded_help(action)
    assert text.strip(), f"{_arg_id(item)} has no help text"


@pytest.mark.parametrize("item", [i for i in ARGUMENTS if _meaningful_default(i[1])], ids=_arg_id)
def test_every_default_is_stated(item):
    words, action = item
    text = expanded_help(action)
    assert "default" in text, (f"{_arg_id(item)} has the default {action.default!r} but its help "
                               "does not say so: add '(default: %(default)s)'")
    assert str(action.default) in text, (f"{_arg_id(item)}: the help does not state the default "
                                         f"{action.default!r}; write '(default: %(default)s)'")


@pytest.mark.parametrize("item", [i for i in ARGUMENTS if _kind(i[1]) in QUANTITY_METAVARS],
                         ids=_arg_id)
def test_every_quantity_states_its_unit(item):
    words, action = item
    text = expanded_help(action)
    assert re.search(r"\[[^\]\s]+\]|\d\s?(?:[a-zA-Z\u00b5\u00b0%/][a-zA-Z0-9^*/]*)", text), (
        f"{_arg_id(item)} takes a quantity but its help gives no unit: write '[m]' or an "
        "example with its unit, 'e.g. 5um'")


@pytest.mark.parametrize("item", [i for i in ARGUMENTS if _kind(i[1]) in NUMBER_METAVARS
                                  or (i[1].type in (int, float) and not i[1].choices)],
                         ids=_arg_id)
def test_every_plain_number_says_so(item):
    words, action = item
    text = expanded_help(action)
    assert "number" in text, (f"{_arg_id(item)} takes a plain number: say so ('a plain number', "
                              "'a whole number')")


# (a) the examples of every leaf command


@pytest.mark.parametrize("words, parser", LEAVES, ids=[_name(w) for w, _ in LEAVES])
def test_every_command_ends_with_examples_that_parse(words, parser):
    assert parser.epilog and parser.epilog.startswith(("Examples:\n", "Example:\n")), (
        f"{_name(words)} has no epilog 'Examples:\\n  tactile ...'")
    assert issubclass(parser.formatter_class, argparse.RawDescriptionHelpFormatter), (
        f"{_name(words)}: give formatter_class=argparse.RawDescriptionHelpFormatter so the "
        "example lines are kept")
    lines = examples(parser)
    assert 2 <= len(lines) <= 3, f"{_name(words)} has {len(lines)} examples: give 2 or 3"
    assert any(line.startswith(_name(words) + " ") or line == _name(words) for line in lines), (
        f"no example of {_name(words)} runs {_name(words)} itself")
    for line in lines:
        argv = shlex.split(line)
        assert argv[0] == "tactile"
        err = io.StringIO()
        try:
            with contextlib.redirect_stderr(err):
                build_parser().parse_args(argv[1:])
        except SystemExit as exc:
            pytest.fail(f"{_name(words)}: the example {line!r} does not parse (exit {exc.code}): "
                        f"{err.getvalue().strip()}")


# (b) docs/cli.md is generated


def test_docs_cli_md_is_the_parser_text():
    want = markdown()
    assert DOCS.is_file(), f"docs/cli.md is missing: generate it with {REGENERATE}"
    assert DOCS.read_text(encoding="utf-8") == want, (
        f"docs/cli.md differs from the parser: regenerate it with {REGENERATE}")


def test_docs_cover_every_command_and_option():
    text = markdown()
    assert text == markdown()                             # deterministic
    for words, parser in COMMANDS:
        assert f"`{_name(words)}`" in text
        for line in examples(parser):
            assert f"\n{line}\n" in text
        for action in options(parser):
            if action.option_strings:
                assert f"`{action.option_strings[0]}" in text


def test_json_keys_name_commands_that_exist():
    names = {" ".join(w) for w, _ in LEAVES}
    assert set(JSON_KEYS) <= names, set(JSON_KEYS) - names


def test_docs_main_writes_the_page(tmp_path, capsys):
    out = tmp_path / "cli.md"
    assert docs_main(["--output", str(out)]) == 0
    assert out.read_text(encoding="utf-8") == markdown()
    assert [p.name for p in tmp_path.iterdir()] == ["cli.md"]       # no temporary left
    assert docs_main([]) == 0
    assert capsys.readouterr().out == markdown()
    assert docs_main(["--output", str(tmp_path / "missing" / "cli.md")]) == 2


def test_importing_docs_is_light():
    code = ("import sys, tactile_friction.cli._docs; "
            "print(','.join(m for m in ('scipy', 'pint', 'pandas', 'dask', 'matplotlib') "
            "if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "", f"importing _docs imported {out.stdout.strip()}"


# (c) tactile X --help for every command


@pytest.mark.parametrize("words, parser", COMMANDS, ids=[_name(w) for w, _ in COMMANDS])
def test_help_of_every_command_exits_0(words, parser):
    buf = io.StringIO()
    try:
        with contextlib.redirect_stdout(buf):
            status = main([*words, "--help"])
    except SystemExit as exc:                               # main returns it; be safe
        status = exc.code
    assert status == 0, f"{_name(words)} --help exited {status}"
    text = buf.getvalue()
    assert text.startswith("usage: tactile")
    for line in examples(parser):                           # kept whole, not rewrapped
        assert f"  {line}\n" in text, f"{_name(words)} --help does not show {line!r} as is"
