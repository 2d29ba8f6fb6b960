"""The one Task interface (``stewart_gym.tasks.task.Task``), each task on a hand-made state, without
PyBullet: reward terms in their declared order with the effort included, ``info`` in its declared
keys, termination by the task's own bounds first and then the env's mechanism limit."""

from __future__ import annotations

import math
import subprocess
import sys
from collections.abc import Callable
from types import SimpleNamespace
from typing import Any

import numpy as np
import pytest

from stewart_gym.models.rotations import rpy_to_matrix
from stewart_gym.tasks.isolation import IsolationState, IsolationTask
from stewart_gym.tasks.joint_references import SetPoint
from stewart_gym.tasks.joint_tracking import JointTrackingTask
from stewart_gym.tasks.pose_layouts import LEG_LAYOUT, POSE_LAYOUT
from stewart_gym.tasks.pose_tracking import REGULATION, PoseTrackingTask
from stewart_gym.tasks.references import CircleReference, StepReference
from stewart_gym.tasks.rewards import ActionEffort, DeliveredEffort, two_kernel
from stewart_gym.tasks.task import Task
from stewart_gym.validation import ConfigurationError

HOME = np.array([0.0, 0.0, 0.9])
RNG = np.random.default_rng(0)


def _pose_task(**keywords: Any) -> PoseTrackingTask:
    task = PoseTrackingTask(
        home=HOME,
        reference_names=(REGULATION, "circle"),
        position_kernel=(0.1, 0.001),
        orientation_kernel=(math.radians(10.0), math.radians(0.1)),
        failure_bounds={"position_error": 0.3, "orientation_error": math.radians(30.0)},
        **keywords,
    )
    task.begin_episode({}, RNG)  # the default reference: regulation at home
    return task


def _pose_state(task: PoseTrackingTask, offset: float, gap: float = 0.0, **keywords: Any) -> Any:
    """A platform ``offset`` m above home, tilted 2° in yaw, legs and twist at rest."""
    sensors = {"velocity": np.zeros(3), "angular_velocity": np.zeros(3), "leg_lengths": np.full(6, 1.0)}
    rotation = rpy_to_matrix(0.0, 0.0, math.radians(2.0))
    position = HOME + np.array([0.0, 0.0, offset])
    return task.state_at(0.5, position, rotation, sensors, np.full(6, 100.0), gap, **keywords)


def _joint_task() -> JointTrackingTask:
    task = JointTrackingTask(np.zeros(6), np.array([[-2.0, 2.0]] * 6), 1.0, 10.0)
    task.begin_episode({"reference": SetPoint((0.0,) * 6)}, RNG)
    return task


def _joint_state(task: JointTrackingTask, error: float, rate: float = 0.0) -> Any:
    q, qd = np.array([error, 0.0, 0.0, 0.0, 0.0, 0.0]), np.full(6, rate)
    return task.state_at(0.0, q, qd, q + 0.001, qd)


def _isolation_state(offset: float, gap: float = 0.0) -> IsolationState:
    zero3, zero6 = np.zeros(3), np.zeros(6)
    sensors = SimpleNamespace(
        leg_forces=np.full(6, 34.0),
        leg_deformations=zero6,
        payload_acceleration=np.array([0.3, 0.0, 0.4]),
        base_acceleration=np.array([0.0, 0.0, 1.0]),
        payload_angular_acceleration=zero3,
        payload_angular_velocity=zero3,
        payload_offset=np.array([0.0, 0.0, offset]),
        payload_rotation=np.eye(3),
        actuator_forces=np.full(6, 5.0),
    )
    return IsolationState(sensors, None, gap)  # type: ignore[arg-type]


def _isolation_task() -> IsolationTask:
    task = IsolationTask(excitation="sine", axis="z")
    task.begin_episode({}, RNG)
    return task


#: task name -> (task, a state within the task's bounds, a state past them, an observation of the
#: right size for the first)
CASES: dict[str, Callable[[], tuple[Task[Any], Any, Any, np.ndarray]]] = {
    "pose": lambda: (t := _pose_task(), _pose_state(t, 0.01), _pose_state(t, 0.31), np.zeros(36)),
    "joint": lambda: (t := _joint_task(), _joint_state(t, 0.2), _joint_state(t, 1.2), np.zeros(42)),
    "isolation": lambda: (_isolation_task(), _isolation_state(0.001), _isolation_state(0.06), np.zeros(12)),
}


@pytest.fixture(params=sorted(CASES))
def case(request: pytest.FixtureRequest) -> tuple[Task[Any], Any, Any, np.ndarray]:
    return CASES[request.param]()


def test_every_task_is_a_task_with_its_names(case: tuple[Task[Any], Any, Any, np.ndarray]) -> None:
    task = case[0]
    assert isinstance(task, Task)
    assert task.reward_names[0] == "reward_alive" and task.reward_names[-1] == "reward_effort"
    assert all(name.startswith("reward_") for name in task.reward_names)
    assert task.failure_bounds and set(task.failure_bounds) <= set(task.info_keys)
    assert task.reset_option_names and len(set(task.reset_option_names)) == len(task.reset_option_names)


Case = tuple[Task[Any], Any, Any, np.ndarray]


def test_reward_terms_and_info_follow_the_declared_names(case: Case) -> None:
    task, healthy, _, _ = case
    u = np.array([1.0, -1.0, 0.5, 0.0, 0.0, 0.0])
    terms = task.reward_terms(healthy, u, None)
    assert list(terms) == list(task.reward_names)
    assert all(type(value) is float and math.isfinite(value) for value in terms.values())
    assert terms["reward_alive"] == 1.0 and terms["reward_effort"] < 0.0  # the effort is the task's
    assert task.reward_terms(healthy, np.zeros(6), None)["reward_effort"] == 0.0
    assert list(task.info(healthy)) == list(task.info_keys)


def test_termination_is_the_tasks_bounds_first_then_the_mechanism(
    case: tuple[Task[Any], Any, Any, np.ndarray],
) -> None:
    task, healthy, failing, obs = case
    asked: list[bool] = []

    def stroke() -> str | None:
        asked.append(True)
        return "stroke_limit"

    assert task.termination(healthy, obs, lambda: None) is None
    assert task.termination(healthy, obs, stroke) == "stroke_limit" and asked == [True]
    assert task.termination(failing, obs, stroke) == "divergence"
    assert asked == [True], "the mechanism is not asked once the task's bounds are broken"
    broken = obs.copy()
    broken[3] = math.nan
    assert task.failure(healthy, broken) == "divergence"  # a non-finite observation


def test_a_reward_name_must_start_with_reward() -> None:
    with pytest.raises(TypeError, match="does not start with 'reward_'"):
        type("Bad", (PoseTrackingTask,), {"reward_names": ("reward_alive", "alive")})


def test_pose_task_by_hand() -> None:
    task = _pose_task()
    measured = (HOME + np.array([0.0, 0.0, 0.002]), np.eye(3))
    state = _pose_state(task, 0.005, measured_pose=measured)
    assert state.errors.position_norm == pytest.approx(0.005, abs=1e-15)
    obs = np.full(36, np.nan)
    task.write_observation(obs, POSE_LAYOUT, state)
    assert not np.isnan(obs).any()
    assert np.allclose(obs[POSE_LAYOUT["position_error"]], [0.0, 0.0, 0.002], atol=1e-15)  # sensed
    assert np.array_equal(obs[POSE_LAYOUT["orientation_error"]], np.zeros(3))
    assert np.array_equal(obs[POSE_LAYOUT["leg_lengths"]], np.ones(6))
    assert np.array_equal(obs[POSE_LAYOUT["reference_position"]], HOME)
    legs = np.full(30, np.nan)
    task.write_observation(legs, LEG_LAYOUT, state)  # no pose blocks, no leg rates given
    assert np.isnan(legs[LEG_LAYOUT["leg_rates"]]).all() and not np.isnan(legs[:6]).any()
    u = np.full(6, 0.5)
    terms = task.reward_terms(state, u, None)
    expected = 0.5 * math.exp(-0.05) + 0.5 * math.exp(-5.0)  # of the true error, 5 mm
    assert terms["reward_position"] == pytest.approx(expected, rel=1e-12)
    kernel = two_kernel(math.radians(2.0), *task.orientation_kernel)
    assert terms["reward_orientation"] == pytest.approx(kernel, rel=1e-12)
    assert terms["reward_effort"] == -0.05 * 1.5 / 6.0
    info = task.info(state)
    assert info["position"][2] == pytest.approx(0.905) and info["rpy"][2] == pytest.approx(math.radians(2.0))


def test_pose_task_scores_a_diverged_non_finite_error_as_a_unit_error() -> None:
    task = _pose_task()
    state = _pose_state(task, math.nan)
    assert task.failure(state, np.zeros(36)) is None  # a NaN norm is past no bound ...
    assert task.failure(state, np.full(36, math.nan)) == "divergence"  # ... its observation is
    diverged = task.reward_terms(state, np.zeros(6), "divergence")
    assert diverged["reward_position"] == two_kernel(1.0, *task.position_kernel) > 0.0
    assert task.reward_terms(state, np.zeros(6), None)["reward_position"] == 0.0


def test_pose_task_effort_on_delivered_torques() -> None:
    task = _pose_task(effort=DeliveredEffort(0.05, 0.2))
    state = _pose_state(task, 0.0)  # efforts of 100 N m each
    assert task.reward_terms(state, np.zeros(6), None)["reward_effort"] == -0.05 * 60000.0 / (6 * 0.2**2)
    assert ActionEffort(0.05)(np.ones(6), np.zeros(6)) == -0.05 * 6.0 / 6  # mean(u²) = 1


def test_pose_task_begins_its_episode_on_the_option_or_the_default() -> None:
    task = _pose_task(default_reference="circle", reference_sizes={"circle": {"radius": 0.02}})
    assert isinstance(task.reference, CircleReference) and task.reference.radius == 0.02
    given = StepReference(HOME + 0.01)
    task.begin_episode({"reference": given}, RNG)
    assert task.reference is given
    with pytest.raises(ConfigurationError, match="reference must be one of"):
        task.begin_episode({"reference": "sine"}, RNG)


def test_joint_task_info_and_observation() -> None:
    task = _joint_task()
    state = _joint_state(task, 0.2)
    info = task.info(state)
    assert np.array_equal(info["joint_error"], [0.2, 0, 0, 0, 0, 0])
    assert np.allclose(info["measured_joint_positions"], [0.201, 0.001, 0.001, 0.001, 0.001, 0.001])
    assert task.failure(_joint_state(task, 0.0, rate=10.5), np.zeros(42)) == "divergence"


def test_isolation_task_info_reports_the_actuator_forces() -> None:
    task = _isolation_task()
    info = task.info(_isolation_state(0.0, gap=1e-5))
    assert np.array_equal(info["leg_forces"], np.full(6, 5.0))
    assert np.array_equal(info["sensor_forces"], np.full(6, 34.0))
    assert np.array_equal(info["isolation_accelerations"], [0.3, 0.0, 0.4, 0.0, 0.0, 1.0])
    assert info["loop_closure_gap"] == 1e-5
    terms = task.reward_terms(_isolation_state(0.0), np.zeros(6), None)
    assert terms["reward_linear"] == pytest.approx(two_kernel(0.5, *task.linear_kernel), rel=1e-12)
    assert task.failure(_isolation_state(0.0, gap=math.nan), np.zeros(12)) == "divergence"


def test_the_tasks_import_without_pybullet() -> None:
    code = (
        "import sys; import stewart_gym.tasks.task, stewart_gym.tasks.pose_tracking, "
        "stewart_gym.tasks.joint_tracking, stewart_gym.tasks.isolation; "
        "print('pybullet' in sys.modules)"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert result.stdout.strip() == "False"
