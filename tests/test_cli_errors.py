"""Bad input to every subcommand ends in one line on stderr and exit code 2, before any work
(no progress line); output paths are checked before the run; finished results survive a late
failure; a fault keeps its traceback."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from agents.loading import pretrained_agents
from stewart_gym import cli
from stewart_gym.cli import main

POSTURE_AGENT = str(pretrained_agents("stewart_gym/StewartPosture-v0").get("bc_ppo", "missing"))


def _bad(argv: list[str], capsys: pytest.CaptureFixture[str]) -> str:
    """Run ``argv``; assert exit 2, one stderr line, no progress line and nothing on stdout."""
    assert main(argv) == 2
    captured = capsys.readouterr()
    lines = [line for line in captured.err.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("stewart-gym: error: "), captured.err
    assert captured.out == ""
    return lines[0]


RUN = ["run", "StewartPosture-v0", "--policy", "zero"]
COMPARE = ["compare", "StewartPosture-v0", "--policies", "zero", "--scenarios", "nominal", "--episodes", "1"]
TRAIN = ["train", "StewartVibration-v0", "--timesteps", "10"]
BENCH = ["bench", "StewartPosture-v0", "--steps", "5", "--repeats", "1"]
TRANS = ["transmissibility", "StewartVibration-v0", "--points", "2", "--fmin", "50", "--fmax", "100"]

ARGUMENTS = [
    (RUN + ["--seed", "-1"], "--seed"),
    (RUN + ["--env-kwarg", "render_mode=1"], "render_mode must be a string or None"),
    (RUN + ["--env-kwarg", "solver_iterations=2.5"], "solver_iterations must be an integer"),
    (RUN + ["--env-kwarg", "stroke=fast"], "stroke must be 2 finite real numbers"),
    (RUN + ["--env-kwarg", "mass_error=[1]"], "mass_error"),
    (RUN + ["--env-kwarg", "warp_drive=1"], "takes no keyword 'warp_drive'"),
    (RUN + ["--env-kwarg", "max_episode_steps=2.5"], "max_episode_steps must be an integer"),
    (RUN[:-1] + ["sb3:/no/such/agent"], "no saved agent"),
    (RUN + ["--env-kwarg", "scenario='noise'"], "--scenario"),
    (COMPARE + ["--env-kwarg", "scenario='noise'"], "--scenarios"),
    (["run", "StewartServo-v0", "--policy", f"sb3:{POSTURE_AGENT}"], "trained on StewartPosture-v0"),
    (COMPARE + ["--episodes", "0"], "--episodes"),
    (COMPARE + ["--seed", "-3"], "--seed"),
    (COMPARE[:2] + ["--policies", "zero,sb3:/no/such/agent"], "no saved agent"),  # before zero runs
    (
        ["compare", "StewartServo-v0", "--policies", f"zero,sb3:{POSTURE_AGENT}"],
        "trained on StewartPosture-v0",
    ),
    (COMPARE + ["--env-kwarg", "physics_dt=0.003"], "physics_dt"),
    (COMPARE + ["--env-kwarg", "leg_length_noise='x'"], "leg_length_noise"),
    (TRAIN + ["--eval-every", "-1"], "--eval-every"),
    (TRAIN + ["--checkpoint-every", "-5"], "--checkpoint-every"),
    (TRAIN + ["--actor-warmup", "-1"], "--actor-warmup"),
    (TRAIN + ["--residual", "iff", "--residual-scale", "0"], "--residual-scale"),
    (TRAIN + ["--residual", "iff", "--residual-scale", "3"], "--residual-scale"),
    (TRAIN + ["--seed", "-1"], "--seed"),
    (TRAIN + ["--seed", "500"], "--seed"),
    (TRAIN + ["--seeds", "0,500"], "--seeds"),
    (TRAIN + ["--env-kwarg", "scenario='noise'"], "--scenarios"),
    (TRAIN + ["--env-kwarg", "physics_dt=0.0003"], "physics_dt"),
    (TRAIN + ["--env-kwarg", "solver_iterations=2.5"], "solver_iterations"),
    (BENCH[:2] + ["--steps", "0"], "--steps"),
    (BENCH[:2] + ["--repeats", "0"], "--repeats"),
    (BENCH + ["--env-kwarg", "control_dt='fast'"], "control_dt"),
    (TRANS + ["--settle", "-1"], "--settle"),
    (TRANS + ["--settle", "nan"], "--settle"),
    (TRANS[:-1] + ["inf"], "--fmax"),
    (TRANS[:-1] + ["600"], "--fmax must be below half the control rate (500 Hz)"),
    (TRANS[:-1] + ["300", "--env-kwarg", "control_dt=0.002", "--env-kwarg", "physics_dt=0.0005"], "(250 Hz)"),
    (TRANS + ["--env-kwarg", "warp_drive=1"], "warp_drive"),
    (TRANS + ["--policy", "nope"], "nope"),
    (TRANS[:2] + ["--points", "1"], "--points"),
]


@pytest.mark.parametrize(
    ("argv", "message"), ARGUMENTS, ids=[" ".join(a[0][:1] + a[0][-2:]) for a in ARGUMENTS]
)
def test_bad_arguments_exit_2_in_one_line_before_any_work(argv, message, capsys) -> None:
    assert message in _bad(argv, capsys)


def test_human_rendering_without_a_display_is_bad_input(monkeypatch, capsys) -> None:
    monkeypatch.delenv("DISPLAY", raising=False)
    line = _bad(RUN + ["--env-kwarg", "render_mode=human"], capsys)
    assert "DISPLAY" in line and "--video" in line


def _output_cases(tmp_path: Path) -> list[tuple[list[str], str]]:
    missing = str(tmp_path / "no_such_folder" / "out")
    (tmp_path / "folder.json").mkdir()
    existing_file = tmp_path / "a_file"
    existing_file.write_text("")
    return [
        (RUN + ["--plot", missing + ".png"], "--plot"),
        (RUN + ["--plot", str(tmp_path / "plot.xyz")], "format matplotlib writes"),
        (RUN + ["--plot", str(tmp_path / "plot")], "--plot"),
        (RUN + ["--video", missing + ".gif"], "--video"),
        (RUN + ["--video", str(tmp_path / "clip.txt")], "--video"),
        (RUN + ["--plot", str(tmp_path / "x.png"), "--video", str(tmp_path / "x.png")], "--video"),
        (COMPARE + ["--json", missing + ".json"], "does not exist"),
        (COMPARE + ["--csv", missing + ".csv"], "--csv"),
        (COMPARE + ["--json", str(tmp_path / "folder.json")], "is a folder"),
        (COMPARE + ["--json", str(tmp_path / "t"), "--csv", str(tmp_path / "t")], "the same file"),
        (TRANS + ["--json", missing + ".json"], "--json"),
        (TRANS + ["--plot", missing + ".png"], "--plot"),
        (TRANS + ["--plot", str(tmp_path / "bode.doc")], "--plot"),
        (TRAIN + ["--out", str(existing_file)], "--out"),
        (TRAIN + ["--out", str(existing_file / "agent")], "--out"),
    ]


def test_output_paths_are_checked_before_the_run(tmp_path, capsys) -> None:
    for argv, message in _output_cases(tmp_path):
        assert message in _bad(argv, capsys), argv
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a_file", "folder.json"]  # nothing written


def _disk_full(*args, **kwargs):
    raise OSError(28, "No space left on device")


def test_compare_keeps_its_table_and_other_files_when_a_write_fails(tmp_path, monkeypatch, capsys) -> None:
    monkeypatch.setattr(cli.json, "dump", _disk_full)
    csv_path = tmp_path / "rows.csv"
    argv = COMPARE + ["--json", str(tmp_path / "rows.json"), "--csv", str(csv_path)]
    assert main(argv) == 2
    captured = capsys.readouterr()
    assert "zero" in captured.out and "rmse_position_mm" in captured.out  # the table
    assert "zero,nominal,1," in csv_path.read_text()  # written after the failed JSON
    error = captured.err.strip().splitlines()[-1]
    assert error.startswith("stewart-gym: error: --json") and "No space left on device" in error


def test_run_keeps_its_metrics_when_the_plot_cannot_be_written(tmp_path, monkeypatch, capsys) -> None:
    import stewart_gym.plotting

    monkeypatch.setattr(stewart_gym.plotting, "plot_tracking", _disk_full)
    argv = RUN + ["--plot", str(tmp_path / "p.png"), "--env-kwarg", "max_episode_steps=5"]
    assert main(argv) == 2
    captured = capsys.readouterr()
    assert captured.out.splitlines()[-2].split() == ["episode_length", "5"]
    assert captured.err.strip().splitlines()[-1].startswith("stewart-gym: error: --plot")


def test_transmissibility_keeps_its_table_when_the_json_cannot_be_written(
    tmp_path, monkeypatch, capsys
) -> None:
    import stewart_gym.transmissibility

    monkeypatch.setattr(stewart_gym.transmissibility.json, "dump", _disk_full)
    assert main(TRANS + ["--settle", "0.05", "--json", str(tmp_path / "t.json")]) == 2
    captured = capsys.readouterr()
    assert captured.out.count(" Hz") >= 1 and len(captured.out.splitlines()) == 5  # 2 rows + header + peak
    assert "--json" in captured.err.strip().splitlines()[-1]


def _failing_second_cell(monkeypatch, error: BaseException) -> None:
    import stewart_gym.cells

    real = stewart_gym.cells.evaluate
    calls: list[str] = []

    def evaluate(*args, **kwargs):
        calls.append(args[2])
        if len(calls) == 2:
            raise error
        return real(*args, **kwargs)

    monkeypatch.setattr(stewart_gym.cells, "evaluate", evaluate)


def test_a_fault_mid_compare_keeps_the_other_cells_and_reports_the_traceback(monkeypatch, capsys) -> None:
    _failing_second_cell(monkeypatch, FloatingPointError("a fault inside the package"))
    argv = COMPARE[:2] + ["--policies", "zero,joint_pid", "--scenarios", "nominal,noise", "--episodes", "1"]
    assert main(argv) == 1
    captured = capsys.readouterr()
    table = [line.split()[:2] for line in captured.out.splitlines()[2:]]
    assert table == [["zero", "nominal"], ["joint_pid", "nominal"], ["joint_pid", "noise"]]
    assert "cell zero/noise failed: FloatingPointError: a fault inside the package" in captured.err
    assert "raise error" in captured.err and "Traceback" in captured.err
    assert "1 cell(s) failed: zero/noise; the others' results are kept" in captured.err


def test_ctrl_c_mid_compare_prints_the_finished_cells(monkeypatch, capsys) -> None:
    _failing_second_cell(monkeypatch, KeyboardInterrupt())
    argv = COMPARE[:2] + ["--policies", "zero,joint_pid", "--scenarios", "nominal", "--episodes", "1"]
    assert main(argv) == 130
    captured = capsys.readouterr()
    assert "zero" in captured.out and "joint_pid" not in captured.out
    assert "stopped after 1 of 2 cells" in captured.err


def test_json_written_after_a_successful_compare_is_complete(tmp_path, capsys) -> None:
    path = tmp_path / "rows.json"
    assert main(COMPARE + ["--json", str(path)]) == 0
    assert [row["policy"] for row in json.loads(path.read_text())] == ["zero"]
    assert f"json written to {path}" in capsys.readouterr().err
