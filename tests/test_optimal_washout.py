"""Properties of the optimal washout (NOTES-actuators-cueing §3.3): stable design, zero DC
displacement, steady nose-up tilt for sustained surge, the R_d trade-off, the workspace."""

from __future__ import annotations

import math

import control
import numpy as np
import pytest

from baselines.optimal_washout import DEFAULT_WEIGHTS, OptimalWashout
from baselines.optimal_washout_design import (
    CHANNELS,
    ChannelWeights,
    design_channel,
    sensation_error_covariance,
)
from stewart_gym.models.nominal import STANDARD_GRAVITY as G
from stewart_gym.models.vestibular import VestibularFilterBank
from stewart_gym.tasks.cueing_frames import WORKSPACE_POSITION, WORKSPACE_RPY
from stewart_gym.validation import ConfigurationError

DT = 0.01


def _run(washout: OptimalWashout, axis: int, amplitude: float, duration: float, total: float = 30.0):
    """Vehicle specific force ``amplitude`` on ``axis`` for ``duration`` s; commands (position, rpy)."""
    washout.reset()
    n = round(total / DT)
    pos, rpy = np.zeros((n, 3)), np.zeros((n, 3))
    for k in range(n):
        f = np.array([0.0, 0.0, G])
        f[axis] += amplitude if k * DT < duration else 0.0
        command = washout.step(f, np.zeros(3))
        pos[k], rpy[k] = command.position, command.rpy
    return pos, rpy


def _surge_sensation_error_rms(
    washout: OptimalWashout, amplitude: float = 1.0, duration: float = 4.0
) -> float:
    """RMS perceived surge specific-force error, vehicle minus simulator, on a surge step.

    The simulator's specific force is the command's acceleration (second difference) plus the
    tilt through gravity, ``f_x = a_x - g sin θ``; its pitch rate the difference of θ."""
    pos, rpy = _run(washout, 0, amplitude, duration)
    x = np.concatenate([[0.0, 0.0], pos[:, 0]])
    theta = np.concatenate([[0.0], rpy[:, 1]])
    acc = np.diff(x, 2) / DT**2  # acc[k - 1]: over the step ending at sample k
    vehicle, simulator = VestibularFilterBank(dt=DT), VestibularFilterBank(dt=DT)
    err = []
    for k in range(1, len(theta)):
        f_v = np.array([amplitude if (k - 1) * DT < duration else 0.0, 0.0, G])
        pv, _ = vehicle.step(f_v, np.zeros(3))
        f_s = np.array([acc[k - 1] - G * math.sin(theta[k]), 0.0, G * math.cos(theta[k])])
        ps, _ = simulator.step(f_s, [0.0, (theta[k] - theta[k - 1]) / DT, 0.0])
        err.append(pv[0] - ps[0])
    return float(np.sqrt(np.mean(np.square(err))))


@pytest.mark.parametrize("channel", sorted(CHANNELS))
def test_design_is_stable_and_washes_out(channel: str) -> None:
    design = design_channel(channel, DEFAULT_WEIGHTS[channel])
    assert np.max(design.E.real) < 0.0
    assert np.max(np.linalg.eigvals(np.asarray(design.filter.A)).real) < 0.0
    dc = np.atleast_2d(control.dcgain(design.filter))
    names = design.output_names
    zero_at_dc = ("position", "velocity") if "position" in names else ("angle",)
    for state in zero_at_dc:
        if state in names:
            np.testing.assert_allclose(dc[names.index(state)], 0.0, atol=1e-9)


def test_sustained_surge_gives_steady_nose_up_tilt() -> None:
    design = design_channel("surge_pitch", DEFAULT_WEIGHTS["surge_pitch"])
    dc = np.atleast_2d(control.dcgain(design.filter))
    tilt_per_unit = dc[design.output_names.index("angle"), 0]
    assert tilt_per_unit < 0.0  # nose up for f_x > 0 (cueing_frames: θ = -asin(f_x/g))
    assert tilt_per_unit == pytest.approx(-0.0517, abs=5e-4)  # documented: half of -asin(1/g)/1
    assert tilt_per_unit / -math.asin(1.0 / G) == pytest.approx(0.507, abs=0.01)
    pos, rpy = _run(OptimalWashout(DT), 0, 1.0, 1e9, total=60.0)
    assert rpy[-1, 1] == pytest.approx(tilt_per_unit, abs=1e-3)
    assert abs(pos[-1, 0]) < 1e-3


def test_sway_mirrors_surge_with_roll_sign() -> None:
    washout = OptimalWashout(DT)
    _, rpy_x = _run(washout, 0, 1.0, 1e9, total=40.0)
    _, rpy_y = _run(washout, 1, 1.0, 1e9, total=40.0)
    assert rpy_y[-1, 0] > 0.0  # φ = asin(f_y / g): a leftward f_y rolls right side down
    assert rpy_y[-1, 0] == pytest.approx(-rpy_x[-1, 1], rel=1e-3)  # roll and pitch canals differ


@pytest.mark.parametrize(("amplitude", "duration"), [(1.0, 4.0), (-3.0, 2.0)])
def test_command_stays_in_workspace(amplitude: float, duration: float) -> None:
    washout = OptimalWashout(DT)
    for axis in (0, 1):
        pos, rpy = _run(washout, axis, amplitude, duration)
        assert np.all(np.abs(pos) <= WORKSPACE_POSITION)
        assert np.all(np.abs(rpy) <= WORKSPACE_RPY)
    pos, _ = _run(washout, 0, -3.0, 2.0)
    assert np.abs(pos[:, 0]).max() == pytest.approx(0.177, abs=0.005)  # documented peak


def test_heave_and_yaw_stay_in_workspace_and_return() -> None:
    washout = OptimalWashout(DT)
    pos, _ = _run(washout, 2, 1.0, 4.0)
    assert np.abs(pos[:, 2]).max() <= WORKSPACE_POSITION[2]
    assert abs(pos[-1, 2]) < 1e-3
    washout.reset()
    rpy = np.array(
        [washout.step([0, 0, G], [0, 0, math.radians(10.0) * (k * DT < 4.0)]).rpy for k in range(3000)]
    )
    assert np.abs(rpy[:, 2]).max() <= WORKSPACE_RPY[2]
    assert rpy[np.abs(rpy[:, 2]).argmax(), 2] > 0.0
    assert abs(rpy[-1, 2]) < math.radians(0.1)


def test_raising_rd_trades_displacement_for_sensation_error() -> None:
    """R_d on the displacement states (∫p, p, v) scaled, the tilt weight kept.

    Strictly monotonic: the peak displacement on the 1 m/s², 4 s surge and the design's stationary
    sensation-error variances (the quantity the LQR trades). The RMS perceived-surge error on
    that one step is nearly flat (0.1049 to 0.1074 m/s² over a factor of 1000 in R_d, with a
    2e-5 dip between factors 1 and 10), so only its ends are compared."""
    factors = (0.1, 0.3, 1.0, 3.0, 10.0, 100.0)
    peaks, variances, step_errors = [], [], []
    for factor in factors:
        weights = DEFAULT_WEIGHTS["surge_pitch"].scaled_platform(factor, (0, 1, 2))
        variances.append(np.diag(sensation_error_covariance(design_channel("surge_pitch", weights))))
        washout = OptimalWashout(DT, {"surge_pitch": weights})
        pos, _ = _run(washout, 0, 1.0, 4.0)
        peaks.append(np.abs(pos[:, 0]).max())
        if factor in (factors[0], factors[-1]):
            step_errors.append(_surge_sensation_error_rms(washout))
    assert np.all(np.diff(peaks) < 0.0), peaks
    assert np.all(np.diff(np.array(variances), axis=0) > 0.0), variances
    assert step_errors[0] < step_errors[1]
    assert peaks[2] == pytest.approx(0.0403, abs=5e-4)  # the default weights
    assert variances[0][0] == pytest.approx(0.2254, abs=1e-3) and variances[-1][0] == pytest.approx(
        0.2438, abs=1e-3
    )


def test_bad_input() -> None:
    with pytest.raises(ConfigurationError):
        OptimalWashout(DT, {"pitch": DEFAULT_WEIGHTS["yaw"]})
    with pytest.raises(ConfigurationError):
        design_channel("yaw", ChannelWeights((1.0, 1.0), (1.0, 1.0), (1.0,)))
    with pytest.raises(ConfigurationError):
        OptimalWashout(DT).step([0.0, 0.0], [0.0, 0.0, 0.0])
