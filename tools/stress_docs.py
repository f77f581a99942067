"""Render the stress tests' results into the docs from result files (numbers are generated, never typed).

    python tools/stress_docs.py runs/stress-bendplatz/stress.json runs/stress-neuweiler/stress.json

copies each ``stress.json`` to ``docs/data/stress_SCENARIO.json`` and draws its figure from it into
``docs/data/stress_SCENARIO.png`` (:func:`experiments.stress.figure.draw_stress_figure`), then rewrites every block of ``docs/guide/stress.md`` between
``<!-- stress-results SCENARIO -->`` and ``<!-- /stress-results -->`` from ``docs/data/stress_SCENARIO.json``
(:func:`experiments.stress.figure.results_markdown`). ``tests/experiments/stress/test_stress_docs.py``
fails when the page and the files disagree. With no argument, only the blocks are rewritten.
"""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PAGE = ROOT / "docs" / "guide" / "stress.md"
DATA = ROOT / "docs" / "data" / "stress"
BLOCK = re.compile(r"(<!-- stress-results (\w+) -->\n)(.*?)(<!-- /stress-results -->)", re.S)


def result_file(scenario: str) -> Path:
    """The checked-in ``stress.json`` of ``scenario``."""
    return DATA / scenario / "stress.json"


def figure_file(scenario: str) -> Path:
    """The docs' figure of ``scenario``."""
    return ROOT / "docs" / f"stress_{scenario}.png"


def render(page: str) -> str:
    """``page`` with every results block rendered from ``docs/data/stress/SCENARIO/stress.json``."""
    from experiments.stress.figure import results_markdown

    def block(m: re.Match) -> str:
        doc = json.loads(result_file(m.group(2)).read_text(encoding="utf-8"))
        return f"{m.group(1)}{results_markdown(doc)}\n{m.group(4)}"

    return BLOCK.sub(block, page)


def main(argv: list[str]) -> int:
    from experiments.stress.figure import draw_stress_figure

    render_docs = _render_docs()
    for arg in argv:
        src = Path(arg)
        render_docs.refresh_from("stress", src.parent)
        doc = json.loads(src.read_text(encoding="utf-8"))
        draw_stress_figure(doc).savefig(figure_file(doc["scenario"]), dpi=80)
    PAGE.write_text(render(PAGE.read_text(encoding="utf-8")), encoding="utf-8")
    return render_docs.main([])  # the results page shows them too


def _render_docs():
    import importlib.util

    spec = importlib.util.spec_from_file_location("render_docs", ROOT / "tools" / "render_docs.py")
    mod = importlib.util.module_from_spec(spec)
    sys.modules["render_docs"] = mod
    spec.loader.exec_module(mod)
    return mod


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    raise SystemExit(main(sys.argv[1:]))
