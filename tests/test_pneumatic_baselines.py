"""Seed 002's controllers on StewartPneumatic-v0: the gains, the paper's three phases with
numbers, and where this simulator disagrees with the paper.

Seed 002 (§5, Figs. 4-6) claims: phase I both controllers track with zero steady-state error;
phase II (a unit impulse) feedback linearization goes unstable while sliding mode recovers;
phase III (cylinder mass +10 %) feedback linearization goes unstable while sliding mode tracks.
Here the plant is richer than the controllers' model (orifice flow, adiabatic chambers, spool
lag, Coulomb friction), and what it does is asserted below: both recover from the impulse at
0.2 s and at 0.5 s, and neither goes unstable under +10 % mass; the mass error costs fl a
steady offset several times its nominal error, and smc less. Exact linearization with stable
poles degrades but stays stable under a 10 % error: the paper's instability is not reproduced.
"""

from __future__ import annotations

import functools

import gymnasium as gym
import numpy as np
import pytest

import baselines
import stewart_gym  # noqa: F401
from baselines.platform_state import read_platform_state
from baselines.pneumatic_control import leg_reference, third_order_gains
from stewart_gym.evaluation import run_episode
from stewart_gym.validation import ConfigurationError

ENV_ID = "stewart_gym/StewartPneumatic-v0"


def test_third_order_gains_place_the_poles() -> None:
    k1, k2, k3, placed = third_order_gains((-12.0, -12.0, -12.0))
    assert (k1, k2, k3) == pytest.approx((36.0, 432.0, 1728.0))
    np.testing.assert_allclose(np.sort(placed.real), [-12.0] * 3, atol=1e-3)
    k1, k2, k3, placed = third_order_gains((-5.0, -10.0, -20.0))
    # (s + 5)(s + 10)(s + 20) = s³ + 35 s² + 350 s + 1000, by hand
    assert (k1, k2, k3) == pytest.approx((35.0, 350.0, 1000.0), rel=1e-9)
    np.testing.assert_allclose(np.sort(placed.real), [-20.0, -10.0, -5.0], rtol=1e-9)
    # the gains place those poles on the error equation itself, not only on python-control's A - BK
    np.testing.assert_allclose(np.sort(np.roots([1.0, k1, k2, k3]).real), [-20.0, -10.0, -5.0], rtol=1e-9)
    with pytest.raises(ConfigurationError, match="poles"):
        third_order_gains((-1.0, 2.0, -3.0))


def test_the_force_baselines_do_not_claim_the_valve_env() -> None:
    assert baselines.baselines_for(ENV_ID) == ["zero", "joint_pid", "fl", "smc"]
    with pytest.raises(ConfigurationError, match="commands N"):
        baselines.make("fl_lqr", gym.make(ENV_ID))


def test_leg_reference_derivatives_against_finite_differences_of_the_reference() -> None:
    """d_ref, ḋ_ref, d̈_ref from the one observation equal the finite differences of the
    reference's inverse kinematics along the episode."""
    env = gym.make(ENV_ID)
    base = env.unwrapped
    obs, _ = env.reset(seed=0)
    model, layout, dt = base.model, base.observation_layout, base.dt
    samples = []
    for _ in range(60):
        samples.append(leg_reference(model, read_platform_state(obs.astype(float), layout, model, {})))
        obs, *_ = env.step(np.zeros(6, dtype=np.float32))
    lengths = np.array([s.lengths for s in samples])
    k = 30
    np.testing.assert_allclose(samples[k].rates, (lengths[k + 1] - lengths[k - 1]) / (2 * dt), atol=2e-5)
    second = (lengths[k + 1] - 2 * lengths[k] + lengths[k - 1]) / dt**2
    np.testing.assert_allclose(samples[k].accelerations, second, atol=2e-3)
    env.close()


@functools.cache
def _phase(policy: str, scenario: str, impulse_time: float | None = None) -> dict[str, float]:
    """One 10 s episode on the circle: RMS and last-second RMS position error (mm), failure."""
    kwargs: dict[str, object] = {"scenario": scenario}
    if impulse_time is not None:  # both events at one time: one impulse of the default 60 N s
        kwargs["impulse_times"] = (impulse_time, impulse_time)
        kwargs["impulse"] = 30.0
    env = gym.make(ENV_ID, **kwargs)
    episode = run_episode(env, baselines.make(policy, env), seed=0)
    env.close()
    e = np.linalg.norm(episode.trajectory.stack("position_error"), axis=1) * 1000
    return {
        "rmse": float(np.sqrt(np.mean(e**2))),
        "final": float(np.sqrt(np.mean(e[-100:] ** 2))),
        "peak": float(e.max()),
        "failed": float(episode.termination is not None),
    }


def test_phase_one_both_track() -> None:
    """Phase I: both track the 10 s circle without failing; smc to 2.3 mm RMS and fl to 4.5 mm
    (neither zero: the controllers' linear valve model is not the plant)."""
    fl, smc = _phase("fl", "nominal"), _phase("smc", "nominal")
    assert not fl["failed"] and not smc["failed"]
    assert fl["rmse"] < 6.0 and smc["rmse"] < 3.0
    assert smc["rmse"] < fl["rmse"]


@pytest.mark.parametrize("impulse_time", [0.2, 0.5])
def test_phase_two_both_recover_from_the_impulse_at_either_time(impulse_time: float) -> None:
    """Phase II, one 60 N s impulse at either of the paper's times: it costs a transient (a peak
    10 mm above the nominal error at least), and both controllers are back at their nominal
    error in the last second: fl does not go unstable, contrary to seed 002."""
    for policy in ("fl", "smc"):
        hit, calm = _phase(policy, "disturbance", impulse_time), _phase(policy, "nominal")
        assert not hit["failed"]
        assert hit["peak"] > calm["peak"] + 10.0
        assert hit["final"] == pytest.approx(calm["final"], rel=0.05)


def test_phase_three_heavier_moving_mass_costs_both_an_offset_smc_stays_ahead_and_neither_fails() -> None:
    """Phase III (+10 % payload and pistons): neither goes unstable, contrary to seed 002's fl.
    Both errors grow more than fourfold into an offset that stays (fl's model's leg acceleration
    is off by the mass error; smc's boundary layer lets the same error through). Relative to its
    own nominal error smc degrades more (5.7x against 4.5x here), but from half fl's error, so it
    stays the more accurate by a fifth at least: the paper's claim holds in absolute error only."""
    fl, smc = _phase("fl", "uncertainty"), _phase("smc", "uncertainty")
    fl_nominal, smc_nominal = _phase("fl", "nominal"), _phase("smc", "nominal")
    assert not fl["failed"] and not smc["failed"]
    fl_growth, smc_growth = fl["rmse"] / fl_nominal["rmse"], smc["rmse"] / smc_nominal["rmse"]
    assert fl_growth > 4.0 and smc_growth > 4.0
    assert smc_growth > fl_growth  # smc degrades more relative to itself
    assert smc["rmse"] < 0.8 * fl["rmse"]  # and stays ahead in absolute error
    assert fl["final"] > 3.0 * fl_nominal["final"]  # an offset that stays, not a transient
    assert smc["final"] > 3.0 * smc_nominal["final"]


def test_conventional_leg_pid_tracks_but_far_behind_the_model_based_controllers() -> None:
    zero, pid, smc = _phase("zero", "nominal"), _phase("joint_pid", "nominal"), _phase("smc", "nominal")
    assert not pid["failed"]
    assert pid["rmse"] < 0.2 * zero["rmse"]
    assert pid["rmse"] > 3.0 * smc["rmse"]


@pytest.mark.parametrize("scenario", ["nominal", "disturbance", "uncertainty", "noise"])
def test_smc_keeps_the_output_feedback_platform_alive(scenario: str) -> None:
    """What the contract suite's force-leg PD checks on force legs: from the leg sensors alone
    (``observation="leg_lengths"``) smc runs the whole episode in every scenario with the
    observation inside its space."""
    env = gym.make(ENV_ID, scenario=scenario, observation="leg_lengths")
    controller = baselines.make("smc", env)
    obs, _ = env.reset(seed=0)
    for k in range(1000):
        action, _ = controller.predict(obs)
        obs, _, terminated, truncated, info = env.step(action)
        assert not terminated, f"step {k}: {info['termination']}"
        assert env.observation_space.contains(obs)
    assert truncated
    env.close()
