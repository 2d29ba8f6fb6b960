"""What every subcommand parses alike: the env and its ``--env-kwarg`` pairs, where cells run
(``--workers``, ``--ray``), progress lines, and the one error type of the command line itself.

Checks of values (a keyword's type, a policy name, a seed) are the library's and raise its
:class:`~stewart_gym.validation.ConfigurationError`; :class:`UsageError` is left for what only a
command line can get wrong: argparse's own errors, a malformed ``KEY=VALUE``, a keyword that an
option of the same subcommand sets.
"""

from __future__ import annotations

import argparse
import ast
import sys
from collections.abc import Sequence
from typing import Any, NoReturn

from stewart_gym.envs import canonical_env_id
from stewart_gym.envs.keywords import check_env_keywords
from stewart_gym.parallel import Executor
from stewart_gym.validation import at_least

__all__ = [
    "Parser",
    "UsageError",
    "add_cell_arguments",
    "add_env_arguments",
    "add_scale_arguments",
    "cell_env",
    "env_kwargs",
    "executor",
    "no_scenario_keyword",
    "parse_env_kwargs",
    "progress",
]


class UsageError(Exception):
    """Bad command-line input: reported in one line with exit code 2."""


class Parser(argparse.ArgumentParser):
    """An argument parser whose errors raise :class:`UsageError` instead of exiting."""

    def error(self, message: str) -> NoReturn:
        raise UsageError(message)


def add_env_arguments(p: argparse.ArgumentParser) -> None:
    """The env id and its repeatable ``--env-kwarg KEY=VALUE``."""
    p.add_argument("env", help="env id, with or without the stewart_gym/ prefix")
    p.add_argument(
        "--env-kwarg",
        action="append",
        metavar="KEY=VALUE",
        help="env constructor keyword (repeatable); VALUE is a Python literal or a string",
    )


def add_cell_arguments(p: argparse.ArgumentParser, policies_default: str) -> None:
    """What every table of evaluation cells takes: the env, ``--policies`` (default
    ``policies_default``), ``--episodes``, ``--seed``, the ``--json`` and ``--csv`` files and
    where the cells run (:func:`add_scale_arguments`)."""
    add_env_arguments(p)
    choices = "comma-separated baselines, agents, sb3:PATH, or 'all'"
    p.add_argument("--policies", help=f"{choices} (default: {policies_default})")
    p.add_argument("--episodes", type=int, default=3)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--json", metavar="FILE")
    p.add_argument("--csv", metavar="FILE")
    add_scale_arguments(p)


def add_scale_arguments(p: argparse.ArgumentParser) -> None:
    """``--workers`` and ``--ray``: where the cells run (results do not depend on it)."""
    p.add_argument("--workers", type=int, default=1, metavar="N", help="local worker processes (default 1)")
    p.add_argument(
        "--ray",
        nargs="?",
        const="",
        metavar="ADDRESS",
        help="run the cells as Ray tasks: on the cluster at ADDRESS ('auto', 'ray://HOST:10001'), "
        "or on a local Ray instance without ADDRESS (needs the ray extra)",
    )


def parse_env_kwargs(pairs: Sequence[str] | None) -> dict[str, Any]:
    """The ``--env-kwarg`` pairs as a dict; each VALUE a Python literal, else the text itself."""
    kwargs: dict[str, Any] = {}
    for pair in pairs or ():
        key, sep, text = pair.partition("=")
        if not sep or not key.isidentifier():
            raise UsageError(f"--env-kwarg expects KEY=VALUE, got {pair!r}")
        try:
            kwargs[key] = ast.literal_eval(text)
        except (ValueError, SyntaxError):
            kwargs[key] = text
    return kwargs


def env_kwargs(env_id: str, pairs: Sequence[str] | None) -> dict[str, Any]:
    """The ``--env-kwarg`` pairs as keywords of ``env_id``, their names and types checked."""
    kwargs = parse_env_kwargs(pairs)
    check_env_keywords(env_id, kwargs)
    return kwargs


def no_scenario_keyword(kwargs: dict[str, Any], option: str) -> None:
    """:class:`UsageError` for ``--env-kwarg scenario=...``, which ``option`` would silently override."""
    if "scenario" in kwargs:
        raise UsageError(f"choose the scenario with {option}, not --env-kwarg scenario=...")


def cell_env(args: argparse.Namespace, scenario_option: str) -> tuple[str, dict[str, Any]]:
    """The env id and keywords of :func:`add_cell_arguments`' arguments, checked: a known env,
    keywords that fit it and none that ``scenario_option`` sets, ``--episodes`` at least 1 and
    ``--seed`` at least 0."""
    env_id = canonical_env_id(args.env)
    kwargs = env_kwargs(env_id, args.env_kwarg)
    no_scenario_keyword(kwargs, scenario_option)
    at_least("--episodes", args.episodes, 1)
    at_least("--seed", args.seed, 0)
    return env_id, kwargs


def executor(args: argparse.Namespace) -> Executor:
    """Where ``--workers`` / ``--ray`` say the cells run."""
    return Executor(workers=args.workers, ray=args.ray)


def progress(message: str) -> None:
    """A progress line on stderr (stdout keeps the results)."""
    print(message, file=sys.stderr, flush=True)
