"""The trainer's stable-baselines3 callbacks, one job each, composed with SB3's ``CallbackList``:

- :class:`ActorWarmupCallback`: off-policy algorithms, only the critic learns for the first steps;
- :class:`ProgressCallback`: a progress line on stderr every few seconds;
- :class:`EvaluationCallback`: deterministic episodes on separately seeded envs, the learning curve
  (:class:`EvaluationHistory`, ``evaluations.csv``) and the best agent kept: fewest failures,
  then highest mean return;
- :class:`CheckpointCallback`: a resumable checkpoint every so many steps;
- :class:`InterruptCallback`: Ctrl-C (SIGINT) stops learning at the next step, so the trainer can
  leave a checkpoint; a second Ctrl-C interrupts at once.
"""

from __future__ import annotations

import collections
import signal
import sys
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from types import FrameType
from typing import Any, TextIO

import gymnasium as gym
import numpy as np
from stable_baselines3.common.callbacks import BaseCallback

EVAL_SEED = 1_000_000  # evaluation episodes are seeded apart from training ones
CSV_HEADER = "timesteps,seconds,mean_return,failure_rate,mean_length"


@dataclass(frozen=True)
class Evaluation:
    """One evaluation: after ``timesteps`` env steps and ``seconds`` of training, the mean
    return, failure rate and mean length of its deterministic episodes."""

    timesteps: int
    seconds: float
    mean_return: float
    failure_rate: float
    mean_length: float

    def summary(self) -> dict[str, float]:
        """The metadata's ``"evaluation"`` entry."""
        return {
            "mean_return": self.mean_return,
            "failure_rate": self.failure_rate,
            "mean_length": self.mean_length,
        }

    def beats(self, other: Evaluation | None) -> bool:
        """Fewer failures than ``other``, or as many and a higher mean return (None: always)."""
        if other is None:
            return True
        return (self.failure_rate, -self.mean_return) < (other.failure_rate, -other.mean_return)


@dataclass
class EvaluationHistory:
    """The learning curve and the best evaluation so far (what a resumed run continues)."""

    rows: list[Evaluation] = field(default_factory=list)
    best: Evaluation | None = None

    def add(self, evaluation: Evaluation) -> bool:
        """Append ``evaluation``; whether it is the new best."""
        self.rows.append(evaluation)
        better = evaluation.beats(self.best)
        if better:
            self.best = evaluation
        return better

    def write_csv(self, path: Path) -> None:
        """``evaluations.csv``: one row per evaluation, six significant digits."""
        lines = [CSV_HEADER]
        for row in self.rows:
            values = (row.timesteps, row.seconds, row.mean_return, row.failure_rate, row.mean_length)
            lines.append(",".join(f"{v:.6g}" for v in values))
        path.write_text("\n".join(lines) + "\n", encoding="utf-8")

    def to_json(self) -> dict[str, Any]:
        return {
            "rows": [asdict(r) for r in self.rows],
            "best": None if self.best is None else asdict(self.best),
        }

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> EvaluationHistory:
        best = data.get("best")
        return cls(
            [Evaluation(**r) for r in data.get("rows", [])], None if best is None else Evaluation(**best)
        )


def evaluate_features(
    model: Any, envs: Sequence[gym.Env], normalizer: Any, episodes: int, seed: int
) -> tuple[float, float, float]:
    """Mean return, failure rate and mean length of deterministic episodes on wrapped envs (one
    per training scenario; ``episodes`` in all, at least one per env). A recurrent policy's state
    is carried from step to step and restarted with each episode (SB3's ``predict`` contract)."""
    returns, failures, lengths = [], 0, []
    per_env = max(1, episodes // len(envs))
    for env, k in ((env, k) for env in envs for k in range(per_env)):
        obs, _ = env.reset(seed=seed + k)
        total, steps, state = 0.0, 0, None
        while True:
            features = normalizer.normalize_obs(obs[None, :])[0] if normalizer is not None else obs
            start = np.array([steps == 0])
            action, state = model.predict(features, state=state, episode_start=start, deterministic=True)
            obs, reward, terminated, truncated, _ = env.step(action)
            total += float(reward)
            steps += 1
            if terminated or truncated:
                failures += int(terminated)
                break
        returns.append(total)
        lengths.append(steps)
    return float(np.mean(returns)), failures / len(returns), float(np.mean(lengths))


def _set_actor_trainable(model: Any, trainable: bool) -> None:
    for parameter in model.actor.parameters():
        parameter.requires_grad_(trainable)


class ActorWarmupCallback(BaseCallback):
    """Off-policy algorithms (those with an ``actor``): only the critic learns until ``steps`` env
    steps, so that the first actor updates follow a critic that has seen the initial behaviour.
    A resumed run past ``steps`` trains its actor from the start."""

    def __init__(self, steps: int) -> None:
        super().__init__()
        self.steps = int(steps)
        self.frozen = False

    def _on_training_start(self) -> None:
        if self.steps > 0 and hasattr(self.model, "actor") and self.num_timesteps < self.steps:
            _set_actor_trainable(self.model, False)
            self.frozen = True

    def _on_step(self) -> bool:
        if self.frozen and self.num_timesteps >= self.steps:
            _set_actor_trainable(self.model, True)
            self.frozen = False
        return True


class ProgressCallback(BaseCallback):
    """Every ``period_s`` seconds, one line on ``stream``: steps done of ``total``, steps/s of this
    session, mean return and length of the last 20 episodes, their commonest ends, the ETA."""

    def __init__(self, total: int, period_s: float = 10.0, stream: TextIO | None = None) -> None:
        super().__init__()
        self.total = int(total)
        self.period_s = float(period_s)
        self.stream = stream
        self.returns: collections.deque[float] = collections.deque(maxlen=20)
        self.lengths: collections.deque[int] = collections.deque(maxlen=20)
        self.reasons: collections.Counter[str] = collections.Counter()
        self.start = time.perf_counter()
        self.start_steps = 0
        self.last_print = 0.0

    def _on_training_start(self) -> None:
        self.start = time.perf_counter()
        self.start_steps = self.num_timesteps

    def _on_step(self) -> bool:
        for info, done in zip(self.locals["infos"], self.locals["dones"], strict=True):
            if done and "episode" in info:
                self.returns.append(float(info["episode"]["r"]))
                self.lengths.append(int(info["episode"]["l"]))
                self.reasons[str(info.get("termination") or "truncated")] += 1
        now = time.perf_counter()
        if now - self.last_print > self.period_s:
            self.last_print = now
            self.print_line(now)
        return True

    def print_line(self, now: float) -> None:
        """The progress line as of ``now`` (``time.perf_counter()``)."""
        n = self.num_timesteps
        rate = (n - self.start_steps) / max(now - self.start, 1e-9)
        ret = f"{np.mean(self.returns):.1f}" if self.returns else "-"
        length = f"{np.mean(self.lengths):.0f}" if self.lengths else "-"
        reasons = ", ".join(f"{k} {v}" for k, v in self.reasons.most_common(3)) or "-"
        eta = (self.total - n) / max(rate, 1e-9)
        print(
            f"[train] {n}/{self.total} steps  {rate:.0f} steps/s  return {ret}  length {length}  "
            f"ends: {reasons}  ETA {eta / 60:.1f} min",
            file=self.stream or sys.stderr,
            flush=True,
        )


class EvaluationCallback(BaseCallback):
    """Every ``every`` env steps, starting with the untrained agent (a residual: its prior),
    ``episodes`` deterministic episodes on ``envs`` (:func:`evaluate_features`, seeded from
    :data:`EVAL_SEED`); the row joins ``history`` and ``csv_path`` is rewritten, and a new best
    calls ``on_best(evaluation)`` (the trainer saves the agent).

    Parameters
    ----------
    envs : sequence of gymnasium.Env
        Wrapped evaluation envs, one per training scenario.
    every, episodes : int
        Period in env steps (> 0) and episodes per evaluation.
    history : EvaluationHistory
        The curve so far (empty, or a resumed run's).
    on_best : callable
        Called with each new best :class:`Evaluation`.
    csv_path : Path
        Where the curve is written after each evaluation.
    clock : callable
        Seconds of training so far (a resumed run counts its earlier sessions).
    next_at : int
        Env steps of the next evaluation (0: at the first step).
    """

    def __init__(
        self,
        envs: Sequence[gym.Env],
        every: int,
        episodes: int,
        history: EvaluationHistory,
        on_best: Callable[[Evaluation], None],
        csv_path: Path,
        clock: Callable[[], float],
        next_at: int = 0,
    ) -> None:
        super().__init__()
        self.envs, self.every, self.episodes = envs, int(every), int(episodes)
        self.history, self.on_best, self.csv_path, self.clock = history, on_best, csv_path, clock
        self.next_at = int(next_at)

    def _on_step(self) -> bool:
        if self.num_timesteps >= self.next_at:
            self.next_at += self.every
            self.evaluate()
        return True

    def evaluate(self) -> Evaluation:
        """Evaluate the model now; record, report and (if best) save it."""
        normalizer = self.model.get_vec_normalize_env()
        mean_return, failure_rate, length = evaluate_features(
            self.model, self.envs, normalizer, self.episodes, EVAL_SEED
        )
        evaluation = Evaluation(self.num_timesteps, self.clock(), mean_return, failure_rate, length)
        better = self.history.add(evaluation)
        if better:
            self.on_best(evaluation)
        print(
            f"[eval] {evaluation.timesteps} steps: return {mean_return:.1f}, "
            f"failure rate {failure_rate:.2f}, length {length:.0f}"
            f"{'  (best so far, saved)' if better else ''}",
            file=sys.stderr,
            flush=True,
        )
        self.history.write_csv(self.csv_path)
        return evaluation


class CheckpointCallback(BaseCallback):
    """Every ``every`` env steps (from ``next_at``), ``save()`` a resumable checkpoint."""

    def __init__(self, every: int, save: Callable[[], object], next_at: int | None = None) -> None:
        super().__init__()
        self.every, self.save = int(every), save
        self.next_at = int(every if next_at is None else next_at)

    def _on_step(self) -> bool:
        if self.every and self.num_timesteps >= self.next_at:
            self.next_at += self.every
            self.save()
        return True


class InterruptCallback(BaseCallback):
    """Ctrl-C (SIGINT) during training stops it at the next env step (``learn`` returns, and
    :attr:`interrupted` is set) instead of raising inside SB3; a second Ctrl-C raises
    ``KeyboardInterrupt`` at once. The handler is installed only in the main thread and is
    restored when training ends."""

    def __init__(self) -> None:
        super().__init__()
        self.interrupted = False
        self._previous: Any = None
        self._installed = False

    def _handle(self, signum: int, frame: FrameType | None) -> None:
        self.interrupted = True
        signal.signal(signal.SIGINT, signal.default_int_handler)
        print(
            "[train] interrupted: stopping at the next step to save a checkpoint", file=sys.stderr, flush=True
        )

    def _on_training_start(self) -> None:
        if threading.current_thread() is threading.main_thread():
            self._previous = signal.signal(signal.SIGINT, self._handle)
            self._installed = True

    def _on_step(self) -> bool:
        return not self.interrupted

    def _on_training_end(self) -> None:
        self.restore()

    def restore(self) -> None:
        """Put back the SIGINT handler found at the start (idempotent)."""
        if self._installed:
            signal.signal(signal.SIGINT, self._previous)
            self._installed = False
