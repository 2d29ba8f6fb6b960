"""The interval estimates against closed forms and independent computations."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import stats

from stewart_gym.statistics import (
    Interval,
    iqm,
    iqm_interval,
    mean_interval,
    probability_of_improvement,
)
from stewart_gym.validation import ConfigurationError


def test_the_mean_interval_of_a_normal_sample_matches_the_t_interval() -> None:
    """On 60 normal values the percentile bootstrap and Student's t interval agree within 12 %
    of their half-width (the bootstrap is a little narrower: it uses the sample's n, not n-1)."""
    values = np.random.default_rng(4).normal(3.0, 2.0, 60)
    interval = mean_interval(values)
    t_half = stats.t.ppf(0.975, 59) * values.std(ddof=1) / np.sqrt(60)
    assert interval.estimate == pytest.approx(values.mean())
    assert interval.low < values.mean() < interval.high
    assert (interval.high - interval.low) / 2 == pytest.approx(t_half, rel=0.12)


def test_the_mean_interval_covers_the_true_mean_about_95_times_in_100() -> None:
    rng = np.random.default_rng(11)
    covered = sum((i := mean_interval(rng.exponential(1.0, 30))).low <= 1.0 <= i.high for _ in range(300))
    # the percentile bootstrap under-covers a skewed mean at n = 30 (about 92 %)
    assert 0.88 <= covered / 300 <= 0.97


def test_a_single_or_constant_sample_has_a_point_interval_and_bad_values_are_refused() -> None:
    assert mean_interval([2.5]) == Interval(2.5, 2.5, 2.5)
    assert mean_interval([1.0, 1.0, 1.0]) == Interval(1.0, 1.0, 1.0)
    with pytest.raises(ConfigurationError, match="values"):
        mean_interval([])
    with pytest.raises(ConfigurationError, match="finite"):
        mean_interval([1.0, float("nan")])


def test_iqm_is_the_mean_of_the_middle_half() -> None:
    assert iqm(np.arange(1.0, 9.0)) == pytest.approx(4.5)  # (3 + 4 + 5 + 6) / 4
    assert iqm([0.0, 1.0, 2.0, 3.0, 1000.0, -1000.0, 1.5, 2.5]) == pytest.approx(1.75)


def test_the_iqm_interval_resamples_the_episodes_and_the_seeds_within_them() -> None:
    # every seed alike on every episode: a point interval
    flat = np.ones((5, 10))
    assert iqm_interval(flat).low == iqm_interval(flat).high == 1.0
    # seeds alike, episodes differing: the episodes' spread remains (one run is a baseline)
    same = np.tile(np.linspace(1.0, 2.0, 10), (5, 1))
    alike, single = iqm_interval(same), iqm_interval(same[:1])
    assert alike.low < alike.estimate < alike.high and (alike.low, alike.high) == pytest.approx(
        (single.low, single.high), abs=0.05
    )
    # episodes alike, seeds differing: the seeds' spread
    runs = np.array([[1.0] * 10, [1.0] * 10, [1.0] * 10, [2.0] * 10, [2.0] * 10])
    interval = iqm_interval(runs)
    assert interval.estimate == pytest.approx(iqm(runs))
    assert 1.0 <= interval.low < interval.estimate < interval.high <= 2.0
    # a baseline's cell: the bootstrap of the IQM over episodes covers the IQM of a new sample
    rng = np.random.default_rng(7)
    cover = 0
    for _ in range(100):
        sample = rng.lognormal(0.0, 0.5, size=(1, 40))
        interval = iqm_interval(sample)
        cover += (
            interval.low <= float(stats.trim_mean(rng.lognormal(0.0, 0.5, 200_000), 0.25)) <= interval.high
        )
    assert cover >= 85
    with pytest.raises(ConfigurationError, match="seeds x episodes"):
        iqm_interval([1.0, 2.0])


def test_probability_of_improvement_is_the_mann_whitney_statistic_per_task() -> None:
    rng = np.random.default_rng(2)
    candidate, reference = rng.normal(0.0, 1.0, (5, 1)), rng.normal(0.5, 1.0, (3, 1))
    u = stats.mannwhitneyu(reference[:, 0], candidate[:, 0]).statistic  # reference > candidate
    assert probability_of_improvement(candidate, reference) == pytest.approx(u / 15.0)
    assert probability_of_improvement(np.zeros((5, 4)), np.ones((1, 4))) == 1.0
    assert probability_of_improvement(np.ones((5, 4)), np.ones((1, 4))) == 0.5
    with pytest.raises(ConfigurationError, match="same episodes"):
        probability_of_improvement(np.ones((5, 4)), np.ones((1, 3)))


def test_intervals_separate_only_when_they_do_not_overlap() -> None:
    assert Interval(1.0, 0.9, 1.1).separates_below(Interval(1.3, 1.2, 1.4))
    assert not Interval(1.0, 0.9, 1.25).separates_below(Interval(1.3, 1.2, 1.4))
