"""Writing an agent folder during training, and the resumable checkpoint beside it.

An agent folder holds ``model.zip`` (network and optimiser states), ``vecnormalize.pkl`` (the
observation statistics, without the envs) and ``metadata.json``. A training run ``OUT`` keeps the
best agent in ``OUT`` (with ``evaluations.csv``), the last agent in ``OUT/final`` and its
checkpoint in ``OUT/checkpoint``: an agent folder plus ``replay_buffer.pkl`` (off-policy
algorithms) and ``trainer_state.json`` (the training configuration, the evaluation history, the
next checkpoint, the wall time so far), which ``--resume OUT`` continues from. A checkpoint is
written beside the old one and swapped in, so an interrupted write leaves the previous one whole.
"""

from __future__ import annotations

import json
import pickle
import shutil
import time
from pathlib import Path
from typing import Any

from agents.loading import METADATA_FILE, MODEL_FILE, NORMALIZER_FILE
from stewart_gym.validation import ConfigurationError

CHECKPOINT_DIR = "checkpoint"
REPLAY_BUFFER_FILE = "replay_buffer.pkl"
TRAINER_STATE_FILE = "trainer_state.json"
#: metadata keys a later save of the same folder keeps unless it sets them
_KEPT = ("best_at_steps", "evaluation")


class AgentWriter:
    """Saves ``model`` (and its VecNormalize) as agent folders with ``base_metadata``.

    Parameters
    ----------
    model : stable_baselines3 BaseAlgorithm
        The model being trained.
    base_metadata : dict
        What every saved folder's ``metadata.json`` holds (env, algorithm, interface, ...).
    elapsed_before : float
        Wall time of earlier sessions of this run (a resumed run), s.
    """

    def __init__(self, model: Any, base_metadata: dict[str, Any], elapsed_before: float = 0.0) -> None:
        self.model = model
        self.base_metadata = base_metadata
        self.elapsed_before = float(elapsed_before)
        self.start = time.perf_counter()

    def elapsed(self) -> float:
        """Wall time of the run so far, all sessions, s."""
        return self.elapsed_before + time.perf_counter() - self.start

    def save(self, folder: Path, extra: dict[str, Any]) -> None:
        """``folder`` as an agent folder; its metadata keeps a previous save's best evaluation
        unless ``extra`` sets it."""
        folder.mkdir(parents=True, exist_ok=True)
        self.model.save(str(folder / MODEL_FILE))
        normalizer = self.model.get_vec_normalize_env()
        with open(folder / NORMALIZER_FILE, "wb") as f:
            venv_ref, normalizer.venv = normalizer.venv, None
            try:
                pickle.dump(normalizer, f)
            finally:
                normalizer.venv = venv_ref
        elapsed = self.elapsed()
        meta: dict[str, Any] = {
            **self.base_metadata,
            "timesteps_done": int(self.model.num_timesteps),
            "wall_time_s": round(elapsed, 1),
        }
        previous = folder / METADATA_FILE
        if previous.is_file():
            old = json.loads(previous.read_text(encoding="utf-8"))
            meta = {**{k: old[k] for k in _KEPT if k in old}, **meta}
        meta.update(extra)
        meta["steps_per_s"] = round(meta["timesteps_done"] / max(elapsed, 1e-9), 1)
        (folder / METADATA_FILE).write_text(json.dumps(meta, indent=2) + "\n", encoding="utf-8")

    def save_checkpoint(self, out: Path, state: dict[str, Any]) -> Path:
        """``out/checkpoint``: the agent, its replay buffer (off-policy) and the trainer
        ``state`` (JSON), written beside the previous checkpoint and swapped in."""
        final, fresh, old = (
            out / CHECKPOINT_DIR,
            out / f"{CHECKPOINT_DIR}.new",
            out / f"{CHECKPOINT_DIR}.old",
        )
        shutil.rmtree(fresh, ignore_errors=True)
        steps = int(self.model.num_timesteps)
        self.save(fresh, {"checkpoint_steps": steps})
        if hasattr(self.model, "replay_buffer") and self.model.replay_buffer is not None:
            self.model.save_replay_buffer(str(fresh / REPLAY_BUFFER_FILE))
        body = {**state, "timesteps_done": steps, "wall_time_s": self.elapsed()}
        (fresh / TRAINER_STATE_FILE).write_text(json.dumps(body, indent=2) + "\n", encoding="utf-8")
        shutil.rmtree(old, ignore_errors=True)
        if final.exists():
            final.rename(old)
        fresh.rename(final)
        shutil.rmtree(old, ignore_errors=True)
        return final


def read_checkpoint(out: Path, option: str = "resume") -> dict[str, Any]:
    """The trainer state of ``out``'s checkpoint; :class:`ConfigurationError` naming ``option``
        when ``out`` has none. A checkpoint whose swap was interrupted is read from the previous one,
    kept as ``checkpoint.old`` until the new one is in place."""
    for name in (CHECKPOINT_DIR, f"{CHECKPOINT_DIR}.old"):
        path = out / name / TRAINER_STATE_FILE
        if path.is_file():
            state = json.loads(path.read_text(encoding="utf-8"))
            state["folder"] = str(out / name)
            return state
    raise ConfigurationError(
        f"{option}: {str(out)!r} holds no training checkpoint ({CHECKPOINT_DIR}/{TRAINER_STATE_FILE})"
    )
