"""Where compiled kernels are cached (fdc_cli/model/_jit.py)."""

from __future__ import annotations

import os
import re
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
    monkeypatch.setattr(_jit.tempfile, "gettempdir", lambda: str(tmp_path / "tmp"))
    (tmp_path / "tmp").mkdir()
    fallback = _jit.cache_directory()
    assert fallback.name == _jit.source_digest() and fallback.is_dir()
    assert not str(fallback).startswith(str(unwritable))
    private = tmp_path / "tmp" / f"fdc-cache-{os.getuid()}"
    assert fallback.is_relative_to(private)
    assert private.stat().st_mode & 0o777 == 0o700


def test_a_shared_or_planted_fallback_folder_is_never_used(monkeypatch, tmp_path):
    """Another user could plant pickled code in a folder they can write to: such a folder,
    or a link, is refused and kernels are not cached on disk at all (issue 16, item 18)."""
    unwritable = tmp_path / "file"
    unwritable.write_text("not a directory")
    monkeypatch.setenv("FDC_CACHE_DIR", str(unwritable))
    monkeypatch.setattr(_jit.tempfile, "gettempdir", lambda: str(tmp_path))
    private = tmp_path / f"fdc-cache-{os.getuid()}"
    private.mkdir()
    private.chmod(0o777)  # open to everyone
    assert _jit.private_temp_directory() is None
    assert _jit.cache_directory() is None
    private.rmdir()
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir(mode=0o700)
    private.symlink_to(elsewhere)  # a link to a folder of the attacker's choosing
    assert _jit.private_temp_directory() is None
    private.unlink()
    assert _jit.private_temp_directory() == private  # created afresh, mode 0700
    if os.getuid() == 0:  # root can hand the folder to another user: then it is theirs
        os.chown(private, 65534, 65534)
        assert _jit.private_temp_directory() is None


def test_without_a_home_the_cache_is_the_private_folder(monkeypatch, tmp_path):
    monkeypatch.delenv("FDC_CACHE_DIR", raising=False)
    monkeypatch.delenv("XDG_CACHE_HOME", raising=False)
    monkeypatch.setattr(_jit.Path, "home", lambda: (_ for _ in ()).throw(RuntimeError()))
    monkeypatch.setattr(_jit.tempfile, "gettempdir", lambda: str(tmp_path))
    assert _jit.cache_base() == tmp_path / f"fdc-cache-{os.getuid()}"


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


def _compiles(text: str) -> bool:
    """The module compiles kernels: it imports one of _jit's decorators (not merely its
    settings, as simulation/compilation.py and the warm-up do)."""
    decorators = "inline_kernel|kernel|managed_kernel|parallel_kernel"
    names = r"(\([^)]*|[^\n(]*)"  # a parenthesised list, or the rest of the line
    return bool(re.search(rf"_jit import {names}\b({decorators})\b", text))


def test_a_module_compiles_when_it_imports_a_decorator():
    assert _compiles("from ..model._jit import inline_kernel, kernel\n")
    assert _compiles("from ..model._jit import (\n    address,\n    kernel,\n)\n")
    assert not _compiles("from ..model._jit import JIT_ENABLED, cache_base\n")
    assert not _compiles("from ..model._jit import (\n    JIT_ENABLED,\n)\nkernel = 1\n")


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
    kernels = [m for m, p in modules.items() if _compiles(p.read_text())]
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
