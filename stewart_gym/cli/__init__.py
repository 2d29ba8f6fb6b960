"""``stewart-gym``: list envs and baselines, run, compare and benchmark policies.

One module per subcommand, each a parser (``add_arguments``) and a run (``cmd_<name>``) over
public library calls; this module assembles them and turns bad input into exit code 2.
"""

from __future__ import annotations

import json  # noqa: F401 - ``stewart_gym.cli.json`` stays reachable, as when the CLI was one module
import sys
import warnings
from collections.abc import Sequence
from typing import Any

import stewart_gym
from stewart_gym.cli import bench, compare, list_envs, robustness, run, train, transmissibility
from stewart_gym.cli.bench import cmd_bench
from stewart_gym.cli.compare import cmd_compare
from stewart_gym.cli.list_envs import cmd_list
from stewart_gym.cli.options import Parser, UsageError
from stewart_gym.cli.robustness import cmd_robustness
from stewart_gym.cli.run import cmd_run
from stewart_gym.cli.train import cmd_train
from stewart_gym.cli.transmissibility import cmd_transmissibility
from stewart_gym.validation import ConfigurationError

__all__ = [
    "UsageError",
    "build_parser",
    "cmd_bench",
    "cmd_compare",
    "cmd_list",
    "cmd_robustness",
    "cmd_run",
    "cmd_train",
    "cmd_transmissibility",
    "main",
]


def build_parser() -> Parser:
    """The ``stewart-gym`` parser: each subcommand's arguments and the function that runs it."""
    parser = Parser(prog="stewart-gym", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=stewart_gym.__version__)
    sub = parser.add_subparsers(dest="command", required=True, parser_class=Parser)
    for name, module, func in (
        ("list", list_envs, cmd_list),
        ("run", run, cmd_run),
        ("compare", compare, cmd_compare),
        ("train", train, cmd_train),
        ("bench", bench, cmd_bench),
        ("robustness", robustness, cmd_robustness),
        ("transmissibility", transmissibility, cmd_transmissibility),
    ):
        command = sub.add_parser(name, help=module.HELP)
        module.add_arguments(command)
        command.set_defaults(func=func)
    return parser


def _one_line_warning(message: Warning | str, category: type[Warning], *_: Any, **__: Any) -> None:
    print(f"stewart-gym: warning: {message}", file=sys.stderr, flush=True)


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``stewart-gym`` console script.

    Exit codes: 0 done; 2 bad input (an argument, keyword, policy or output path; one line on
    stderr, and results already computed stay on stdout); 1 a fault in the package (its
    traceback); 130 interrupted.
    """
    try:
        with warnings.catch_warnings():
            warnings.showwarning = _one_line_warning
            args = build_parser().parse_args(argv)
            return int(args.func(args))
    except (UsageError, ConfigurationError) as error:
        # only bad input ends in one line; any other error (a LinAlgError in a run, say) keeps
        # its traceback and exits 1
        print(f"stewart-gym: error: {error}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
