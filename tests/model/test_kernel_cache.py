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


def _in_package_imports(module: str, path: Path) -> set[str]:
    """The fdc_cli modules and packages `path` (module `module`) imports."""
    import ast

    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                parts = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join(parts + ([node.module] if node.module else []))
            else:
                base = node.module or ""
            if base.startswith("fdc_cli"):
                found.add(base)
                found.update(f"{base}.{alias.name}" for alias in node.names)
        elif isinstance(node, ast.Import):
            found.update(a.name for a in node.names if a.name.startswith("fdc_cli"))
    return found


def test_the_cache_key_covers_everything_compiled_code_imports():
    """A kernel module importing a module outside kernel_sources() would let a stale cached
    kernel run after that module changed: every in-package import, transitively, of every
    module that compiles kernels must be among the digested sources."""
    package = Path(_jit.__file__).resolve().parents[1]
    modules = {}
    for path in package.rglob("*.py"):
        parts = path.relative_to(package.parent).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        modules[name] = path
    kernels = [m for m, p in modules.items() if "_jit import" in p.read_text()]
    assert "fdc_cli.simulation.kernel" in kernels and "fdc_cli.control.kernels" in kernels
    seen, todo = set(), list(kernels)
    while todo:
        name = todo.pop()
        if name in seen or name not in modules:
            continue
        seen.add(name)
        todo.extend(_in_package_imports(name, modules[name]))
    digested = set(_jit.kernel_sources())
    outside = sorted(m for m in seen if modules[m] not in digested)
    assert not outside, f"add their package to _jit.KERNEL_PACKAGES: {outside}"
    assert modules["fdc_cli.formats.documents"] not in digested  # formats do not recompile
