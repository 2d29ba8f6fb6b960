"""Linear isolator model vs closed forms and the seed 003 modal table."""

from __future__ import annotations

import math

import numpy as np
import pytest

from stewart_gym.models.isolator import PAPER_MODES_HZ, IsolatorModel


@pytest.fixture(scope="module")
def model() -> IsolatorModel:
    return IsolatorModel()


def test_modes_match_the_paper_table(model: IsolatorModel) -> None:
    frequencies, _ = model.modes()
    names = model.mode_names()
    assert names == ["bending", "bending", "plunge", "shear", "shear", "torsion"]
    paper = [f for key in ("bending", "plunge", "shear", "torsion") for f in PAPER_MODES_HZ[key]]
    error = (frequencies - np.array(paper)) / np.array(paper)
    assert np.all(np.abs(error[:3]) < 0.05), error  # plunge and bending within 5 % (issue 4)
    assert np.all(np.abs(error[3:]) < 0.005), error  # shear and torsion fitted exactly


def test_plunge_frequency_is_the_closed_form(model: IsolatorModel) -> None:
    # axisymmetric centre of mass: plunge decouples, f = sqrt(k sum n_z^2 / m) / 2 pi
    n = model.leg_directions()
    closed = math.sqrt(model.legs.stiffness * float(np.sum(n[:, 2] ** 2)) / model.payload.mass) / (
        2 * math.pi
    )
    assert model.plunge_frequency() == pytest.approx(closed, rel=1e-9)


def test_transmissibility_low_and_high_frequency_asymptotes(model: IsolatorModel) -> None:
    T = np.abs(model.transmissibility([0.1, 300.0, 600.0], "z"))
    assert T[0] == pytest.approx(1.0, abs=1e-3)
    slope = 20 * math.log10(T[2] / T[1]) / math.log10(2.0)
    assert -40.0 < slope < -30.0  # -40 dB/decade, flattened by the damper's zero near 575 Hz


def test_peak_is_one_over_two_zeta(model: IsolatorModel) -> None:
    f = np.linspace(0.98, 1.02, 801) * model.plunge_frequency()
    peak = np.abs(model.transmissibility(f, "z")).max()
    zeta = model.legs.damping_ratio
    assert peak == pytest.approx(math.sqrt(1 + 4 * zeta**2) / (2 * zeta), rel=0.01)


def test_quasi_static_20g_deformations(model: IsolatorModel) -> None:
    z = model.quasi_static_deformation([0.0, 0.0, 20 * 9.81])
    assert np.allclose(z, z[0]) and -7.5e-3 < z[0] < -6.5e-3  # seed 003 §5.2.2: about 7 mm
    x = model.quasi_static_deformation([20 * 9.81, 0.0, 0.0])
    assert x.max() > 5e-3 and x.min() < -10e-3  # paper: 12 mm / 11 mm (measured 7.8 / 14.8 here)


def test_iff_state_space_agrees_with_frequency_response(model: IsolatorModel) -> None:
    from baselines.force_feedback import force_feedback_tf

    tf = force_feedback_tf(i=-200.0)
    num, den = (np.asarray(c, float).ravel() for c in (tf.num[0][0], tf.den[0][0]))
    poles = model.closed_loop_poles((num, den))
    assert poles.real.max() <= 1e-6
    f = np.linspace(5, 60, 400)
    passive = np.abs(model.transmissibility(f, "z")).max()
    active = np.abs(model.transmissibility(f, "z", feedback=lambda s: np.asarray(tf(s)))).max()
    assert 20 * math.log10(passive / active) > 15.0


def test_bad_input_raises(model: IsolatorModel) -> None:
    with pytest.raises(ValueError, match="axis"):
        model.transmissibility([10.0], "w")
    with pytest.raises(ValueError, match="physics_dt"):
        IsolatorModel(physics_dt=0.0003)
