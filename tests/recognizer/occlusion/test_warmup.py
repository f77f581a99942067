"""The kernels' warm-up says when it compiles (once per machine) and is silent when it loads them."""

from __future__ import annotations

import pytest

from recognizer.occlusion import kernels_cached, warm_kernels
from recognizer.occlusion import warmup
from recognizer.occlusion.kernels import occlusion_jit


@pytest.mark.skipif(not occlusion_jit.AVAILABLE, reason="numba is not installed (the numpy reference runs)")
def test_a_cache_load_is_silent_and_a_compile_is_announced(monkeypatch):
    said = []
    warm_kernels(announce=said.append)  # compiles here at most once; cached afterwards
    assert kernels_cached() is True
    said.clear()
    warm_kernels(announce=said.append)
    assert said == []  # a load says nothing
    monkeypatch.setattr(warmup, "kernels_cached", lambda: False)  # as on a machine without the cache
    warm_kernels(announce=said.append)
    assert said[0] == warmup.COMPILE_MESSAGE and said[1].startswith("compiled the occlusion kernels in")
    said.clear()
    warm_kernels(announce=None)  # --quiet
    assert said == []


def test_without_numba_nothing_compiles(monkeypatch):
    monkeypatch.setattr(occlusion_jit, "AVAILABLE", False)
    assert kernels_cached() is None
