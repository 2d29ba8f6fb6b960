"""The package's one validation module, its exception, and the CLI's exit-code rule."""

from __future__ import annotations

import ast
import math
import pathlib
import re
import subprocess
import sys
import types
from typing import Any

import gymnasium as gym
import numpy as np
import pytest

import stewart_gym
from stewart_gym import cli
from stewart_gym.models.isolator import IsolatorModel
from stewart_gym.models.platform_model import LegMassProperties
from stewart_gym.models.puma560 import Puma560Model
from stewart_gym.models.servo_platform_model import ServoPlatformModel
from stewart_gym.models.servo_spec import ServoSpec
from stewart_gym.tasks.excitation import make_excitation
from stewart_gym.tasks.references import CircleReference
from stewart_gym.validation import (
    ConfigurationError,
    finite,
    finite_vector,
    non_negative,
    of_type,
    one_of,
    positive,
    step_ratio,
)

PACKAGE = pathlib.Path(stewart_gym.__file__).parent


def test_configuration_error_is_a_value_error() -> None:
    assert issubclass(ConfigurationError, ValueError)


@pytest.mark.parametrize(
    ("check", "args", "message"),
    [
        (finite, ("x", float("nan")), "x must be finite"),
        (finite, ("x", "1.0"), "x must be a real number"),
        (positive, ("gain", 0.0), "gain must be positive"),
        (non_negative, ("noise", -1e-9), "noise must be finite and >= 0"),
        (one_of, ("mode", "c", ("a", "b")), "mode must be one of a, b"),
        (finite_vector, ("q", [1.0, 2.0], 3), "q must be 3 finite values"),
        (step_ratio, (0.01, 0.003), "physics_dt .* must divide control_dt"),
        (step_ratio, (0.001, 0.01), "must divide"),
        (step_ratio, (0.01, -0.001), "physics_dt must be positive"),
        (step_ratio, (1e12, 0.001), "physics steps per control step; at most 10000"),
        (of_type, ("solver_iterations", 2.5, int), "solver_iterations must be an integer, got 2.5"),
        (of_type, ("n", True, int), "n must be an integer"),
        (of_type, ("mass", "1.0", float), "mass must be a finite real number"),
        (of_type, ("mass", 1j, float), "mass must be a finite real number"),
        (of_type, ("mass", float("inf"), float), "mass must be a finite real number"),
        (
            of_type,
            ("stroke", "fast", tuple[float, float]),
            "stroke must be 2 finite real numbers, got 'fast'",
        ),
        (of_type, ("stroke", (1.0, 2.0, 3.0), tuple[float, float]), "stroke must be 2 finite"),
        (of_type, ("render_mode", 1, str | None), "render_mode must be a string or None, got 1"),
        (of_type, ("kwargs", [1], dict[str, float] | None), "kwargs must be a dict or None"),
    ],
)
def test_checks_raise_configuration_error_naming_the_parameter(check, args, message) -> None:
    with pytest.raises(ConfigurationError, match=message):
        check(*args)


def test_of_type_admits_numpy_scalars_lists_and_ints_for_floats() -> None:
    assert of_type("n", np.int64(3), int) == 3 and of_type("x", 2, float) == 2
    assert of_type("x", np.float32(0.5), float | None) == 0.5 and of_type("x", None, float | None) is None
    assert of_type("t", [1, np.float64(2.0)], tuple[float, float]) == [1, 2.0]
    assert of_type("t", np.array([1.0, 2.0, 3.0]), tuple[float, float, float]).shape == (3,)
    assert of_type("d", {"a": 1}, dict[str, Any] | None) == {"a": 1}


def test_checks_return_floats_and_the_step_ratio() -> None:
    assert positive("x", np.float32(2.5)) == 2.5 and isinstance(positive("x", 2), float)
    assert non_negative("x", 0) == 0.0 and one_of("m", "a", ("a",)) == "a"
    assert step_ratio(0.01, 0.001) == 10 and step_ratio(0.001, 0.00025) == 4
    assert finite_vector("v", (1, 2, 3), 3).tolist() == [1.0, 2.0, 3.0]


@pytest.mark.parametrize(
    "build",
    [
        lambda: LegMassProperties(rod_mass=0.0),
        lambda: ServoSpec(stall_torque=-1.0),
        lambda: ServoPlatformModel(control_dt=0.01, physics_dt=0.003),
        lambda: Puma560Model(control_dt=0.01, physics_dt=0.003),
        lambda: IsolatorModel(control_dt=0.001, physics_dt=0.0003),
        lambda: CircleReference(np.zeros(3), radius=-1.0),
        lambda: make_excitation("random", "w"),
    ],
    ids=[
        "leg_masses",
        "servo_spec",
        "servo_model",
        "puma_model",
        "isolator_model",
        "reference",
        "excitation",
    ],
)
def test_models_and_tasks_raise_configuration_error(build) -> None:
    with pytest.raises(ConfigurationError):
        build()


def _imports(path: pathlib.Path) -> set[str]:
    tree = ast.parse(path.read_text())
    names: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module:
            names.add(node.module)
        elif isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
    return names


@pytest.mark.parametrize("path", sorted((PACKAGE / "models").glob("*.py")), ids=lambda p: p.name)
def test_models_import_no_upper_layer(path: pathlib.Path) -> None:
    upper = ("stewart_gym.actuators", "stewart_gym.sim", "stewart_gym.envs", "stewart_gym.tasks", "pybullet")
    assert not [name for name in _imports(path) if name.startswith(upper)]


def test_cli_turns_only_configuration_errors_into_exit_2(monkeypatch, capsys) -> None:
    def fail(error: Exception):
        def func(args):
            raise error

        parser = types.SimpleNamespace(parse_args=lambda argv: types.SimpleNamespace(func=func))
        monkeypatch.setattr(cli, "build_parser", lambda: parser)

    fail(ConfigurationError("gain must be positive"))
    assert cli.main([]) == 2
    assert "stewart-gym: error: gain must be positive" in capsys.readouterr().err
    fail(np.linalg.LinAlgError("Singular matrix"))  # a ValueError, but numerical: not bad input
    with pytest.raises(np.linalg.LinAlgError):
        cli.main([])


def test_cli_numerical_error_exits_1_with_traceback(tmp_path) -> None:
    script = (
        "import sys, numpy as np\n"
        "from stewart_gym import cli\n"
        "def boom(args): raise np.linalg.LinAlgError('Singular matrix')\n"
        "cli.cmd_list = boom\n"
        "sys.exit(cli.main(['list']))\n"
    )
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120)
    assert done.returncode == 1
    assert "Traceback" in done.stderr and "LinAlgError: Singular matrix" in done.stderr


ENV_SOURCES = sorted((PACKAGE / "envs").glob("*.py"))


@pytest.mark.parametrize("path", ENV_SOURCES, ids=lambda p: p.name)
def test_envs_read_no_private_simulator_field_and_branch_on_no_scenario_name(path: pathlib.Path) -> None:
    text = path.read_text()
    assert not re.search(r"\bsim\._[a-z]", text)
    assert not re.search(r"scenario\s*[!=]=", text)


def test_principal_inertia_refuses_what_no_rigid_body_has() -> None:
    from stewart_gym.validation import principal_inertia

    np.testing.assert_array_equal(principal_inertia("inertia", (1.0, 1.0, 2.0)), [1.0, 1.0, 2.0])
    for bad in ((1.0, 1.0, 2.1), (1.0, -1.0, 1.0), (1.0, 1.0), (1.0, math.nan, 1.0)):
        with pytest.raises(ConfigurationError, match="inertia"):
            principal_inertia("inertia", bad)
    for env_id in ("stewart_gym/StewartPosture-v0", "stewart_gym/StewartServo-v0"):
        with pytest.raises(ConfigurationError, match="platform_inertia breaks the triangle"):
            gym.make(env_id, platform_inertia=(1e-4, 1e-4, 3e-4))


def test_vector_option_norm_bound() -> None:
    from stewart_gym.envs.checks import vector_option

    ok = vector_option({"v": [1.0, 1.0, 0.0]}, "v", None, max_norm=1.5)
    np.testing.assert_array_equal(ok, [1.0, 1.0, 0.0])
    with pytest.raises(ConfigurationError, match="'v' must have a norm of at most 1.2"):
        vector_option({"v": [1.0, 1.0, 0.0]}, "v", None, max_norm=1.2)


def test_contains_nan_is_numpys_isnan_on_vectors_with_infinities() -> None:
    """The per-step NaN test (the loop-closure gap, the stroke limit) against ``np.isnan``, on
    vectors holding NaN, +inf and -inf (whose sum is NaN without a NaN among them)."""
    import numpy as np

    from stewart_gym.validation import contains_nan

    rng = np.random.default_rng(0)
    for _ in range(5000):
        values = rng.uniform(0.0, 2.0, 6)
        for k in rng.integers(0, 6, rng.integers(0, 3)):
            values[k] = rng.choice([np.nan, np.inf, -np.inf])
        assert contains_nan(values.tolist()) == bool(np.isnan(values).any())
    assert not contains_nan([math.inf, -math.inf, 1.0]) and contains_nan([1.0, math.nan])


def test_all_finite_is_numpys_isfinite_on_vectors_with_infinities_and_overflow() -> None:
    """The per-step finiteness test (the isolator's divergence check) against ``np.isfinite``,
    NaN and infinities among the entries, and finite entries whose sum overflows."""
    import numpy as np

    from stewart_gym.validation import all_finite

    rng = np.random.default_rng(1)
    for _ in range(5000):
        values = rng.uniform(-2.0, 2.0, 9)
        for k in rng.integers(0, 9, rng.integers(0, 3)):
            values[k] = rng.choice([np.nan, np.inf, -np.inf, 1e308])
        assert all_finite(values.tolist()) == bool(np.isfinite(values).all())
    assert all_finite([1e308, 1e308]) and not all_finite([1.0, math.inf])
