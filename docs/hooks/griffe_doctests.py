"""A griffe extension for the API pages: the docstrings' ``>>>`` examples shown as code.

The docstrings hold doctest examples (``tests/test_doctests.py`` runs them) outside any "Examples:"
section; Markdown would read their ``>>>`` as nested quotes and their brackets as links. This wraps every
run of ``>>>`` / ``...`` lines, with the output lines that follow up to a blank line, in a ``pycon`` fence.
"""

from __future__ import annotations

import re

from griffe import Extension

_PROMPT = re.compile(r"^(\s*)>>> ")


def fence_doctests(text: str) -> str:
    """``text`` with each doctest block in a fenced ``pycon`` code block (indentation kept)."""
    lines, out, i = text.splitlines(), [], 0
    while i < len(lines):
        m = _PROMPT.match(lines[i])
        if not m:
            out.append(lines[i])
            i += 1
            continue
        indent = m.group(1)
        block = []
        while i < len(lines) and lines[i].strip():
            block.append(lines[i][len(indent):] if lines[i].startswith(indent) else lines[i].lstrip())
            i += 1
        out += [f"{indent}```pycon"] + [f"{indent}{b}" for b in block] + [f"{indent}```"]
    return "\n".join(out)


class DoctestFences(Extension):
    """Fence the doctest examples of every docstring before it is parsed."""

    def on_instance(self, *, obj, **kwargs) -> None:
        if obj.docstring is not None and ">>> " in obj.docstring.value:
            obj.docstring.value = fence_doctests(obj.docstring.value)
