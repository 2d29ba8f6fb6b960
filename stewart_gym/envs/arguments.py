"""The ``## Arguments`` table of an env's docstring, and how it is checked.

Every constructor keyword of an env (its own, the ones every env takes from ``SimEnv`` with the
env's ``common_defaults``, and the robustness ones) is one row::

    | parameter | type | default | description |
    |---|---|---|---|
    | ``platform_mass`` | float | 150.0 | payload platform mass, kg |
    | ``reference_kwargs`` | dict[str, Any] or None | None | keywords of the default reference |

- *type*: the keyword's type hint as :func:`type_name` writes it (``X or Y`` for a union, so the
  table needs no escaped ``|``);
- *default*: a Python literal of the default (strings quoted); numbers agree with the true default
  to 1 part in 10³, so ``7.480`` stands for ``7.479982508547125``;
- *description*: free text, units included.

:func:`arguments_table` writes the table with empty descriptions, a start for a new env;
:func:`documented_arguments` reads one back from a docstring; :func:`argument_mismatches` lists
where a docstring and the env disagree (``tests/test_docs.py`` asserts there are none).
"""

from __future__ import annotations

import ast
import inspect
import math
import types
import typing
from typing import Any

from stewart_gym.envs.keywords import env_keywords, keyword_defaults

__all__ = [
    "Argument",
    "argument_mismatches",
    "arguments_table",
    "default_text",
    "documented_arguments",
    "type_name",
]

HEADER = ("parameter", "type", "default", "description")
#: relative tolerance of a documented number against the true default
DEFAULT_RTOL = 1e-3


class Argument(typing.NamedTuple):
    """One row of an ``## Arguments`` table, its cells as written."""

    name: str
    type: str
    default: str
    description: str


def type_name(hint: Any) -> str:
    """A type hint as the table writes it: ``float``, ``tuple[float, float]``, ``str or None``."""
    origin = typing.get_origin(hint)
    if origin is typing.Union or origin is types.UnionType:
        return " or ".join(type_name(arg) for arg in typing.get_args(hint))
    if hint is type(None):
        return "None"
    if hint is Any:
        return "Any"
    if origin is not None:
        return f"{origin.__name__}[{', '.join(type_name(arg) for arg in typing.get_args(hint))}]"
    return str(getattr(hint, "__name__", hint))


def default_text(value: Any) -> str:
    """A default as the table writes it: a Python literal, numbers to 4 significant digits."""
    if isinstance(value, bool) or value is None:
        return repr(value)
    if isinstance(value, float):
        text = f"{value:.4g}"
        return text if any(c in text for c in ".en") else f"{text}.0"
    if isinstance(value, tuple):
        return f"({', '.join(default_text(v) for v in value)})"
    if isinstance(value, str) and '"' not in value:
        return f'"{value}"'
    return repr(value)


def arguments_table(env_id: str) -> str:
    """The ``## Arguments`` table of ``env_id`` with its types and defaults filled in and the
    descriptions left empty."""
    defaults = keyword_defaults(env_id)
    lines = [f"| {' | '.join(HEADER)} |", "|---|---|---|---|"]
    for name, hint in env_keywords(env_id).items():
        lines.append(f"| ``{name}`` | {type_name(hint)} | {default_text(defaults.get(name))} |  |")
    return "\n".join(lines)


def documented_arguments(doc: str) -> list[Argument]:
    """The rows of the first table in the ``## Arguments`` section of ``doc`` (the section ends at
    the next ``## ``). ``ValueError`` if the section or its header row is missing."""
    if "## Arguments" not in doc:
        raise ValueError("the docstring has no ## Arguments section")
    section = inspect.cleandoc(doc).split("## Arguments", 1)[1].split("\n## ", 1)[0]
    rows = [line.strip() for line in section.splitlines() if line.strip().startswith("|")]
    cells = [[cell.strip() for cell in row.strip("|").split("|")] for row in rows]
    if not cells or tuple(cells[0]) != HEADER:
        raise ValueError(f"the ## Arguments table must start with the header | {' | '.join(HEADER)} |")
    arguments = []
    for row in cells[2:]:  # past the header and its rule
        if len(row) != len(HEADER):
            raise ValueError(f"an ## Arguments row needs {len(HEADER)} cells: {row}")
        arguments.append(Argument(row[0].strip("`"), *row[1:]))
    return arguments


def _same(documented: Any, actual: Any) -> bool:
    if isinstance(actual, (tuple, list)):
        return (
            isinstance(documented, (tuple, list))
            and len(documented) == len(actual)
            and all(_same(d, a) for d, a in zip(documented, actual, strict=True))
        )
    if isinstance(actual, bool) or isinstance(documented, bool):
        return documented is actual
    if isinstance(actual, (int, float)) and isinstance(documented, (int, float)):
        return math.isclose(documented, actual, rel_tol=DEFAULT_RTOL, abs_tol=1e-300)
    return bool(documented == actual)


def argument_mismatches(env_id: str, doc: str) -> list[str]:
    """Where ``doc``'s ``## Arguments`` table and ``env_id``'s keywords disagree, one line each:
    a keyword without a row or a row without a keyword, a row named twice, a type other than the
    hint's, a default other than the constructor's (or ``common_defaults``'), an empty description."""
    hints, defaults = env_keywords(env_id), keyword_defaults(env_id)
    rows = documented_arguments(doc)
    names = [row.name for row in rows]
    problems = [f"{name}: no row in ## Arguments" for name in hints if name not in names]
    problems += [f"{name}: documented but not a keyword" for name in names if name not in hints]
    problems += [f"{name}: documented twice" for name in sorted(set(names)) if names.count(name) > 1]
    for row in rows:
        if row.name not in hints:
            continue
        if row.type != type_name(hints[row.name]):
            problems.append(f"{row.name}: type {row.type!r}, the hint is {type_name(hints[row.name])!r}")
        try:
            documented = ast.literal_eval(row.default)
        except (ValueError, SyntaxError):
            problems.append(f"{row.name}: default {row.default!r} is not a Python literal")
            continue
        if not _same(documented, defaults.get(row.name)):
            problems.append(f"{row.name}: default {row.default}, the env's is {defaults.get(row.name)!r}")
        if not row.description:
            problems.append(f"{row.name}: no description")
    return problems
