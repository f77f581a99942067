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
import shutil
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PAGE = ROOT / "docs" / "guide" / "stress.md"
DATA = ROOT / "docs" / "data"
BLOCK = re.compile(r"(<!-- stress-results (\w+) -->\n)(.*?)(<!-- /stress-results -->)", re.S)


def render(page: str) -> str:
    """``page`` with every results block rendered from ``docs/data/stress_SCENARIO.json``."""
    from experiments.stress.figure import results_markdown

    def block(m: re.Match) -> str:
        doc = json.loads((DATA / f"stress_{m.group(2)}.json").read_text(encoding="utf-8"))
        return f"{m.group(1)}{results_markdown(doc)}\n{m.group(4)}"

    return BLOCK.sub(block, page)


def main(argv: list[str]) -> int:
    from experiments.stress.figure import draw_stress_figure

    DATA.mkdir(parents=True, exist_ok=True)
    for arg in argv:
        src = Path(arg)
        doc = json.loads(src.read_text(encoding="utf-8"))
        name = doc["scenario"]
        shutil.copyfile(src, DATA / f"stress_{name}.json")
        draw_stress_figure(doc).savefig(DATA / f"stress_{name}.png", dpi=80)
    PAGE.write_text(render(PAGE.read_text(encoding="utf-8")), encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    raise SystemExit(main(sys.argv[1:]))
