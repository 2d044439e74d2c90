"""Where compiled kernels are cached (fdc_cli/model/_jit.py)."""

from __future__ import annotations

import os
import time
from pathlib import Path

from fdc_cli.model import _jit


def test_cache_base_follows_the_environment(monkeypatch, tmp_path):
    monkeypatch.delenv("FDC_CACHE_DIR", raising=False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert _jit.cache_base() == tmp_path / "xdg" / "fdc"
    monkeypatch.setenv("FDC_CACHE_DIR", "relative/cache")
    assert _jit.cache_base() == Path.cwd() / "relative" / "cache"


def test_the_cache_is_keyed_on_the_sources_and_falls_back_when_unwritable(monkeypatch, tmp_path):
    monkeypatch.setenv("FDC_CACHE_DIR", str(tmp_path))
    directory = _jit.cache_directory()
    assert directory == tmp_path / "numba" / _jit.source_digest()
    assert (directory / _jit.USED).is_file()
    unwritable = tmp_path / "file"
    unwritable.write_text("not a directory")
    monkeypatch.setenv("FDC_CACHE_DIR", str(unwritable))
    fallback = _jit.cache_directory()
    assert fallback.name == _jit.source_digest() and fallback.is_dir()
    assert not str(fallback).startswith(str(unwritable))


def test_prune_keeps_recent_and_in_use_caches(tmp_path):
    week_old = time.time() - 8 * 86400.0
    for k in range(6):
        d = tmp_path / f"old{k}"
        d.mkdir()
        (d / _jit.USED).touch()
        os.utime(d / _jit.USED, (week_old + k, week_old + k))
    (tmp_path / "recent").mkdir()
    (tmp_path / "recent" / _jit.USED).touch()
    current = tmp_path / "current"
    current.mkdir()
    _jit._prune(tmp_path, current)
    left = sorted(d.name for d in tmp_path.iterdir())
    # the three most recently used others survive, and the current one
    assert left == ["current", "old4", "old5", "recent"]
