"""The stress page's numbers are rendered from the result files it names: a test fails when they disagree."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]


def _tool():
    spec = importlib.util.spec_from_file_location("stress_docs", ROOT / "tools" / "stress_docs.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_the_page_shows_what_the_result_files_hold():
    tool = _tool()
    page = tool.PAGE.read_text(encoding="utf-8")
    blocks = tool.BLOCK.findall(page)
    assert {name for _, name, _, _ in blocks} == {"bendplatz", "neuweiler"}
    for _, name, _, _ in blocks:
        doc = json.loads(tool.result_file(name).read_text(encoding="utf-8"))
        assert doc["scenario"] == name and set(doc["provenance"]) == {"command", "seed", "version", "commit"}
        assert tool.figure_file(name).exists()
    assert tool.render(page) == page, "docs/guide/stress.md is stale: run python tools/stress_docs.py"
