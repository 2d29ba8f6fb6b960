"""Interval estimates for tables a paper can quote: bootstrap confidence intervals over episodes,
the interquartile mean over training seeds x episodes with a stratified bootstrap interval, and
the probability of improvement (Agarwal et al. 2021, "Deep RL at the edge of the statistical
precipice", the rliable library's estimators).

The resampling is scipy's (``scipy.stats.bootstrap``, percentile intervals) or numpy's with a fixed
generator, so every interval is reproducible. scipy rather than rliable: scipy is already a
dependency of the package, and rliable brings ``arch`` and pandas for estimators that fit on a
page here. Every function takes the values as arrays and returns plain floats.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy import stats

from stewart_gym.validation import ConfigurationError

#: resamples of every bootstrap; 2000 keeps a 95 % interval's ends within about 1 % of their
#: limit values on the sample sizes of the tables (20-50 episodes)
RESAMPLES = 2000
#: the seed of the resampling generator: the same data give the same interval
BOOTSTRAP_SEED = 0


@dataclass(frozen=True)
class Interval:
    """A point estimate with its confidence interval ``[low, high]``."""

    estimate: float
    low: float
    high: float

    def separates_below(self, other: Interval) -> bool:
        """True when this interval lies wholly below ``other`` (lower is better: it wins)."""
        return self.high < other.low

    def as_list(self) -> list[float]:
        return [self.low, self.high]


def _values(
    values: Sequence[float] | Sequence[Sequence[float]] | np.ndarray, name: str = "values"
) -> np.ndarray:
    array = np.asarray(values, dtype=float)
    if array.size == 0:
        raise ConfigurationError(f"{name} must hold at least one value")
    if not np.all(np.isfinite(array)):
        raise ConfigurationError(f"{name} must be finite, got {array.tolist()}")
    return array


def mean_interval(values: Sequence[float] | np.ndarray, confidence: float = 0.95) -> Interval:
    """The mean of ``values`` (one per episode) with its percentile-bootstrap interval.

    With a single value, or values that all agree, the interval is the point itself: there is
    no spread to resample (the paper protocol's deterministic episodes)."""
    array = _values(values)
    mean = float(array.mean())
    if array.size < 2 or np.ptp(array) <= 1e-12 * max(abs(mean), 1e-300):
        return Interval(mean, mean, mean)
    result = stats.bootstrap(
        (array,),
        np.mean,
        confidence_level=confidence,
        n_resamples=RESAMPLES,
        method="percentile",
        random_state=np.random.default_rng(BOOTSTRAP_SEED),
    )
    low, high = result.confidence_interval
    return Interval(mean, float(low), float(high))


def iqm(values: Sequence[float] | np.ndarray) -> float:
    """The interquartile mean: the mean of the middle 50 % of the values (rliable's ``IQM``)."""
    return float(stats.trim_mean(_values(values).ravel(), 0.25))


def iqm_interval(scores: Sequence[Sequence[float]] | np.ndarray, confidence: float = 0.95) -> Interval:
    """The IQM of ``scores[seed][episode]`` with a two-level bootstrap interval.

    The test episodes are a sample of the env's test distribution and the training seeds a
    sample of the training runs, so the bootstrap resamples both: the episodes (shared by every
    seed: a resampled episode keeps all its seeds' values), then the seeds within each resampled
    episode (rliable's stratified bootstrap, episodes as strata). One run (a deterministic
    baseline) reduces it to the bootstrap of the IQM over episodes, so that a baseline's cell and
    an agent's compare like with like."""
    matrix = _values(scores, "scores")
    if matrix.ndim != 2:
        raise ConfigurationError(f"scores must be seeds x episodes, got shape {matrix.shape}")
    point = iqm(matrix)
    seeds, episodes = matrix.shape
    if seeds * episodes < 2 or np.ptp(matrix) <= 1e-12 * max(abs(point), 1e-300):
        return Interval(point, point, point)
    rng = np.random.default_rng(BOOTSTRAP_SEED)
    tasks = rng.integers(0, episodes, size=(RESAMPLES, 1, episodes))
    runs = rng.integers(0, seeds, size=(RESAMPLES, seeds, episodes))
    resampled = matrix[runs, tasks]
    estimates = stats.trim_mean(resampled.reshape(RESAMPLES, -1), 0.25, axis=1)
    alpha = (1.0 - confidence) / 2.0
    low, high = np.quantile(estimates, [alpha, 1.0 - alpha])
    return Interval(point, float(low), float(high))


def probability_of_improvement(
    candidate: Sequence[Sequence[float]] | np.ndarray,
    reference: Sequence[Sequence[float]] | np.ndarray,
) -> float:
    """P(candidate < reference) for a lower-is-better metric, averaged over tasks (rliable's
    probability of improvement: a Mann-Whitney statistic per task, ties counting one half).

    ``candidate`` is ``[seed][episode]`` and ``reference`` ``[run][episode]`` on the same
    episodes (a deterministic baseline has one run)."""
    x, y = _values(candidate, "candidate"), _values(reference, "reference")
    if x.ndim != 2 or y.ndim != 2 or x.shape[1] != y.shape[1]:
        raise ConfigurationError(
            f"candidate and reference must be runs x the same episodes, got {x.shape} and {y.shape}"
        )
    better = (x[:, None, :] < y[None, :, :]).mean(axis=(0, 1))
    ties = (x[:, None, :] == y[None, :, :]).mean(axis=(0, 1))
    return float(np.mean(better + 0.5 * ties))
