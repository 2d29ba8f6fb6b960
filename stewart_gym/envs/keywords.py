"""Env constructor keywords checked against their type hints, before an env is built.

Every tunable of an env is a typed constructor keyword (docs/architecture.md). :func:`typed_keywords` makes
those hints binding: ``solver_iterations=2.5`` or ``stroke="fast"`` raise
:class:`~stewart_gym.validation.ConfigurationError` naming the keyword, instead of being truncated
or failing deep inside a model. :func:`check_env_keywords` runs the same check from an env id
without building the env (the CLI calls it before ``gymnasium.make``, which itself fails with an
``AttributeError`` on a non-string ``render_mode``).
"""

from __future__ import annotations

import functools
import inspect
import typing
from collections.abc import Callable, Iterator
from typing import Any, TypeVar

import gymnasium as gym

from stewart_gym.envs import env_class
from stewart_gym.envs.card import env_card
from stewart_gym.validation import ConfigurationError, of_type

F = TypeVar("F", bound=Callable[..., None])

#: keywords ``gymnasium.make`` takes itself, with their types
MAKE_KEYWORDS: dict[str, Any] = {"max_episode_steps": int}


def typed_keywords(init: F) -> F:
    """Decorate an env's ``__init__``: each argument given is checked against its type hint
    (:func:`~stewart_gym.validation.of_type`) before the body runs."""
    signature = inspect.signature(init)
    hints: dict[str, Any] = {}

    @functools.wraps(init)
    def checked(self: Any, *args: Any, **kwargs: Any) -> None:
        if not hints:
            hints.update(typing.get_type_hints(init))
        try:
            bound = signature.bind(self, *args, **kwargs)
        except TypeError:  # an unknown keyword: the constructor's own TypeError names it
            init(self, *args, **kwargs)
            raise
        for name, value in bound.arguments.items():
            if name in hints and signature.parameters[name].kind is not inspect.Parameter.VAR_KEYWORD:
                of_type(name, value, hints[name])
        init(self, *args, **kwargs)

    return typing.cast(F, checked)


def _parameters(cls: type) -> Iterator[tuple[str, Any]]:
    """(name, type hint) of every constructor keyword, following ``**kwargs`` to the base class."""
    for klass in cls.__mro__:
        init = klass.__dict__.get("__init__")
        if init is None:
            continue
        parameters = inspect.signature(init).parameters
        hints = typing.get_type_hints(init)
        for name, parameter in parameters.items():
            if name != "self" and parameter.kind is not inspect.Parameter.VAR_KEYWORD:
                yield name, hints.get(name, Any)
        if not any(p.kind is inspect.Parameter.VAR_KEYWORD for p in parameters.values()):
            return


def env_keywords(env_id: str) -> dict[str, Any]:
    """The constructor keywords of ``env_id``'s class and their type hints."""
    return dict(_parameters(env_class(env_id)))


def keyword_defaults(env_id: str) -> dict[str, Any]:
    """The default of each constructor keyword of ``env_id``: its signatures' defaults, and the
    env's ``common_defaults`` for the keywords every env takes (``SimEnv.__init__``)."""
    cls = env_class(env_id)
    defaults: dict[str, Any] = {}
    for klass in reversed(cls.__mro__):  # a subclass's default wins
        init = klass.__dict__.get("__init__")
        if init is not None and issubclass(klass, gym.Env):
            parameters = inspect.signature(init).parameters
            defaults.update({n: p.default for n, p in parameters.items() if p.default is not p.empty})
    return {**defaults, **env_card(cls).common_defaults}


def check_env_keywords(env_id: str, kwargs: dict[str, Any]) -> None:
    """:class:`ConfigurationError` naming the first keyword of ``kwargs`` that ``env_id``'s
    constructor (or ``gymnasium.make``) does not take, or whose value is not of its type."""
    known = {**env_keywords(env_id), **MAKE_KEYWORDS}
    for name, value in kwargs.items():
        if name not in known:
            raise ConfigurationError(
                f"{env_id} takes no keyword {name!r}; its keywords: {', '.join(sorted(known))}"
            )
        of_type(name, value, known[name])


def make_env(env_id: str, env_kwargs: dict[str, Any], *, env_checker: bool = True, **extra: Any) -> gym.Env:
    """``gymnasium.make(env_id, **env_kwargs, **extra)`` once :func:`check_env_keywords` has
    accepted the keywords' names and types (``extra`` wins over ``env_kwargs``); a module-level
    function, so that a ``functools.partial`` of it pickles into a worker process.
    ``env_checker`` False leaves Gymnasium's passive checker out (a training env: see
    :data:`agents.wrappers.TRAINING_ENV_CHECKER`)."""
    kwargs = {**env_kwargs, **extra}
    check_env_keywords(env_id, kwargs)
    return gym.make(env_id, **kwargs, disable_env_checker=not env_checker)


def mode_combinations(env_id: str) -> list[dict[str, str]]:
    """Every combination of ``env_id``'s mode keywords (its card's ``mode_keywords``: observation and
    action modes), the default one first: ``[{"observation": "pose"}, {"observation":
    "leg_lengths"}]``."""
    import itertools

    modes = env_card(env_id).mode_keywords
    return [dict(zip(modes, values, strict=True)) for values in itertools.product(*modes.values())]
