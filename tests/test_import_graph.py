"""The package's import graph, read from the source (function-level imports included): no cycle,
and the layers of ``docs/architecture.md`` import only downwards. The rules are the document's
layer table itself (``| layer | may not import | why |``), so the document and this test cannot
drift apart."""

from __future__ import annotations

import ast
import pathlib
import re

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
PACKAGES = ("stewart_gym", "baselines", "agents")
ARCHITECTURE = ROOT / "docs" / "architecture.md"


def _cells(line: str) -> list[str]:
    return [cell.strip() for cell in line.strip().strip("|").split("|")]


def layer_table(text: str) -> dict[str, tuple[str, ...]]:
    """The layer table of the architecture document: layer -> the module prefixes it may not
    import (the backquoted names of its second cell; none, ``—``, for a layer that sits on top)."""
    lines = text.splitlines()
    header = next(k for k, line in enumerate(lines) if _cells(line)[:2] == ["layer", "may not import"])
    table: dict[str, tuple[str, ...]] = {}
    for line in lines[header + 2 :]:  # past the header and its rule
        if not line.strip().startswith("|"):
            break
        layer, forbidden = _cells(line)[:2]
        name = re.fullmatch(r"`([\w.]+)`", layer)
        assert name is not None, f"a layer is one backquoted module name: {line!r}"
        table[name.group(1)] = tuple(re.findall(r"`([\w.]+)`", forbidden))
    return table


TABLE = layer_table(ARCHITECTURE.read_text(encoding="utf-8"))
#: what each layer may not import (module-name prefixes)
FORBIDDEN = {layer: targets for layer, targets in TABLE.items() if targets}
#: layers bound by no row (the CLI: inside the stewart_gym package, above all of it)
ON_TOP = tuple(layer for layer, targets in TABLE.items() if not targets)


def _within(module: str, prefix: str) -> bool:
    return module == prefix or module.startswith(f"{prefix}.")


def _module_name(path: pathlib.Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _modules() -> dict[str, pathlib.Path]:
    return {_module_name(p): p for package in PACKAGES for p in sorted((ROOT / package).rglob("*.py"))}


def _imports(name: str, path: pathlib.Path, known: set[str]) -> set[str]:
    """The package modules ``name`` imports: ``import a.b``, ``from a import b`` (module ``a.b``
    where it is one, else ``a``) and relative imports, wherever they stand."""
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join([*anchor, base] if base else anchor)
            for alias in node.names:
                found.add(f"{base}.{alias.name}" if f"{base}.{alias.name}" in known else base)
    return {m for m in found if m in known and m != name}


def _graph() -> dict[str, set[str]]:
    modules = _modules()
    known = set(modules)
    return {name: _imports(name, path, known) for name, path in modules.items()}


def _cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One import cycle of ``graph`` (depth-first search), or None."""
    state: dict[str, int] = {}  # 1: on the current path, 2: done
    path: list[str] = []

    def visit(node: str) -> list[str] | None:
        state[node] = 1
        path.append(node)
        for child in sorted(graph[node]):
            if state.get(child) == 1:
                return [*path[path.index(child) :], child]
            if child not in state and (found := visit(child)) is not None:
                return found
        path.pop()
        state[node] = 2
        return None

    for node in sorted(graph):
        if node not in state and (found := visit(node)) is not None:
            return found
    return None


def test_the_graph_is_read_from_every_module() -> None:
    graph = _graph()
    assert {"stewart_gym.cli", "stewart_gym.cli.compare", "agents.registry", "baselines.registry"} <= set(
        graph
    )
    assert "agents.registry" in graph["stewart_gym.cli.compare"]
    assert "stewart_gym.cli.options" in graph["stewart_gym.cli.compare"]


def test_the_cycle_finder_finds_a_cycle() -> None:
    assert _cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": set()}) == ["a", "b", "c", "a"]
    assert _cycle({"a": {"b"}, "b": set()}) is None


def test_no_import_cycle() -> None:
    assert _cycle(_graph()) is None


def test_the_layer_table_parses_into_rules() -> None:
    assert len(FORBIDDEN) >= 10
    assert ON_TOP == ("stewart_gym.cli",)
    assert "stewart_gym.cli" in FORBIDDEN["agents"] and "agents" in FORBIDDEN["baselines"]
    assert "stewart_gym.tasks" in FORBIDDEN["stewart_gym.actuators"]
    assert {"stewart_gym.actuators", "stewart_gym.tasks"} <= set(FORBIDDEN["stewart_gym.layout"])


def test_the_layer_table_names_modules_that_exist() -> None:
    graph = _graph()
    for layer, targets in TABLE.items():
        for name in (layer, *targets):
            assert any(_within(module, name) for module in graph), f"{name} is no module of the packages"


def test_a_table_row_reads_as_its_names() -> None:
    rows = ["| layer | may not import | why |", "|---|---|---|", "| `a.b` | `c`, `d.e` | x |", "| `f` | — |"]
    text = "\n".join(["# a title", *rows, "", "| other | table |"])
    assert layer_table(text) == {"a.b": ("c", "d.e"), "f": ()}


@pytest.mark.parametrize("layer", sorted(FORBIDDEN))
def test_layers_import_only_downwards(layer: str) -> None:
    """A module obeys the row of every layer it lies in, save the modules of a layer on top; no
    row bars a module from its own part of the package."""
    offences = sorted(
        {
            f"{module} imports {target}"
            for module, targets in _graph().items()
            if _within(module, layer) and not any(_within(module, top) for top in ON_TOP)
            for target in targets
            for barred in FORBIDDEN[layer]
            if _within(target, barred) and not _within(module, barred)
        }
    )
    assert offences == []
