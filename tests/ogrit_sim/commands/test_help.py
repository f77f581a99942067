"""Every ``--help`` line of every command: positionals described, each flag's default shown once."""

from __future__ import annotations

import argparse

import pytest

from ogrit_sim.cli import build_parser, main


def _parsers(p: argparse.ArgumentParser, path=()):
    yield path, p
    for a in p._actions:
        if isinstance(a, argparse._SubParsersAction):
            for name, sp in a.choices.items():
                yield from _parsers(sp, path + (name,))


def _problems() -> list[str]:
    out = []
    for path, p in _parsers(build_parser()):
        where = " ".join(("ogrit-sim",) + path)
        for a in p._actions:
            if isinstance(a, (argparse._HelpAction, argparse._VersionAction)):
                continue
            if isinstance(a, argparse._SubParsersAction):
                out += [f"{where} {c.dest}: no help" for c in a._choices_actions if not c.help]
                continue
            name = a.option_strings[0] if a.option_strings else a.dest
            text = a.help or ""
            if not text:
                out.append(f"{where} {name}: no help")
            n = text.lower().count("default")
            if n > 1:
                out.append(f"{where} {name}: its default is shown {n} times: {text}")
            shown_value = (a.option_strings and not isinstance(a, (argparse._StoreTrueAction, argparse._StoreConstAction))
                           and not any(a.default is v for v in (None, False, argparse.SUPPRESS)) and a.default != [])
            if shown_value and n == 0:
                out.append(f"{where} {name}: its default {a.default!r} is not shown: {text}")
    return out


def test_every_help_line_describes_its_argument_and_shows_its_default_once():
    assert _problems() == []


def test_the_top_level_help_says_what_ogrit_sim_is(capsys):
    assert main(["--help"]) == 0
    out = capsys.readouterr().out
    assert "goal recognition under occlusion" in out and "``" not in out and "ogrit-sim demo" in out


@pytest.mark.parametrize("argv", [["demo", "--help"], ["experiment", "within", "--help"]])
def test_the_demo_and_within_name_the_five_models(capsys, argv):
    assert main(argv) == 0
    text = " ".join(capsys.readouterr().out.split())
    for model in ("ogrit", "ogrit_oracle", "grit", "lstm", "igp2"):
        assert model in text
