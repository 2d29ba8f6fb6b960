"""The package's import graph, read from the source (function-level imports included): no cycle,
and the layers of DESIGN.md (the CLI on top, then ``agents``, then ``baselines``, then the rest
of ``stewart_gym``) import only downwards."""

from __future__ import annotations

import ast
import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
PACKAGES = ("stewart_gym", "baselines", "agents")

#: what each layer may not import (module-name prefixes); the CLI may import everything
FORBIDDEN = {
    "stewart_gym": ("stewart_gym.cli", "baselines", "agents"),
    "baselines": ("stewart_gym.cli", "agents"),
    "agents": ("stewart_gym.cli",),
    "stewart_gym.scenarios": ("stewart_gym.envs", "stewart_gym.tasks", "stewart_gym.sim"),
    "stewart_gym.tasks": ("stewart_gym.envs", "stewart_gym.sim"),  # a task sees only the state it is given
}

#: scripts that sit above the CLI (they run its commands), so no module may import them
SCRIPTS = {"agents.pretrain": "runs the `stewart-gym train` command of each shipped agent's recipe"}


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


@pytest.mark.parametrize("layer", sorted(FORBIDDEN))
def test_layers_import_only_downwards(layer: str) -> None:
    forbidden = FORBIDDEN[layer]
    offences = sorted(
        f"{module} imports {target}"
        for module, targets in _graph().items()
        if (module == layer or module.startswith(f"{layer}."))
        and not module.startswith("stewart_gym.cli")
        and module not in SCRIPTS
        for target in targets
        if any(target == f or target.startswith(f"{f}.") for f in forbidden)
    )
    assert offences == []


def test_scripts_above_the_cli_are_imported_by_nothing() -> None:
    graph = _graph()
    assert set(SCRIPTS) <= set(graph)
    assert sorted(m for m, targets in graph.items() if targets & set(SCRIPTS)) == []
