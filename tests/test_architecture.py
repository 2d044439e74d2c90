"""The shape of the package, read from its source with `ast` (nothing of fdc is imported).

- imports point one way: every import in fdc_cli (at module level or inside a function) goes to
  the same layer or a lower one, and no modules import each other in a circle;
- no module is over MAX_LINES lines;
- no function has over MAX_STATEMENTS statements (ast.stmt nodes in its body, nested blocks
  and nested functions included).

Violations that are known and being removed are listed one by one in KNOWN_PENDING, with the
rule they break; a new violation fails, and so does an entry that no longer applies (delete it).
"""

from __future__ import annotations

import ast
from dataclasses import dataclass
from pathlib import Path

PACKAGE = Path(__file__).resolve().parent.parent / "fdc_cli"
MAX_LINES = 500
MAX_STATEMENTS = 60

#: the layers, lowest first; a module may import from its own layer and the layers before it.
#: A module is placed by its longest listed prefix (a module not placed fails the test).
LAYERS: tuple[tuple[str, tuple[str, ...]], ...] = (
    ("base", ("fdc_cli.errors", "fdc_cli.units", "fdc_cli.fields", "fdc_cli.layout",
              "fdc_cli.version", "fdc_cli.seeds")),
    ("model", ("fdc_cli.model",)),
    ("analysis", ("fdc_cli.analysis",)),
    ("navigation", ("fdc_cli.navigation",)),
    ("autopilot", ("fdc_cli.autopilot",)),
    ("pilot inputs", ("fdc_cli.simulation.pilot_inputs",)),
    ("control", ("fdc_cli.control",)),
    ("simulation", ("fdc_cli.simulation",)),
    ("formats", ("fdc_cli.formats",)),
    ("stepping", ("fdc_cli.stepping",)),
    ("batch, postprocessing", ("fdc_cli.batch", "fdc_cli.postprocessing")),
    ("service", ("fdc_cli.service",)),
    ("cli", ("fdc_cli.cli",)),
    ("facade", ("fdc_cli", "fdc_cli.__main__")),
)  # fmt: skip

UPWARD = "upward import"
CYCLE = "import cycle"
LINES = "module over 500 lines"
STATEMENTS = "function over 60 statements"

#: functions allowed over MAX_STATEMENTS because they are generated tables, not logic
#: (module path: qualified name). None today.
GENERATED_TABLES: frozenset[str] = frozenset()

#: known violations being removed by work in progress; delete an entry once it is fixed
KNOWN_PENDING: frozenset[tuple[str, str]] = frozenset()


@dataclass(frozen=True)
class Module:
    name: str  # dotted, e.g. fdc_cli.batch.runner (a package by its own name)
    path: Path
    tree: ast.Module
    root: Path  # the fdc_cli folder

    @property
    def is_package(self) -> bool:
        return self.path.name == "__init__.py"

    @property
    def relative(self) -> str:
        return self.path.relative_to(self.root).as_posix()


def read_modules(package: Path = PACKAGE) -> dict[str, Module]:
    modules = {}
    for path in sorted(package.rglob("*.py")):
        parts = path.relative_to(package.parent).with_suffix("").parts
        if parts[-1] == "__init__":
            parts = parts[:-1]
        name = ".".join(parts)
        tree = ast.parse(path.read_text(encoding="utf-8"), str(path))
        modules[name] = Module(name, path, tree, package)
    return modules


def imported_modules(module: Module, known: dict[str, Module]) -> set[str]:
    """The fdc_cli modules `module` imports anywhere in its source (`from pkg import sub`
    counts as importing the module pkg.sub; `from pkg import name` as importing pkg)."""
    found: set[str] = set()
    package = module.name if module.is_package else module.name.rpartition(".")[0]
    for node in ast.walk(module.tree):
        if isinstance(node, ast.Import):
            found.update(a.name for a in node.names if a.name.split(".")[0] == "fdc_cli")
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - (node.level - 1)]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            if target.split(".")[0] != "fdc_cli":
                continue
            for alias in node.names:
                sub = f"{target}.{alias.name}"
                found.add(sub if sub in known else target)
    found.discard(module.name)
    return found


def layer_of(name: str) -> int | None:
    """The index of the layer of a module in LAYERS (None when no prefix places it)."""
    best, rank = -1, None
    for index, (_, prefixes) in enumerate(LAYERS):
        for prefix in prefixes:
            fits = name == prefix or (name.startswith(prefix + ".") and prefix != "fdc_cli")
            if fits and len(prefix) > best:
                best, rank = len(prefix), index
    return rank


def import_graph(modules: dict[str, Module]) -> dict[str, set[str]]:
    return {name: imported_modules(m, modules) & modules.keys() for name, m in modules.items()}


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan), each sorted."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []

    def connect(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                connect(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for v in sorted(graph):
        if v not in index:
            connect(v)
    return found


def statement_counts(module: Module):
    """(qualified name, statements) of every function and method of a module."""

    def visit(node: ast.AST, prefix: str):
        for child in ast.iter_child_nodes(node):
            if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef)):
                count = sum(isinstance(n, ast.stmt) for n in ast.walk(child)) - 1
                yield prefix + child.name, count
                yield from visit(child, f"{prefix}{child.name}.")
            elif isinstance(child, ast.ClassDef):
                yield from visit(child, f"{prefix}{child.name}.")
            else:
                yield from visit(child, prefix)

    yield from visit(module.tree, "")


def violations(modules: dict[str, Module]) -> set[tuple[str, str]]:
    """Every (rule, subject) the package breaks."""
    found: set[tuple[str, str]] = set()
    graph = import_graph(modules)
    for name, targets in graph.items():
        for target in targets:
            if layer_of(target) > layer_of(name):
                found.add((UPWARD, f"{name} -> {target}"))
    for component in cycles(graph):
        found.add((CYCLE, " <-> ".join(component)))
    for module in modules.values():
        if len(module.path.read_text(encoding="utf-8").splitlines()) > MAX_LINES:
            found.add((LINES, module.relative))
        for function, count in statement_counts(module):
            subject = f"{module.relative}: {function}"
            if count > MAX_STATEMENTS and subject not in GENERATED_TABLES:
                found.add((STATEMENTS, subject))
    return found


def _listing(entries) -> str:
    return "\n".join(f"  {rule}: {subject}" for rule, subject in sorted(entries))


def test_every_module_has_a_layer():
    unplaced = [name for name in read_modules() if layer_of(name) is None]
    assert not unplaced, f"modules in no layer of LAYERS (add them where they belong): {unplaced}"


def test_no_new_violations():
    new = violations(read_modules()) - KNOWN_PENDING
    assert not new, (
        "imports must point down the layers (" + " -> ".join(n for n, _ in LAYERS) + f"), "
        f"modules stay under {MAX_LINES} lines, functions under {MAX_STATEMENTS} statements:\n"
        + _listing(new)
    )


def test_known_pending_entries_still_apply():
    fixed = KNOWN_PENDING - violations(read_modules())
    assert not fixed, "fixed, so delete from KNOWN_PENDING:\n" + _listing(fixed)


# --- the checks themselves, on small made-up packages -------------------------------------------


def _package(tmp_path: Path, files: dict[str, str]) -> dict[str, Module]:
    root = tmp_path / "fdc_cli"
    for relative, text in {"__init__.py": "", **files}.items():
        path = root / relative
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    return read_modules(root)


def test_an_upward_import_inside_a_function_is_found(tmp_path):
    modules = _package(tmp_path, {
        "model/__init__.py": "",
        "model/mass.py": "def f():\n    from ..simulation.engine import simulate\n",
        "simulation/__init__.py": "",
        "simulation/engine.py": "from ..model import mass\n",
    })  # fmt: skip
    graph = import_graph(modules)
    assert graph["fdc_cli.model.mass"] == {"fdc_cli.simulation.engine"}
    assert graph["fdc_cli.simulation.engine"] == {"fdc_cli.model.mass"}
    upward = [(a, b) for a, ts in graph.items() for b in ts if layer_of(b) > layer_of(a)]
    assert upward == [("fdc_cli.model.mass", "fdc_cli.simulation.engine")]
    assert cycles(graph) == [["fdc_cli.model.mass", "fdc_cli.simulation.engine"]]


def test_a_cycle_within_one_layer_is_found(tmp_path):
    modules = _package(tmp_path, {
        "batch/__init__.py": "",
        "batch/runner.py": "from . import distributed\n",
        "batch/distributed.py": "import fdc_cli.batch.runner\n",
        "batch/summary.py": "from .runner import x\n",
    })  # fmt: skip
    assert cycles(import_graph(modules)) == [["fdc_cli.batch.distributed", "fdc_cli.batch.runner"]]


def test_the_facade_and_the_base_are_placed():
    assert layer_of("fdc_cli") == len(LAYERS) - 1
    assert layer_of("fdc_cli.version") == 0
    assert layer_of("fdc_cli.cli.main") < layer_of("fdc_cli")
    assert layer_of("fdc_cli.batch.runner") == layer_of("fdc_cli.postprocessing.plots")
    assert layer_of("fdc_cli.unknown") is None


def test_statements_count_nested_blocks_and_functions(tmp_path):
    body = "def outer(x):\n    if x:\n        y = 1\n        return y\n    def inner():\n" \
           "        pass\n    return 0\n"  # fmt: skip
    modules = _package(tmp_path, {"tiny.py": body})
    # if, y = 1, return y, def inner, pass, return 0
    assert dict(statement_counts(modules["fdc_cli.tiny"])) == {"outer": 6, "outer.inner": 1}
