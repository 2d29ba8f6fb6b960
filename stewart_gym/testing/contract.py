"""Contract tests that every env inherits (docs/architecture.md, "Contracts").

Each test takes the ``env_id`` and ``make_env`` fixtures: the project's ``tests/conftest.py``
gives every shipped env and the outside fixture env; ``python -m stewart_gym.testing ENV_ID``
(:mod:`stewart_gym.testing.plugin`) gives any registered id, an outside package's included, so a
new env gets the whole file for free. Tests of a feature that only some
envs have (the Stewart platform's static model, the ``leg_lengths`` observation) skip envs that
lack it. Episodes are short: the whole file runs in well under a minute on two cores.
"""

from __future__ import annotations

import inspect
import math
import os
import pickle
import subprocess
import sys
import types
import typing
import warnings
from collections.abc import Callable, Iterator
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env as gymnasium_check_env
from gymnasium.utils.passive_env_checker import env_render_passive_checker

from stewart_gym.envs import env_class
from stewart_gym.envs.keywords import env_keywords, keyword_defaults
from stewart_gym.models.nominal import STANDARD_GRAVITY, NominalModel
from stewart_gym.models.rotations import rpy_to_matrix
from stewart_gym.scenarios import SCENARIOS
from stewart_gym.validation import ConfigurationError

MakeEnv = Callable[..., gym.Env]

#: Warnings the env checkers may emit without failing the test, as (category, message part).
#: Empty on purpose: every warning the checkers raise is a contract violation to fix in the env.
ALLOWED_CHECKER_WARNINGS: tuple[tuple[type[Warning], str], ...] = ()

#: Variants that exercise each env's randomness: the noisy-sensor scenario (noise drawn from
#: ``np_random``; scenario names are shared by all envs, docs/architecture.md) and the seeded random task
#: that the env class names in ``randomized_task_kwargs`` (``{"reference": "random"}`` for the
#: pose-tracking envs). ``_variant`` turns a variant name into constructor keywords.
VARIANT_IDS = ["default", "noise", "random_task", "noise_random_task"]


def _constructor_parameters(env_id: str) -> set[str]:
    """The constructor's keywords, following ``**kwargs`` that pass through to a base class."""
    names: set[str] = set()
    for cls in env_class(env_id).__mro__:
        parameters = inspect.signature(cls.__init__).parameters
        names |= {n for n, p in parameters.items() if p.kind is not inspect.Parameter.VAR_KEYWORD}
        if not any(p.kind is inspect.Parameter.VAR_KEYWORD for p in parameters.values()):
            break
    return names


def _task_keyword(env_id: str) -> str:
    """The keyword (constructor and reset option) that picks an env's task: the one its
    ``randomized_task_kwargs`` sets, else ``reference``."""
    return next(iter(getattr(env_class(env_id), "randomized_task_kwargs", {})), "reference")


def _variant(env_id: str, name: str) -> dict[str, Any]:
    task = dict(getattr(env_class(env_id), "randomized_task_kwargs", {}))
    if name == "random_task" and not task:
        pytest.skip("env declares no randomized task")
    return {
        "default": {},
        "noise": {"scenario": "noise"},
        "random_task": task,
        "noise_random_task": {"scenario": "noise", **task},
    }[name]


SEED = 1234


# ---------------------------------------------------------------------------------------- helpers
def _actions(env: gym.Env, n: int, seed: int, scale: float = 1.0) -> list[np.ndarray]:
    """``n`` uniform random actions over the action box (times ``scale``), float32."""
    rng = np.random.default_rng(seed)
    space = env.action_space
    return [(scale * rng.uniform(space.low, space.high)).astype(space.dtype) for _ in range(n)]


def _assert_same_info(a: dict[str, Any], b: dict[str, Any], where: str = "") -> None:
    assert a.keys() == b.keys(), where
    for key in a:
        x, y = a[key], b[key]
        if isinstance(x, (np.ndarray, np.number, float, int)) and not isinstance(x, bool):
            assert np.array_equal(x, y), f"info[{key!r}] differs {where}: {x} != {y}"
        else:
            assert type(x) is type(y) and x == y, f"info[{key!r}] differs {where}: {x} != {y}"


def _assert_same_step(a: tuple, b: tuple, where: str = "") -> None:
    obs_a, reward_a, term_a, trunc_a, info_a = a
    obs_b, reward_b, term_b, trunc_b, info_b = b
    assert np.array_equal(obs_a, obs_b), f"observations differ {where}"
    assert reward_a == reward_b, f"rewards differ {where}: {reward_a} != {reward_b}"
    assert (term_a, trunc_a) == (term_b, trunc_b), f"episode ends differ {where}"
    _assert_same_info(info_a, info_b, where)


def _rollout(env: gym.Env, actions: list[np.ndarray], seed: int) -> Iterator[tuple]:
    """Reset with ``seed``, then yield each step's 5-tuple, resetting (unseeded) at episode ends."""
    yield env.reset(seed=seed)
    for action in actions:
        result = env.step(action)
        yield result
        if result[2] or result[3]:
            yield env.reset()


def _reward_terms(info: dict[str, Any]) -> dict[str, float]:
    return {key: value for key, value in info.items() if key.startswith("reward_")}


def _stewart_model(env: gym.Env) -> Any:
    model = getattr(env.unwrapped, "model", None)
    if not hasattr(model, "gravity_leg_forces"):
        pytest.skip("env has no Stewart-platform static model (gravity_leg_forces)")
    return model


# ------------------------------------------------------------------------------------ checkers
def _unexpected(caught: list[warnings.WarningMessage]) -> list[str]:
    return [
        f"{w.category.__name__}: {w.message}"
        for w in caught
        if not any(
            issubclass(w.category, category) and part in str(w.message)
            for category, part in ALLOWED_CHECKER_WARNINGS
        )
    ]


@pytest.mark.parametrize("kwargs", [{}, {"scenario": "noise"}], ids=["default", "noise"])
def test_gymnasium_env_checker(env_id: str, make_env: MakeEnv, kwargs: dict[str, Any]) -> None:
    env = make_env(env_id, **kwargs)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        # skip_render_check: the checker makes one env per entry of metadata["render_modes"],
        # and "human" needs a display (without one it raises DisplayError, see
        # test_human_render_without_a_display_raises). rgb_array is checked in test_render_rgb_array.
        gymnasium_check_env(env.unwrapped, skip_render_check=True)
    unexpected = _unexpected(caught)
    assert not unexpected, unexpected


@pytest.mark.parametrize("kwargs", [{}, {"scenario": "noise"}], ids=["default", "noise"])
def test_sb3_env_checker(env_id: str, make_env: MakeEnv, kwargs: dict[str, Any]) -> None:
    pytest.importorskip("stable_baselines3")
    from stable_baselines3.common import env_checker as sb3_env_checker

    env = make_env(env_id, **kwargs)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        sb3_env_checker.check_env(env, warn=True)
    unexpected = _unexpected(caught)
    assert not unexpected, unexpected


# --------------------------------------------------------------------------------- determinism
@pytest.mark.parametrize("variant", VARIANT_IDS)
def test_same_seed_same_trajectory_in_lockstep(env_id: str, make_env: MakeEnv, variant: str) -> None:
    kwargs = _variant(env_id, variant)
    env_a, env_b = make_env(env_id, **kwargs), make_env(env_id, **kwargs)
    actions = _actions(env_a, 150, seed=7)
    # Interleaved: each step of env_a is followed by the same step of env_b, so any state
    # shared between instances (a global RNG, one PyBullet client) would show up here.
    for k, (a, b) in enumerate(
        zip(_rollout(env_a, actions, SEED), _rollout(env_b, actions, SEED), strict=True)
    ):
        if len(a) == 2:  # a reset
            assert np.array_equal(a[0], b[0]), f"reset observations differ at item {k}"
            _assert_same_info(a[1], b[1], f"at reset item {k}")
        else:
            _assert_same_step(a, b, f"at item {k}")


@pytest.mark.parametrize("variant", VARIANT_IDS)
def test_seeded_reset_after_rollout_reproduces_fresh_env(
    env_id: str, make_env: MakeEnv, variant: str
) -> None:
    kwargs = _variant(env_id, variant)
    fresh, used = make_env(env_id, **kwargs), make_env(env_id, **kwargs)
    actions = _actions(fresh, 20, seed=11)
    used.reset(seed=99)
    for action in _actions(used, 60, seed=12):
        if any(used.step(action)[2:4]):
            used.reset()
    expected_obs, expected_info = fresh.reset(seed=SEED)
    obs, info = used.reset(seed=SEED)
    assert np.array_equal(obs, expected_obs)
    _assert_same_info(info, expected_info, "at reset")
    for k, action in enumerate(actions):
        expected = fresh.step(action)
        _assert_same_step(used.step(action), expected, f"at step {k}")
        if expected[2] or expected[3]:
            break


@pytest.mark.parametrize("variant", VARIANT_IDS[1:])
def test_the_seed_drives_the_random_draws(env_id: str, make_env: MakeEnv, variant: str) -> None:
    """Guards the determinism tests above against passing trivially: the draws depend on seed."""
    kwargs = _variant(env_id, variant)
    env_a, env_b = make_env(env_id, **kwargs), make_env(env_id, **kwargs)
    actions = _actions(env_a, 10, seed=13)
    trajectory_a = [item[0] for item in _rollout(env_a, actions, seed=1)]
    trajectory_b = [item[0] for item in _rollout(env_b, actions, seed=2)]
    pairs = zip(trajectory_a, trajectory_b, strict=False)  # episode ends may differ in time
    assert any(not np.array_equal(a, b) for a, b in pairs)


def test_returned_arrays_do_not_alias_env_state(env_id: str, make_env: MakeEnv) -> None:
    """Scribbling over the returned observation, info arrays and the action changes nothing."""
    env, reference = make_env(env_id, scenario="noise"), make_env(env_id, scenario="noise")

    def scribble(obs: np.ndarray, info: dict[str, Any]) -> None:
        for array in (obs, *(v for v in info.values() if isinstance(v, np.ndarray))):
            if array.flags.writeable:
                array[...] = 7

    scribble(*env.reset(seed=SEED))
    reference.reset(seed=SEED)
    for k, action in enumerate(_actions(env, 30, seed=17)):
        mine = action.astype(np.float64) * 2.0
        copy = mine.copy()
        result = env.step(mine)
        assert np.array_equal(mine, copy), "step() modified the action passed in"
        expected = reference.step(action * 2.0)
        _assert_same_step(result, expected, f"at step {k}")
        scribble(result[0], result[4])
        if expected[2] or expected[3]:
            break


def test_pickle_round_trip_and_close_twice(env_id: str, make_env: MakeEnv) -> None:
    env = make_env(env_id, scenario="uncertainty")
    env.reset(seed=3)
    env.step(env.action_space.sample())
    clone = pickle.loads(pickle.dumps(env))
    try:
        assert clone.unwrapped is not env.unwrapped
        obs, _ = env.reset(seed=SEED)
        clone_obs, _ = clone.reset(seed=SEED)
        assert np.array_equal(obs, clone_obs)
        for action in _actions(env, 5, seed=5):
            _assert_same_step(clone.step(action), env.step(action))
    finally:
        clone.close()
        clone.close()
    env.close()
    env.close()


# ------------------------------------------------------------------------------------ actions
BAD_ACTIONS = {
    "nan": lambda a: np.where(np.arange(a.size) == 2, np.nan, a),
    "inf": lambda a: np.where(np.arange(a.size) == 0, np.inf, a),
    "-inf": lambda a: np.where(np.arange(a.size) == a.size - 1, -np.inf, a),
    "short": lambda a: a[:-1],
    "long": lambda a: np.append(a, 0.0),
    "column": lambda a: a.reshape(-1, 1),
    "batched": lambda a: a[None, :],
    "scalar": lambda a: np.float32(0.0),
    "complex": lambda a: a + 0.5j,
    "complex_real_valued": lambda a: a.astype(np.complex128),  # refused too, not cast
    "strings": lambda a: a.astype(str),
    "booleans": lambda a: a > 0,
    "objects": lambda a: np.array([None] * a.size),
}


def test_invalid_actions_raise_and_leave_env_intact(env_id: str, make_env: MakeEnv) -> None:
    env, reference = make_env(env_id), make_env(env_id)
    env.reset(seed=SEED)
    reference.reset(seed=SEED)
    for k, action in enumerate(_actions(env, len(BAD_ACTIONS), seed=21)):
        name = list(BAD_ACTIONS)[k]
        with pytest.raises(ValueError, match="action"):
            env.step(BAD_ACTIONS[name](action))
        expected = reference.step(action)
        _assert_same_step(env.step(action), expected, f"at step {k}, after a {name} action")
        if expected[2] or expected[3]:  # go on: every bad action is tried
            env.reset(seed=k)
            reference.reset(seed=k)


def test_out_of_bound_actions_are_clipped(env_id: str, make_env: MakeEnv) -> None:
    env, clipped = make_env(env_id), make_env(env_id)
    low, high = env.action_space.low, env.action_space.high
    for k, (a, b) in enumerate(
        zip(
            _rollout(env, _actions(env, 100, seed=31, scale=3.0), SEED),
            _rollout(
                clipped,
                [np.clip(u, low, high) for u in _actions(env, 100, seed=31, scale=3.0)],
                SEED,
            ),
            strict=True,
        )
    ):
        if len(a) == 2:
            assert np.array_equal(a[0], b[0])
        else:
            _assert_same_step(a, b, f"at item {k}")


# ------------------------------------------------------------------------------- long random run
def test_random_steps_stay_finite_and_in_bounds(env_id: str, make_env: MakeEnv) -> None:
    """3000 random steps over all scenarios, resetting at each episode end."""
    steps_per_scenario = 750
    for scenario in SCENARIOS:
        env = make_env(env_id, scenario=scenario)
        space = env.observation_space
        obs, _ = env.reset(seed=SEED)
        assert space.contains(obs), f"{scenario}: reset observation outside {space}"
        episodes = 0
        for k, action in enumerate(_actions(env, steps_per_scenario, seed=41)):
            obs, reward, terminated, truncated, info = env.step(action)
            where = f"{scenario}, step {k}"
            assert obs.dtype == np.float32 and np.all(np.isfinite(obs)), where
            assert space.contains(obs), f"{where}: observation outside the observation space"
            assert type(reward) is float and math.isfinite(reward), where
            assert type(terminated) is bool and type(truncated) is bool, where
            assert terminated == (info.get("termination") is not None), where
            if terminated or truncated:
                episodes += 1
                obs, _ = env.reset()
                assert space.contains(obs), f"{where}: reset observation outside {space}"
        assert episodes > 0, f"{scenario}: random actions never ended an episode"


def test_reward_is_exact_sum_of_named_terms(env_id: str, make_env: MakeEnv) -> None:
    env = make_env(env_id, scenario="noise")
    _, info = env.reset(seed=SEED)
    for k, action in enumerate(_actions(env, 200, seed=51)):
        _, reward, terminated, truncated, info = env.step(action)
        terms = _reward_terms(info)
        assert len(terms) >= 2, f"reward terms in info: {sorted(terms)}"
        assert abs(reward - math.fsum(terms.values())) <= 1e-12, f"step {k}: {reward} != {terms}"
        if terminated or truncated:
            env.reset()


def test_info_keys_are_the_documented_vocabulary(env_id: str, make_env: MakeEnv) -> None:
    from stewart_gym.envs.card import env_card
    from stewart_gym.info_keys import COMMON_KEYS, INFO_KEYS, undocumented

    env = make_env(env_id, scenario="noise")
    own = set(env_card(env).info_keys)  # an outside env's own keys, beside the shared vocabulary
    if type(env.unwrapped).__module__.startswith("stewart_gym."):
        assert not own, f"a shipped env's info keys belong in stewart_gym/info_keys.py: {sorted(own)}"
    assert not own & set(INFO_KEYS), f"the env redeclares shared keys: {sorted(own & set(INFO_KEYS))}"
    declared = set(env.unwrapped.info_keys)
    missing = undocumented(declared - own)
    assert not missing, f"neither in stewart_gym/info_keys.py nor the env card's info_keys: {missing}"
    assert set(COMMON_KEYS) <= declared
    _, info = env.reset(seed=SEED)
    assert set(info) == declared, f"reset: {set(info) ^ declared}"
    for action in _actions(env, 5, seed=52):
        info = env.step(action)[4]
        assert set(info) == declared, f"step: {set(info) ^ declared}"


# ---------------------------------------------------------------------------------- rendering
def test_render_rgb_array(env_id: str, make_env: MakeEnv) -> None:
    env = make_env(env_id, render_mode="rgb_array")
    env.reset(seed=SEED)
    env_render_passive_checker(env.unwrapped)
    env.step(env.action_space.sample())
    image = env.render()
    assert isinstance(image, np.ndarray) and image.dtype == np.uint8
    assert image.ndim == 3 and image.shape[2] == 3 and image.shape[0] > 0 and image.shape[1] > 0
    assert image.std() > 0, "the rendered image is blank"
    plain = make_env(env_id)
    plain.reset(seed=SEED)
    assert plain.render() is None  # no render_mode: render() returns None


#: Run in a child process, so that a regression (PyBullet ending the process on "cannot connect to
#: X server") fails this test instead of killing pytest. argv: env id, DISPLAY value ("" = unset),
#: then the modules to import first (the env's own package: outside envs register on its import).
_HUMAN_RENDER_CHILD = """
import os, sys
import gymnasium as gym
from gymnasium.utils.env_checker import check_env
import importlib
import stewart_gym
from stewart_gym.validation import DisplayError
env_id, display = sys.argv[1], sys.argv[2]
for module in sys.argv[3:]:  # what registers the env, when another package does
    importlib.import_module(module)
os.environ.pop("WAYLAND_DISPLAY", None)
os.environ.pop("DISPLAY", None)
if display:
    os.environ["DISPLAY"] = display
for attempt in ("make", "check_env"):
    try:
        if attempt == "make":
            gym.make(env_id, render_mode="human")
        else:
            check_env(gym.make(env_id).unwrapped)  # its default render check makes a "human" env
    except DisplayError as error:
        print(attempt, "DisplayError:", error)
    else:
        print(attempt, "no error")
"""


def _registering_modules(env_id: str) -> list[str]:
    """The top package of the env's entry point, which registers it on import (outside envs)."""
    entry_point = gym.spec(env_id).entry_point
    module = entry_point.split(":")[0] if isinstance(entry_point, str) else entry_point.__module__
    return [] if module.startswith("stewart_gym.") else [module.split(".")[0]]


@pytest.mark.parametrize("display", ["", ":917"], ids=["unset", "no_server"])
def test_human_render_without_a_display_raises(env_id: str, display: str) -> None:
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(p for p in sys.path if p)}
    done = subprocess.run(
        [sys.executable, "-c", _HUMAN_RENDER_CHILD, env_id, display, *_registering_modules(env_id)],
        capture_output=True, text=True, timeout=120, env=env,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert [line.split(":")[0] for line in lines] == ["make DisplayError", "check_env DisplayError"], lines
    for line in lines:
        assert "DISPLAY" in line and "rgb_array" in line and "--video" in line, line


# ------------------------------------------------------------------------- constructor, options
@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"physics_dt": 0.003}, "physics_dt"),  # does not divide control_dt = 0.01
        ({"physics_dt": -0.001}, "physics_dt"),
        ({"scenario": "bogus"}, "scenario"),
        ({"observation": "bogus"}, "observation"),
        ({"<task>": "bogus"}, "<task>"),
    ],
    ids=["physics_dt_divisor", "physics_dt_negative", "scenario", "observation", "task"],
)
def test_bad_constructor_input_names_the_parameter(env_id: str, kwargs: dict[str, Any], name: str) -> None:
    if name == "<task>":  # the env's own task keyword: "reference", "excitation", ...
        name = _task_keyword(env_id)
        kwargs = {name: "bogus"}
    if name not in _constructor_parameters(env_id):
        pytest.skip(f"env takes no {name!r} keyword")
    with pytest.raises(ConfigurationError, match=name):
        gym.make(env_id, **kwargs)


def _wrong_type_values(hint: Any) -> list[Any]:
    """Values that a keyword of type ``hint`` must refuse (not cast, truncate or ignore)."""
    values: list[Any] = [object()]
    members = (
        set(typing.get_args(hint)) if typing.get_origin(hint) in (typing.Union, types.UnionType) else {hint}
    )
    if members & {int, float}:
        values += ["3", 1j, True]
    if int in members and float not in members:
        values += [2.5, 3.0]  # a float is refused, not truncated
    if float in members:
        values += [math.nan, math.inf]
    if str in members:
        values += [1, b"bytes"]
    if type(None) not in members:
        values.append(None)
    for member in members:
        if typing.get_origin(member) is tuple:
            size = len(typing.get_args(member))
            values += ["fast", 5.0, (1.0,) * (size - 1), (1.0,) * (size + 1), ("a",) * size]
        if typing.get_origin(member) is dict:
            values += [5, "x", [("a", 1)]]
    return values


def test_every_keyword_refuses_values_of_the_wrong_type(env_id: str) -> None:
    """Each constructor keyword, given several values that are not of its type hint, raises a
    ConfigurationError naming it (the class is called directly: ``gymnasium.make`` itself chokes
    on a non-string ``render_mode`` before the env sees it)."""
    hints = env_keywords(env_id)
    assert set(hints) == _constructor_parameters(env_id) - {"self"}
    cls = env_class(env_id)
    tried = 0
    for name, hint in hints.items():
        for value in _wrong_type_values(hint):
            with pytest.raises(ConfigurationError, match=name):
                cls(**{name: value}).close()
            tried += 1
    assert tried >= 4 * len(hints)


def test_keywords_take_numpy_scalars_and_lists(env_id: str, make_env: MakeEnv) -> None:
    """The type check admits what a user passes for a number or a tuple: numpy scalars, lists."""
    defaults = keyword_defaults(env_id)
    given: dict[str, Any] = {}
    for name, hint in env_keywords(env_id).items():
        default = defaults.get(name)
        if hint is int:
            given[name] = np.int64(default)
        elif hint is float and isinstance(default, float):
            given[name] = np.float64(default)
        elif typing.get_origin(hint) is tuple and isinstance(default, tuple):
            given[name] = [np.float32(v) for v in default]
    assert given
    plain, typed = make_env(env_id), make_env(env_id, **given)
    # float32 lists carry float32 rounding (a stroke of 0.800000012 m moves the stroke use by 1e-8)
    np.testing.assert_allclose(plain.reset(seed=SEED)[0], typed.reset(seed=SEED)[0], rtol=1e-6, atol=1e-6)


@pytest.mark.parametrize("options", [5, "reference", [("reference", "step")], 1.0, True])
def test_reset_options_of_the_wrong_type_raise(env_id: str, make_env: MakeEnv, options: Any) -> None:
    env = make_env(env_id)
    env.reset(seed=SEED)
    with pytest.raises(ConfigurationError, match="options"):
        env.reset(seed=SEED, options=options)
    env.reset(seed=SEED, options=None)
    env.step(env.action_space.sample())


def test_use_after_close_says_the_env_is_closed(env_id: str, make_env: MakeEnv) -> None:
    for mode in (None, "rgb_array"):
        env = make_env(env_id, render_mode=mode)
        env.reset(seed=SEED)
        env.close()
        action = env.action_space.sample()
        for call, arguments in ((env.step, (action,)), (env.reset, ()), (env.render, ())):
            with pytest.raises(RuntimeError, match="closed"):
                call(*arguments)
        env.close()  # still idempotent


def test_bad_reset_options_raise(env_id: str, make_env: MakeEnv) -> None:
    env = make_env(env_id)
    # A valid first reset: in gymnasium 1.4 a first reset that raises leaves the
    # PassiveEnvChecker wrapper of gym.make broken (its next step() raises TypeError).
    env.reset(seed=SEED)
    with pytest.raises(ValueError, match="bogus_option"):
        env.reset(seed=SEED, options={"bogus_option": 1.0})
    with pytest.raises(ValueError, match="bogus_task"):
        env.reset(seed=SEED, options={_task_keyword(env_id): "bogus_task"})
    obs, _ = env.reset(seed=SEED)  # still usable
    assert env.observation_space.contains(obs)
    env.step(env.action_space.sample())


POSE_OPTIONS = ["initial_position", "initial_rpy", "initial_velocity", "initial_angular_velocity"]


@pytest.mark.parametrize("option", POSE_OPTIONS)
def test_bad_reset_option_values_name_the_option(env_id: str, make_env: MakeEnv, option: str) -> None:
    env = make_env(env_id)
    env.reset(seed=SEED)
    home = env.unwrapped.model.home_position
    for bad in ([np.nan, 0.0, 0.0], [0.0, np.inf, 0.0], [0.0, 0.0]):
        value = np.asarray(bad) + (home[: len(bad)] if option == "initial_position" else 0.0)
        with pytest.raises(ValueError, match=option):
            env.reset(seed=SEED, options={option: value})


# 1e300 m/s overflows numpy on the way; those RuntimeWarnings are expected, not the point.
@pytest.mark.filterwarnings("ignore::RuntimeWarning")
@pytest.mark.parametrize("option", ["initial_velocity", "initial_angular_velocity"])
def test_absurd_initial_twist_is_refused_or_stays_in_bounds(
    env_id: str, make_env: MakeEnv, option: str
) -> None:
    """Either reset refuses the state, or the episode ends with in-bounds, finite outputs."""
    env = make_env(env_id)
    env.reset(seed=SEED)
    try:
        obs, _ = env.reset(seed=SEED, options={option: [1e300, 0.0, 0.0]})
    except ValueError:
        return
    assert env.observation_space.contains(obs)
    obs, reward, terminated, _, info = env.step(np.zeros(env.action_space.shape, np.float32))
    assert env.observation_space.contains(obs), f"observation {obs}"
    assert math.isfinite(reward)
    assert terminated and info["termination"] == "divergence"


def test_dt_is_the_control_step(env_id: str, make_env: MakeEnv) -> None:
    env = make_env(env_id)
    unwrapped = env.unwrapped
    assert isinstance(getattr(type(unwrapped), "dt", None), property)
    assert unwrapped.dt == unwrapped.model.control_dt
    slow = make_env(env_id, control_dt=0.02, physics_dt=0.002)
    assert slow.unwrapped.dt == slow.unwrapped.model.control_dt == 0.02
    assert slow.unwrapped.model.physics_dt == 0.002


def test_time_is_step_count_times_control_dt(env_id: str, make_env: MakeEnv) -> None:
    env = make_env(env_id)
    base = env.unwrapped
    _, info = env.reset(seed=SEED)
    assert info["time"] == 0.0
    for k in range(1, 31):
        _, _, terminated, _, info = env.step(base.hold_action())
        assert info["time"] == base.time == k * base.dt  # exact: a product, not a running sum
        if terminated:
            break


def test_render_fps_follows_the_control_rate(env_id: str, make_env: MakeEnv) -> None:
    env = make_env(env_id)
    assert env.unwrapped.metadata["render_fps"] == round(1.0 / env.unwrapped.dt)
    slow = make_env(env_id, control_dt=0.02, physics_dt=0.002)
    assert slow.unwrapped.metadata["render_fps"] == 50


def test_pickles_by_keyword(env_id: str, make_env: MakeEnv) -> None:
    env = make_env(env_id, scenario="noise")
    state = env.unwrapped.__getstate__()
    assert state["_ezpickle_args"] == () and state["_ezpickle_kwargs"]["scenario"] == "noise"


# ------------------------------------------------------------------------ model and scenarios
def test_model_satisfies_the_nominal_model_protocol(env_id: str, make_env: MakeEnv) -> None:
    model = make_env(env_id).unwrapped.model
    assert isinstance(model, NominalModel)
    assert model.substeps * model.physics_dt == pytest.approx(model.control_dt, rel=1e-12)
    assert model.gravity == STANDARD_GRAVITY  # one gravity for the whole package
    limits = np.asarray(model.effort_limits)
    assert limits.shape == (6,) and np.all(limits > 0) and np.all(np.isfinite(limits))
    assert model.effort_unit in ("N", "N m", "V", "mA")  # forces, torques, valve voltages, currents
    assert np.all(np.isfinite(model.home))


def test_zero_action_terminates_early(env_id: str, make_env: MakeEnv) -> None:
    env = make_env(env_id)
    if getattr(env.unwrapped, "zero_action_is_stable", False):
        pytest.skip("a passive structure holds this env's load: see test_zero_action_is_passively_stable")
    env.reset(seed=SEED)
    zero = np.zeros(env.action_space.shape, dtype=env.action_space.dtype)
    steps, terminated, truncated = 0, False, False
    while not (terminated or truncated):
        _, _, terminated, truncated, info = env.step(zero)
        steps += 1
    assert terminated and not truncated, f"ended at step {steps}: {terminated=}, {truncated=}"
    assert steps < env.spec.max_episode_steps  # measured: 25 steps
    # The unpowered platform falls until a leg runs out of stroke or the error grows too big.
    assert info["termination"] in {"stroke_limit", "divergence"}


def test_zero_action_is_passively_stable(env_id: str, make_env: MakeEnv) -> None:
    """Envs that declare ``zero_action_is_stable`` (springs carry the load) run a whole episode."""
    env = make_env(env_id)
    if not getattr(env.unwrapped, "zero_action_is_stable", False):
        pytest.skip("the unpowered system falls: see test_zero_action_terminates_early")
    env.reset(seed=SEED)
    zero = np.zeros(env.action_space.shape, dtype=env.action_space.dtype)
    for _ in range(env.spec.max_episode_steps):
        _, _, terminated, truncated, info = env.step(zero)
        assert not terminated, info.get("termination")
        if truncated:
            break
    assert truncated


def _leg_pd_action(model: Any, obs: np.ndarray, layout: dict[str, slice]) -> np.ndarray:
    """Leg-length PD with gravity and reference-rate feed-forward, from a leg_lengths observation."""
    position = obs[layout["reference_position"]].astype(float)
    rotation = rpy_to_matrix(*obs[layout["reference_rpy"]].astype(float))
    twist = np.concatenate(
        (obs[layout["reference_velocity"]], obs[layout["reference_angular_velocity"]])
    ).astype(float)
    geometry = model.geometry
    desired_lengths = geometry.leg_lengths(position, rotation)
    desired_rates = geometry.jacobian(position, rotation) @ twist
    lengths = obs[layout["leg_lengths"]].astype(float)
    rates = obs[layout["leg_rates"]].astype(float)
    # About 10 Hz, damping 0.7, for the ~40 kg each leg carries.
    force = (
        model.gravity_leg_forces(position, rotation)
        + 1.6e5 * (desired_lengths - lengths)
        + 3.5e3 * (desired_rates - rates)
    )
    return np.clip(force / model.force_limit, -1.0, 1.0).astype(np.float32)


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_good_controller_is_truncated_at_max_episode_steps(
    env_id: str, make_env: MakeEnv, scenario: str
) -> None:
    _stewart_model(make_env(env_id))
    try:
        env = make_env(env_id, scenario=scenario, observation="leg_lengths")
    except ConfigurationError:
        pytest.skip("no leg_lengths observation mode (the cueing env's actions are poses)")
    model = _stewart_model(env)
    if model.effort_unit != "N":  # a valve-driven leg: its own test drives it with its baselines
        pytest.skip("the leg PD commands forces; this platform's legs take valve commands")
    layout = env.unwrapped.observation_layout
    obs, _ = env.reset(seed=SEED)
    for k in range(env.spec.max_episode_steps):
        obs, _, terminated, truncated, info = env.step(_leg_pd_action(model, obs, layout))
        assert not terminated, f"step {k}: {info['termination']}"
        assert info["termination"] is None
        assert env.observation_space.contains(obs), f"step {k}: observation out of bounds"
        if truncated:
            break
    assert truncated and k + 1 == env.spec.max_episode_steps == 1000
