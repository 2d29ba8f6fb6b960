"""Fan-out of cells over local processes and Ray: the same results as one process, failures
reported per cell (stewart_gym.parallel, ``--workers``, ``--ray``)."""

from __future__ import annotations

import csv
import json
import os
from functools import partial
from pathlib import Path

import pytest

from stewart_gym.cells import report_failures
from stewart_gym.cli import main
from stewart_gym.parallel import Executor, run_cells
from stewart_gym.validation import ConfigurationError

REPO = Path(__file__).resolve().parents[1]
#: two policies x two values, two short episodes each (the second one seeded 1)
SWEEP = [
    "robustness", "StewartPosture-v0", "--policies", "fl_lqr,joint_pid", "--param", "mass_scale",
    "--values", "1.0,2.5", "--episodes", "2", "--env-kwarg", "max_episode_steps=40",
]  # fmt: skip


def _sweep(tmp_path: Path, name: str, *extra: str) -> dict:
    path = tmp_path / f"{name}.json"
    assert main([*SWEEP, "--json", str(path), *extra]) == 0
    return json.loads(path.read_text())


@pytest.fixture(scope="module")
def serial(tmp_path_factory: pytest.TempPathFactory) -> dict:
    folder = tmp_path_factory.mktemp("serial")
    pytest.importorskip("matplotlib")
    return {
        **_sweep(folder, "serial", "--csv", str(folder / "sweep.csv"), "--plot", str(folder / "sweep.png")),
        "folder": str(folder),
    }


def _without_folder(result: dict) -> dict:
    return {k: v for k, v in result.items() if k != "folder"}


def test_sweep_reports_the_metric_and_failure_rate_per_policy_and_value(serial: dict) -> None:
    rows = {(r["policy"], r["mass_scale"]): r for r in serial["rows"]}
    assert set(rows) == {(p, v) for p in ("fl_lqr", "joint_pid") for v in (1.0, 2.5)}
    assert serial["metric"] == "rmse_position_mm" and serial["unit"] == "x nominal"
    for row in rows.values():
        assert row["episodes"] == 2 and set(row["rmse_position_mm"]) == {"mean", "std", "worst"}
    folder = Path(serial["folder"])
    assert (folder / "sweep.png").stat().st_size > 10_000
    with open(folder / "sweep.csv", newline="") as f:
        table = list(csv.DictReader(f))
    assert [(r["policy"], float(r["mass_scale"])) for r in table] == list(rows)
    assert float(table[1]["rmse_position_mm.mean"]) == rows[("fl_lqr", 2.5)]["rmse_position_mm"]["mean"]
    # the feedback-linearising controller leans on the nominal mass: 2.5x the payload costs it
    # far more than the PID (measured 0.027 -> 31 mm against 0.34 -> 4.3 mm)
    assert (
        rows[("fl_lqr", 2.5)]["rmse_position_mm"]["mean"]
        > 100 * rows[("fl_lqr", 1.0)]["rmse_position_mm"]["mean"]
    )
    assert (
        rows[("joint_pid", 2.5)]["rmse_position_mm"]["mean"]
        < rows[("fl_lqr", 2.5)]["rmse_position_mm"]["mean"]
    )


def test_two_workers_give_the_single_process_result_exactly(serial: dict, tmp_path: Path) -> None:
    assert _sweep(tmp_path, "pool", "--workers", "2") == _without_folder(serial)


@pytest.mark.slow  # starts a local Ray instance (12 s); the pool test above covers the fan-out
def test_a_local_ray_instance_gives_the_single_process_result_exactly(
    serial: dict, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    ray = pytest.importorskip("ray")
    # Ray's workers import this checkout, not an installed copy
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join([str(REPO), os.environ.get("PYTHONPATH", "")]))
    try:
        assert _sweep(tmp_path, "ray", "--ray", "--workers", "2") == _without_folder(serial)
    finally:
        ray.shutdown()


def _cell(k: int) -> int:
    if k == 1:
        raise ZeroDivisionError("cell one divides by zero")
    if k == 3:
        raise ConfigurationError("bad input in cell three")
    return 10 * k


@pytest.mark.parametrize("workers", [1, 2])
def test_a_failing_cell_is_reported_by_name_and_the_others_are_kept(workers: int, capsys) -> None:
    cells = [(f"cell{k}", partial(_cell, k)) for k in (0, 1, 2)]
    outcomes = run_cells(cells, Executor(workers=workers))
    assert [o.result for o in outcomes] == [0, None, 20]
    failure = outcomes[1].failure
    assert failure is not None and failure.label == "cell1" and failure.error_type == "ZeroDivisionError"
    assert 'raise ZeroDivisionError("cell one divides by zero")' in failure.traceback
    assert report_failures([failure], "compare") == 1
    err = capsys.readouterr().err
    assert "cell cell1 failed: ZeroDivisionError: cell one divides by zero" in err
    assert "1 cell(s) failed: cell1; the others' results are kept" in err


def test_bad_input_in_a_cell_stops_the_run_as_a_configuration_error() -> None:
    cells = [(f"cell{k}", partial(_cell, k)) for k in (0, 3, 2)]
    with pytest.raises(ConfigurationError, match="bad input in cell three"):
        run_cells(cells, Executor(workers=2))


@pytest.mark.parametrize(
    "args",
    [
        ["--workers", "0"],
        ["--param", "payload"],
        ["--values", "1,x"],
        ["--param", "control_delay", "--values", "0,1.5"],
        ["--values", "1,1"],
        ["--policies", "nobody"],
    ],
)
def test_bad_sweep_input_exits_2(args: list[str], capsys) -> None:
    base = ["robustness", "StewartPosture-v0", "--param", "mass_scale", "--values", "1"]
    assert main([*base, *args]) == 2
    assert capsys.readouterr().err.count("\n") == 1


@pytest.mark.parametrize("workers", ["1", pytest.param("2", marks=pytest.mark.slow)])  # 2: 14 s
def test_multi_seed_train_saves_one_agent_per_seed(tmp_path: Path, workers: str) -> None:
    pytest.importorskip("stable_baselines3")
    source = (REPO / "agents/hyperparams/ppo.yml").read_text()
    entry = source.split("stewart_gym/StewartPosture-v0:", 1)[1].split("\n\n", 1)[0]
    entry = entry.replace("n_steps: 2048", "n_steps: 32").replace("batch_size: 256", "batch_size: 32")
    hyperparams = tmp_path / "tiny.yml"
    hyperparams.write_text("stewart_gym/StewartPosture-v0:" + entry.replace("n_epochs: 10", "n_epochs: 1"))
    out = tmp_path / "agents"
    code = main(
        [
            "train", "StewartPosture-v0", "--algo", "PPO", "--timesteps", "32", "--seeds", "0,1",
            "--out", str(out), "--hyperparams", str(hyperparams), "--eval-every", "0",
            "--checkpoint-every", "0", "--env-kwarg", "max_episode_steps=20", "--workers", workers,
        ]
    )  # fmt: skip
    assert code == 0
    seeds = [json.loads((out / f"seed_{k}" / "metadata.json").read_text())["seed"] for k in (0, 1)]
    assert seeds == [0, 1]
    assert main(["train", "StewartPosture-v0", "--seeds", "0,0", "--out", str(out)]) == 2
    assert main(["train", "StewartPosture-v0", "--workers", "2", "--out", str(out)]) == 2
