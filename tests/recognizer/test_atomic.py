"""The shared atomic-write helper: all or nothing, no temporary file left behind."""

from __future__ import annotations

import pytest

from recognizer.atomic import atomic_path, write_text


def test_write_text_creates_folders_and_replaces(tmp_path):
    out = tmp_path / "a" / "b" / "x.json"
    assert write_text(out, "one") == out
    write_text(out, "two")
    assert out.read_text(encoding="utf-8") == "two"
    assert [p.name for p in out.parent.iterdir()] == ["x.json"]


def test_error_keeps_old_file_and_removes_temporary(tmp_path):
    out = tmp_path / "x.txt"
    out.write_text("old", encoding="utf-8")
    with pytest.raises(RuntimeError, match="boom"):
        with atomic_path(out) as tmp:
            tmp.write_text("half", encoding="utf-8")
            raise RuntimeError("boom")
    assert out.read_text(encoding="utf-8") == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["x.txt"]


def test_temporary_is_hidden_beside_target_with_suffix(tmp_path):
    out = tmp_path / "net.net.xml"
    with atomic_path(out, suffix=".net.xml") as tmp:
        assert tmp.parent == tmp_path and tmp.name.startswith(".net.net.xml.") and tmp.name.endswith(".net.xml")
        assert not out.exists()
        tmp.write_text("<net/>", encoding="utf-8")
    assert out.read_text(encoding="utf-8") == "<net/>" and not tmp.exists()
