"""The stress page's numbers are rendered from the result files it names: a test fails when they disagree."""

from __future__ import annotations

import json

from scripts import load_script


def _tool():
    return load_script("tools/stress_docs.py")


def test_the_page_shows_what_the_result_files_hold():
    tool = _tool()
    page = tool.PAGE.read_text(encoding="utf-8")
    blocks = tool.BLOCK.findall(page)
    assert {name for _, name, _, _ in blocks} == {"bendplatz", "neuweiler"}
    for _, name, _, _ in blocks:
        doc = json.loads(tool.result_file(name).read_text(encoding="utf-8"))
        assert doc["scenario"] == name and {"command", "seed", "version", "commit"} <= set(doc["provenance"])
        assert tool.figure_file(name).exists()
    assert tool.render(page) == page, "docs/guide/stress.md is stale: run python tools/stress_docs.py"
