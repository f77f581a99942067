"""The closed-loop docs page shows the numbers of its result file (generated, never typed)."""

import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]
PAGE = ROOT / "docs" / "guide" / "closed-loop.md"
RESULTS = ROOT / "docs" / "results" / "closed_loop.json"


def test_the_results_block_is_the_result_file_rendered():
    from experiments.closed_loop.report import BLOCK_END, BLOCK_START, fill_docs, markdown

    if not RESULTS.is_file():
        pytest.skip("no docs/results/closed_loop.json")
    text = PAGE.read_text(encoding="utf-8")
    assert BLOCK_START in text and BLOCK_END in text
    doc = json.loads(RESULTS.read_text(encoding="utf-8"))
    assert fill_docs(text, markdown(doc)) == text, "run: python -m experiments.closed_loop.report " \
        "OUT/closed_loop.json --summary docs/results/closed_loop.json --docs docs/guide/closed-loop.md"
    assert doc["format"] == "ogrit-sim/closed_loop/2" and doc["provenance"]["command"].startswith("ogrit-sim")


def test_fill_docs_replaces_only_the_block():
    from experiments.closed_loop.report import fill_docs

    page = "# x\n\n<!-- results: f.json -->\nold\n<!-- /results -->\ntail\n"
    assert fill_docs(page, "new\n") == "# x\n\n<!-- results: f.json -->\nnew\n<!-- /results -->\ntail\n"
