"""``--json`` means one thing in every command: the JSON document on stdout and nothing
else; ``--json-out PATH`` writes it atomically; the old ``--json PATH`` still writes the
file, with a deprecation warning on stderr."""

from __future__ import annotations

import argparse
import json
import math

import pytest

from ogrit_sim.cli import main
from ogrit_sim.commands.args import Parser, add_json_options, emit_json

HECK = ["goals", "heckstrasse", "--x", "86.2", "--y", "-56.4", "--heading-deg", str(math.degrees(2.5))]


def _parser() -> argparse.ArgumentParser:
    p = Parser(prog="tool")
    p.add_argument("thing")
    add_json_options(p, "the thing")
    return p


def test_the_three_forms(tmp_path, capsys):
    p = _parser()
    a = p.parse_args(["x", "--json"])
    assert (a.json, a.json_out, a.thing) == (True, None, "x")
    a = p.parse_args(["x", "--json-out", str(tmp_path / "a.json")])
    assert (a.json, a.json_out) == (False, tmp_path / "a.json")
    assert capsys.readouterr().err == ""
    a = p.parse_args(["x", "--json", str(tmp_path / "old.json")])  # deprecated
    assert (a.json, a.json_out) == (False, tmp_path / "old.json")
    err = capsys.readouterr().err
    assert err.startswith("tool: warning: '--json PATH' is deprecated") and f"--json-out {tmp_path}" in err
    emit_json(a, {"k": [1, 2]})
    assert json.loads((tmp_path / "old.json").read_text()) == {"k": [1, 2]} and capsys.readouterr().out == ""
    assert "[--json]" in p.format_usage()


def test_goals_json_stdout_and_file_agree(tmp_path, capsys):
    assert main(HECK + ["--json"]) == 0
    rows = json.loads(capsys.readouterr().out)  # stdout is the JSON alone
    out = tmp_path / "sub" / "goals.json"
    assert main(HECK + ["--json-out", str(out)]) == 0
    table = capsys.readouterr().out
    assert "straight-on" in table and not table.lstrip().startswith("[")  # the table, not JSON
    assert json.loads(out.read_text()) == rows and {r["type"] for r in rows} >= {"straight-on", "exit-right"}
    assert [p.name for p in out.parent.iterdir()] == ["goals.json"]  # no temporary file left


@pytest.mark.sumo
def test_replay_json_on_stdout(tmp_path, capsys):
    rec = tmp_path / "rec"
    assert main(["simulate", "heckstrasse", "--duration", "4", "--seed", "1", "--out", str(rec), "--quiet"]) == 0
    capsys.readouterr()
    assert main(["replay", "heckstrasse", str(rec), "--duration", "2", "--drop-vru", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["steps"] == 50 and doc["vru"] == "drop"
    out = tmp_path / "r.json"
    assert main(["replay", "heckstrasse", str(rec), "--duration", "2", "--drop-vru", "--json-out", str(out)]) == 0
    report = capsys.readouterr().out
    assert report.strip() and not report.lstrip().startswith("{")  # the human report, the JSON in the file
    untimed = lambda d: {k: v for k, v in d.items() if "seconds" not in k and not k.startswith("us_")}  # noqa: E731
    assert untimed(json.loads(out.read_text())) == untimed(doc)
