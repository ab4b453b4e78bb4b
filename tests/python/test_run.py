"""fg.load_scenario, fg.scenario_from_yaml, fg.run and Run: the run's arrays equal to the
trajectory.csv of `fingergait run` on the same scenario, its summary, events and directory
equal to the CLI's, RunError with the partial run, Ctrl-C, and the loader's errors equal to
the CLI's messages for every bad scenario of tests/bad."""

import csv
import io
import json
import math
import os
import signal
import threading
import time

import numpy as np
import pytest

import fingergait as fg
from conftest import SOURCE_DIR


def read_csv(text):
    rows = list(csv.reader(io.StringIO(text)))
    return rows[0], rows[1:]


def test_run_arrays_equal_trajectory_csv(example_run, example_cli_dir):
    run = example_run
    text = (example_cli_dir / "trajectory.csv").read_text()
    assert run.trajectory_csv() == text  # byte for byte
    header, rows = read_csv(text)
    col = {name: i for i, name in enumerate(header)}
    n = run.q.shape[1]
    T = len(rows)
    assert n == 3 and T > 100
    for name in ("t", "x", "y", "theta", "epsilon", "clearance", "residual", "mu_critical"):
        a = getattr(run, name)
        assert a.shape == (T,) and a.dtype == np.float64
        assert np.array_equal(a, np.array([float(r[col[name]]) for r in rows])), name
    assert run.q.shape == (T, n, 3) and run.q.dtype == np.float64
    for i in range(n):
        for j in range(3):
            expected = np.array([float(r[col[f"q{i + 1}_{j + 1}"]]) for r in rows])
            assert np.array_equal(run.q[:, i, j], expected)
    assert run.contact.shape == (T, n) and run.contact.dtype == np.bool_
    assert run.u.shape == (T, n) and run.u.dtype == np.float64
    for i in range(n):
        touching = np.array([r[col[f"contact{i + 1}"]] == "1" for r in rows])
        assert np.array_equal(run.contact[:, i], touching)
        u = np.array([float(r[col[f"u{i + 1}"]]) if r[col[f"u{i + 1}"]] else math.nan
                      for r in rows])
        assert np.array_equal(run.u[:, i], u, equal_nan=True)
        assert np.isnan(run.u[~touching, i]).all()
    assert_slip_columns(run, header, rows)
    assert not run.contact.all()  # the gaits lift fingers
    assert np.array_equal(run.fc, np.array([r[col["fc"]] == "1" for r in rows]))
    assert run.modes == [r[col["modes"]] for r in rows]
    assert np.array_equal(run.phase, np.array([int(r[col["phase"]]) for r in rows]))
    assert list(run.kind) == [r[col["kind"]] for r in rows]
    assert len(run) == T
    for a in (run.t, run.q, run.u, run.contact, run.fc, run.phase):
        assert a.flags["OWNDATA"]  # copies, not views into C++ memory


def assert_slip_columns(run, header, rows):
    """run.vt and run.holding_force equal trajectory.csv's vt1 … vtn and holding_force."""
    col = {name: i for i, name in enumerate(header)}
    T, n = run.u.shape
    assert run.vt.shape == (T, n) and run.vt.dtype == np.float64
    for i in range(n):
        cells = [r[col[f"vt{i + 1}"]] for r in rows]
        vt = np.array([float(c) if c else math.nan for c in cells])
        assert np.array_equal(run.vt[:, i], vt, equal_nan=True), i
    assert run.holding_force.shape == (T,) and run.holding_force.dtype == np.float64
    cells = [r[col["holding_force"]] for r in rows]
    force = np.array([float(c) if c else math.nan for c in cells])
    assert np.array_equal(run.holding_force, force, equal_nan=True)
    assert list(run.kind) == [r[col["kind"]] for r in rows]


# The hand of the 120° example with all three fingers on the ellipse (tests/support).
SLIDE = (SOURCE_DIR / "tests/support/three_fingers_on_ellipse.yaml").read_text() + """phases:
  - slide: {finger: 3, u: 0.9, duration: 1.0, normal_force: 1.5}
  - roll: {rotation_deg: 5}
"""


def test_the_friction_a_run_needs(example_run):
    # Every row of the example is force-closure, so it needs less friction than it has: the
    # largest mu_critical is summary.json's, and mu over it the friction margin.
    run = example_run
    assert np.isfinite(run.mu_critical).all() and (run.mu_critical < 0.3).all()
    assert run.summary["mu_critical"] == run.mu_critical.max()
    assert run.summary["mu_margin"] == 0.3 / run.mu_critical.max()
    assert run.summary["mu_margin"] > 1
    # At the row that needs the most, a little less friction than it needs is not enough.
    k = int(np.argmax(run.mu_critical))
    touching = [run.u[k, i] for i in range(run.u.shape[1]) if run.contact[k, i]]
    assert fg.fc("ellipse:4,2.5", run.mu_critical[k] * 1.001, touching).force_closure
    assert not fg.fc("ellipse:4,2.5", run.mu_critical[k] * 0.999, touching).force_closure
    # Every phase of the example starts and ends at rest.
    for phase in run.summary["phases"]:
        assert phase["joint_speed_first"] == 0 and phase["joint_speed_last"] < 1e-12


def test_slide_arrays_equal_trajectory_csv():
    run = fg.run(fg.scenario_from_yaml(SLIDE))
    header, rows = read_csv(run.trajectory_csv())
    assert_slip_columns(run, header, rows)
    slide = run.kind == "slide"
    assert slide.any() and (run.kind == "roll").any()
    assert np.isfinite(run.holding_force[slide]).all() and (run.holding_force[slide] > 0).all()
    assert np.isnan(run.holding_force[~slide]).all()
    assert np.abs(run.vt[slide, 2]).max() > 0.1
    assert (run.vt[:, :2] == 0).all() and (run.vt[~slide] == 0).all()


def test_run_summary_and_events_equal_summary_json(example_run, example_cli_dir):
    expected = json.loads((example_cli_dir / "summary.json").read_text())
    summary = dict(example_run.summary)
    assert list(summary) == list(expected)  # summary.json's keys, in order
    assert summary["wall_s"] > 0
    summary.pop("wall_s"), expected.pop("wall_s")
    assert summary == expected
    assert example_run.events == expected["events"]
    assert example_run.failure is None
    assert math.isclose(example_run.theta[-1], math.radians(120), abs_tol=1e-9)


def test_run_write_equals_the_cli_run_directory(example_run, example_cli_dir, tmp_path):
    out = tmp_path / "py"
    example_run.write(out, frames=True, size=(160, 120))
    names = sorted(p.relative_to(example_cli_dir).as_posix()
                   for p in example_cli_dir.rglob("*") if p.is_file())
    assert sorted(p.relative_to(out).as_posix() for p in out.rglob("*") if p.is_file()) == names
    assert "frames/frame_0040.png" in names and "cspace.png" in names
    for name in names:
        if name == "summary.json":
            continue  # wall_s differs
        assert (out / name).read_bytes() == (example_cli_dir / name).read_bytes(), name
    # No staging directory left beside it.
    assert [p.name for p in tmp_path.iterdir()] == ["py"]


def test_run_write_without_frames(example_run, tmp_path):
    example_run.write(tmp_path / "r", frames=False)
    assert sorted(p.name for p in (tmp_path / "r").iterdir()) == [
        "scenario.yaml", "summary.json", "trajectory.csv", "view.html"]
    # scenario.yaml reproduces the run.
    again = fg.load_scenario(tmp_path / "r" / "scenario.yaml")
    assert again.yaml == example_run.scenario.yaml


def test_view_equals_the_cli_view(cli, example_run, tmp_path):
    # Run.write's view.html, fg.view's and `fingergait view`'s are the same bytes; view=False
    # writes none.
    py_dir, bare = tmp_path / "py", tmp_path / "bare"
    example_run.write(py_dir, frames=False)
    example_run.write(bare, frames=False, view=False)
    assert not (bare / "view.html").exists()
    assert fg.view(bare, tmp_path / "fg.html") == str(tmp_path / "fg.html")
    r = cli("view", bare)
    assert r.returncode == 0, r.stderr
    page = (py_dir / "view.html").read_bytes()
    assert page.startswith(b"<!DOCTYPE html>") and len(page) > 10000
    assert (tmp_path / "fg.html").read_bytes() == page
    assert (bare / "view.html").read_bytes() == page
    with pytest.raises(fg.InputError, match="scenario.yaml: missing"):
        fg.view(tmp_path)


def test_render_equals_the_cli_render(cli, example_run, tmp_path):
    py_dir, cli_dir = tmp_path / "py", tmp_path / "cli"
    example_run.write(py_dir, frames=False)
    example_run.write(cli_dir, frames=False)
    fg.render(py_dir, size=(120, 90), frames=6)
    r = cli("render", cli_dir, "--size", "120x90", "--frames", "6")
    assert r.returncode == 0, r.stderr
    names = sorted(p.relative_to(cli_dir).as_posix() for p in cli_dir.rglob("*.png"))
    assert len(names) == 8  # six frames, the sheet and cspace.png
    for name in names:
        assert (py_dir / name).read_bytes() == (cli_dir / name).read_bytes(), name
    fg.render(py_dir, size=(120, 90), frames=2, only=["sheet"])
    assert (py_dir / "frames" / "frame_0006.png").exists()  # left alone


def test_render_errors(tmp_path):
    with pytest.raises(fg.InputError, match="is not a directory"):
        fg.render(tmp_path / "missing")
    with pytest.raises(fg.InputError, match="scenario.yaml: missing"):
        fg.render(tmp_path)
    with pytest.raises(fg.InputError, match="only: "):
        fg.render(tmp_path, only=["movie"])


def test_write_mujoco_equals_the_cli_export(cli, example_run, tmp_path):
    run_dir = tmp_path / "run"
    example_run.write(run_dir, frames=False)
    example_run.write_mujoco(tmp_path / "py")
    fg.export_mujoco(run_dir, tmp_path / "py_dir")
    r = cli("export", run_dir, "--mujoco", tmp_path / "cli")
    assert r.returncode == 0, r.stderr
    for name in ("model.xml", "ctrl.csv"):
        cli_bytes = (tmp_path / "cli" / name).read_bytes()
        assert (tmp_path / "py" / name).read_bytes() == cli_bytes, name
        assert (tmp_path / "py_dir" / name).read_bytes() == cli_bytes, name
    header = (tmp_path / "py" / "ctrl.csv").read_text().splitlines()[0].split(",")
    assert header[:2] == ["t", "finger1_q1"] and len(header) == 1 + 3 * 3
    # No staging directory left beside the outputs.
    assert sorted(p.name for p in tmp_path.iterdir()) == ["cli", "py", "py_dir", "run"]


def test_export_mujoco_errors(tmp_path):
    with pytest.raises(fg.InputError, match="is not a directory"):
        fg.export_mujoco(tmp_path / "missing", tmp_path / "out")
    with pytest.raises(fg.InputError, match="scenario.yaml: missing"):
        fg.export_mujoco(tmp_path, tmp_path / "out")
    assert not (tmp_path / "out").exists()


def test_run_accepts_a_scenario_or_a_path():
    sc = fg.load_scenario(SOURCE_DIR / "scenarios" / "circle_roll.yaml")
    assert sc.fingers == 2 and sc.object == "circle:2" and len(sc.phases) >= 1
    a = fg.run(sc)
    b = fg.run(str(SOURCE_DIR / "scenarios" / "circle_roll.yaml"))
    c = fg.run(fg.scenario_from_yaml(sc.yaml, "again.yaml"))
    assert a.trajectory_csv() == b.trajectory_csv() == c.trajectory_csv()


def failing_scenario():
    text = (SOURCE_DIR / "scenarios" / "circle_roll.yaml").read_text()
    return text + "integrator: {max_steps: 5}\n"


def test_run_error_carries_the_partial_run(cli, tmp_path):
    path = tmp_path / "fails.yaml"
    path.write_text(failing_scenario())
    r = cli("run", path, "--out", tmp_path / "cli", "--no-frames")
    assert r.returncode == 3
    with pytest.raises(fg.RunError) as e:
        fg.run(path)
    err = e.value
    assert str(err) == r.stderr.strip().removeprefix("fingergait: ")
    assert err.kind == "solver" and err.phase == 0 and err.t > 0
    assert "too much work" in err.cause
    partial = err.run
    assert isinstance(partial, fg.Run) and len(partial) == 6  # the start and 5 steps
    assert partial.failure == {"kind": "solver", "t": err.t, "phase": 0, "cause": err.cause}
    assert partial.trajectory_csv() == (tmp_path / "cli" / "trajectory.csv").read_text()
    expected = json.loads((tmp_path / "cli" / "summary.json").read_text())
    assert partial.summary["failure"] == expected["failure"]


def interrupted_after(seconds, call):
    """Runs call() with SIGINT sent to the process after `seconds`; returns how long after
    the signal call() raised KeyboardInterrupt."""
    sent = []

    def send():
        sent.append(time.perf_counter())
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Timer(seconds, send)
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            call()
    finally:
        timer.cancel()
    assert sent, "the call ended before the signal"
    return time.perf_counter() - sent[0]


def test_ctrl_c_stops_a_run_within_a_step():
    # A roll held to steps of 1e-6 s: a million steps, some ten seconds uninterrupted.
    text = (SOURCE_DIR / "scenarios" / "circle_roll.yaml").read_text()
    slow = fg.scenario_from_yaml(text + "integrator: {max_step: 1e-6, max_steps: 100000000}\n",
                                 "slow.yaml")
    # Well before the end, with room for a loaded machine (0.53 s was seen at load 7).
    assert interrupted_after(0.2, lambda: fg.run(slow)) < 2.0


def test_ctrl_c_stops_an_atlas():
    # 216 million cells, some seven seconds uninterrupted; stopped well before, with room for a
    # loaded machine (an atlas of two seconds stopped 0.53 s after the signal at load 7).
    assert interrupted_after(
        0.1, lambda: fg.atlas("ellipse:4,2.5", mu=0.3, fingers=3, res=600)) < 2.0


def bad_scenario_cases():
    cases = []
    for line in (SOURCE_DIR / "tests" / "bad" / "cases.txt").read_text().splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        name, args, fragment = (part.strip() for part in line.split("|", 2))
        parts = args.split()
        if parts and parts[0] == "run" and parts[2:] == ["--out", "@OUT@", "--no-frames"]:
            cases.append(pytest.param(parts[1], fragment, id=name))
    return cases


@pytest.mark.parametrize("file,fragment", bad_scenario_cases())
def test_bad_scenarios_raise_input_error_with_the_cli_message(cli, tmp_path, file, fragment):
    inputs = str(SOURCE_DIR / "tests" / "bad" / "inputs")
    path = file.replace("@IN@", inputs)
    fragment = fragment.replace("@IN@", inputs)
    r = cli("run", path, "--out", tmp_path / "out", "--no-frames")
    assert r.returncode == 2
    with pytest.raises(fg.InputError) as e:
        fg.run(fg.load_scenario(path))
    message = str(e.value)
    assert fragment in message
    assert message == r.stderr.rstrip("\n").removeprefix("fingergait: ")
    assert "\n" not in message


def test_scenario_from_yaml_names_its_source():
    with pytest.raises(fg.InputError, match=r"^mine.yaml line 1: \(document\): the file is empty"):
        fg.scenario_from_yaml("", "mine.yaml")


def test_run_write_refuses_a_file_for_its_directory(example_run, tmp_path):
    (tmp_path / "f").write_text("x")
    with pytest.raises(fg.InputError, match="exists and is not a directory"):
        example_run.write(tmp_path / "f", frames=False)
    assert (tmp_path / "f").read_text() == "x"


def test_run_arrays_are_copies(example_run):
    run = fg.Run(example_run._handle)
    run.t[:] = 0.0
    run.q[:] = 0.0
    assert example_run.t[-1] > 10 and example_run.q.any()


def test_runs_in_two_threads_at_once_give_the_same_rows():
    # The GIL is released during a run: two Python threads simulate at the same time, and
    # each gets the run a single thread gets.
    sc = fg.load_scenario(SOURCE_DIR / "scenarios" / "circle_roll.yaml")
    alone = fg.run(sc).trajectory_csv()
    results = [None, None]

    def work(i):
        results[i] = fg.run(sc).trajectory_csv()

    threads = [threading.Thread(target=work, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results == [alone, alone]
