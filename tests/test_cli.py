"""The ``stewart-gym`` command line: output, files, schema and exit codes."""

from __future__ import annotations

import csv
import json
import math
import subprocess
import sys

import pytest

import stewart_gym
from stewart_gym.cli import main


def test_list_names_envs_and_baselines(capsys) -> None:
    assert main(["list"]) == 0
    out = capsys.readouterr().out
    assert "stewart_gym/StewartPosture-v0" in out
    for name in ("zero", "joint_pid", "fl_lqr"):
        assert name in out


def test_list_names_the_shipped_agents_and_a_clones_teacher(capsys) -> None:
    pytest.importorskip("stable_baselines3")
    assert main(["list"]) == 0
    out = capsys.readouterr().out
    assert "residual on backstepping" in out and "cloned from servo_ik" in out
    # a residual started from another baseline is still a residual on its prior
    assert "residual on pd_gravity, cloned from computed_torque" in out


def test_compare_writes_stable_json_and_csv(tmp_path, capsys) -> None:
    json_path, csv_path = tmp_path / "rows.json", tmp_path / "rows.csv"
    code = main(
        [
            "compare", "StewartPosture-v0", "--policies", "zero,fl_lqr", "--scenarios", "nominal",
            "--episodes", "1", "--env-kwarg", "reference='rotation'",
            "--json", str(json_path), "--csv", str(csv_path),
        ]
    )  # fmt: skip
    assert code == 0
    captured = capsys.readouterr()
    assert "fl_lqr" in captured.out and "rmse_position_mm" in captured.out
    assert "[compare 2/2]" in captured.err  # progress goes to stderr
    rows = json.loads(json_path.read_text())
    assert [(r["policy"], r["scenario"], r["episodes"]) for r in rows] == [
        ("zero", "nominal", 1),
        ("fl_lqr", "nominal", 1),
    ]
    for key in ("rmse_position_mm", "rmse_orientation_deg", "peak_force_n", "failure_rate", "return"):
        assert set(rows[1][key]) == {"mean", "std", "worst", "ci95_low", "ci95_high", "values"}
    assert rows[0]["failure_rate"]["mean"] == 1.0 and rows[1]["failure_rate"]["mean"] == 0.0
    assert rows[1]["rmse_position_mm"]["mean"] < 0.2
    with open(csv_path, newline="") as f:
        table = list(csv.DictReader(f))
    assert table[1]["policy"] == "fl_lqr"
    assert float(table[1]["rmse_position_mm.mean"]) == pytest.approx(rows[1]["rmse_position_mm"]["mean"])


def test_run_writes_a_plot(tmp_path, capsys) -> None:
    pytest.importorskip("matplotlib")
    plot = tmp_path / "run.png"
    args = ["run", "stewart_gym/StewartPosture-v0", "--policy", "joint_pid", "--plot", str(plot)]
    assert main(args + ["--env-kwarg", "reference='step'"]) == 0
    assert plot.stat().st_size > 10_000
    assert "rmse_position_mm" in capsys.readouterr().out


def test_bench_reports_ratio(capsys) -> None:
    assert main(["bench", "StewartPosture-v0", "--steps", "50", "--repeats", "1"]) == 0
    out = capsys.readouterr().out
    ratio = float(out.split("env / bare physics time")[1].split()[0])
    low, high = (float(v) for v in out.split("quartiles ")[1].split(")")[0].split("-"))
    # a timing, so only its form is tested: the figures themselves belong to the benchmark
    assert math.isfinite(ratio) and 0.0 < low <= ratio <= high


def test_bench_against_a_second_env_reports_the_paired_ratio(capsys) -> None:
    args = [
        "bench",
        "StewartHydraulic-v0",
        "--against",
        "StewartPosture-v0",
        "--steps",
        "40",
        "--repeats",
        "1",
    ]
    assert main(args) == 0
    out = capsys.readouterr().out
    ratio = float(out.split("time per step / StewartPosture-v0")[1].split()[0])
    low, high = (float(v) for v in out.split("quartiles ")[-1].split(")")[0].split("-"))
    assert math.isfinite(ratio) and 0.0 < low <= ratio <= high
    assert main(["bench", "StewartHydraulic-v0", "--against", "NoSuchEnv-v0"]) == 2


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["run", "NoSuchEnv-v0", "--policy", "zero"], "unknown env"),
        (["run", "StewartPosture-v0", "--policy", "nope"], "unknown policy"),
        (["compare", "StewartPosture-v0", "--scenarios", "windy"], "scenario"),
        (["compare", "StewartPosture-v0", "--policies", "nope"], "unknown policy"),
        (["run", "StewartPosture-v0", "--policy", "zero", "--env-kwarg", "oops"], "KEY=VALUE"),
        (["run", "StewartPosture-v0", "--policy", "zero", "--env-kwarg", "physics_dt=0.003"], "physics_dt"),
        (["frobnicate"], "invalid choice"),
    ],
)
def test_bad_input_exits_2_with_one_line(args, message) -> None:
    done = subprocess.run(
        [sys.executable, "-m", "stewart_gym.cli", *args], capture_output=True, text=True, timeout=120
    )
    assert done.returncode == 2
    lines = [line for line in done.stderr.splitlines() if line.strip()]
    assert len(lines) == 1, done.stderr
    assert message in lines[0] and "Traceback" not in done.stderr


@pytest.mark.parametrize(
    ("env_id", "steps"),
    [
        # the default run: 150-step episodes on the platform with the most agents and the cueing
        # env; with -m slow, whole episodes on every env
        *(
            (e, 150)
            if e.endswith(("StewartPosture-v0", "StewartMotionCueing-v0"))
            else pytest.param(e, 150, marks=pytest.mark.slow)
            for e in stewart_gym.ENV_IDS
        ),
        *(pytest.param(e, None, marks=pytest.mark.slow) for e in stewart_gym.ENV_IDS),
    ],
)
def test_compare_of_every_policy_leaks_no_numpy_warning(env_id: str, steps: int | None) -> None:
    """Every baseline and shipped agent, in the scenarios where episodes fail (disturbance) and
    where sensors are noisy, with RuntimeWarnings (NumPy's overflow, invalid value, division by
    zero, complex casts) turned into errors from the first import on; the default run's episodes
    are 150 steps, the slow run's whole."""
    args = ["compare", env_id, "--policies", "all", "--scenarios", "disturbance,noise", "--episodes", "1"]
    if steps is not None:
        args += ["--env-kwarg", f"max_episode_steps={steps}"]
    done = subprocess.run(
        [sys.executable, "-W", "error::RuntimeWarning", "-m", "stewart_gym.cli", *args],
        capture_output=True, text=True, timeout=600,
    )  # fmt: skip
    assert done.returncode == 0, done.stderr[-3000:]
    assert "Warning" not in done.stderr, done.stderr[-3000:]
    table = done.stdout.splitlines()[2:]
    policies = {line.split()[0] for line in table}
    assert len(table) == 2 * len(policies) and {"zero"} < policies, done.stdout


def test_run_plots_the_perceived_signals_of_the_cueing_env(tmp_path, capsys) -> None:
    pytest.importorskip("matplotlib")
    plot = tmp_path / "cueing.png"
    args = ["run", "StewartMotionCueing-v0", "--policy", "classical_washout", "--plot", str(plot)]
    assert main([*args, "--env-kwarg", "max_episode_steps=100"]) == 0
    assert plot.stat().st_size > 10_000


def test_compare_gives_one_table_per_maneuver(capsys, tmp_path) -> None:
    rows_file = tmp_path / "rows.json"
    args = ["compare", "StewartMotionCueing-v0", "--maneuver", "braking_step,slalom", "--policies", "zero"]
    args += ["--scenarios", "nominal", "--episodes", "1", "--env-kwarg", "max_episode_steps=30"]
    assert main([*args, "--json", str(rows_file)]) == 0
    out = capsys.readouterr().out
    assert "maneuver braking_step" in out and "maneuver slalom" in out
    assert out.count("rms_specific_force_error_mps2") == 2
    rows = json.loads(rows_file.read_text())
    assert [row["maneuver"] for row in rows] == ["braking_step", "slalom"]


@pytest.mark.parametrize(
    ("env", "maneuver", "message"),
    [
        ("StewartPosture-v0", "braking_step", "has no maneuvers"),
        ("StewartMotionCueing-v0", "nosuch", "unknown nosuch"),
    ],
)
def test_compare_refuses_a_maneuver_it_cannot_run(capsys, env: str, maneuver: str, message: str) -> None:
    assert main(["compare", env, "--maneuver", maneuver]) == 2
    assert message in capsys.readouterr().err
