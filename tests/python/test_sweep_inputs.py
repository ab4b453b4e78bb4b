"""fingergait sweep's inputs (issue 23): list-valued axes, run sweeps' rows, files and figure,
the sweep file's numbers read as the C++ reads a task's, fc points read by the task's loader,
object parameters that are not numbers, paths into keys the format has not, two axes on one
path, a points file named by an axis, a malformed --scheduler, and one text for one number."""
import csv
import io
import math
import shutil

import pytest
import yaml

import fingergait as fg
from conftest import DISK_TASK, SOURCE_DIR

CIRCLE = SOURCE_DIR / "scenarios" / "circle_roll.yaml"
EGG_TASK = SOURCE_DIR / "scenarios" / "tasks" / "egg_points_120.yaml"


def rows_of(out):
    return list(csv.DictReader(io.StringIO((out / "results.csv").read_text())))


def test_a_list_valued_axis_is_a_value_like_any_other(tmp_path):
    # hand.fingers[*].links: every finger's links, a list a point; the figure treats the axis
    # as categories and results.csv writes each list in one form (2.0 as 2).
    spec = {"task": str(DISK_TASK), "what": "fc",
            "axes": [{"path": "hand.fingers[*].links", "values": [[2, 2, 1.5], [2.0, 2.5, 1.5]]},
                     {"path": "mu", "values": [0.7, 1.0]}]}
    table = fg.sweep(spec, out=tmp_path / "a", workers=0)
    assert list(table["outcome"]) == ["planned"] * 4
    rows = rows_of(tmp_path / "a")
    assert [r["hand.fingers[*].links"] for r in rows] == ["[2, 2, 1.5]"] * 2 + ["[2, 2.5, 1.5]"] * 2
    assert '"[2, 2.5, 1.5]"' in (tmp_path / "a" / "results.csv").read_text()
    assert (tmp_path / "a" / "sweep.png").stat().st_size > 1000
    task = yaml.safe_load((tmp_path / "a" / "points" / "00003" / "task.yaml").read_text())
    assert [f["links"] for f in task["hand"]["fingers"]] == [[2, 2.5, 1.5]] * 3
    # hand.fingers[*].base, as the issue names it (every base the same: the fingers cannot
    # reach, a row of the point's own), draws its figure too.
    spec = {"task": str(DISK_TASK), "what": "fc",
            "axes": [{"path": "hand.fingers[*].base", "values": [[0, 7, -90], [0, 7, -80]]}]}
    table = fg.sweep(spec, out=tmp_path / "b", workers=0)
    assert list(table["outcome"]) == ["input_error"] * 2
    assert [r["hand.fingers[*].base"] for r in rows_of(tmp_path / "b")] == \
        ["[0, 7, -90]", "[0, 7, -80]"]
    assert (tmp_path / "b" / "sweep.png").exists()


RUN_SWEEP = {"scenario": str(CIRCLE), "what": "run",
             "axes": [{"path": "phases[0].roll.rotation_deg", "values": [30, 60]},
                      {"path": "mu", "values": [0.3, 0.4]}]}


def test_a_run_sweep_fills_its_margins_and_writes_the_runs_files(cli, tmp_path):
    out = tmp_path / "run"
    table = fg.sweep(RUN_SWEEP, out=out, workers=0)
    assert list(table["outcome"]) == ["planned"] * 4
    run = fg.run(CIRCLE)  # point 2: the scenario as it is (60°, mu 0.3)
    assert table["min_epsilon"][2] == float(min(run.epsilon))
    assert table["mu_margin"][2] == run.summary["mu_margin"]
    assert all(r["min_epsilon"] and r["mu_margin"] for r in rows_of(out))
    assert (out / "sweep.png").stat().st_size > 1000
    # The run's files as `fingergait run --no-frames` writes them, beside the point's task.
    d = out / "points" / "00002"
    assert sorted(p.name for p in d.iterdir()) == ["result.json", "scenario.yaml", "summary.json",
                                                   "task.yaml", "trajectory.csv", "view.html"]
    r = cli("view", d, "--out", tmp_path / "view.html")
    assert r.returncode == 0, r.stderr
    r = cli("run", d / "scenario.yaml", "--out", tmp_path / "again", "--no-frames")
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "again" / "trajectory.csv").read_bytes() == (d / "trajectory.csv").read_bytes()


def test_the_figure_is_drawn_where_no_point_has_an_epsilon(tmp_path):
    from fingergait._sweep.figure import draw_figure
    from fingergait._sweep.spec import load_spec
    spec = load_spec(RUN_SWEEP)
    for rows in ([{"outcome": "planned"}] * 4,
                 [{"outcome": "planned", "min_epsilon": math.nan}] * 4,
                 [{"outcome": "input_error"}] * 4):
        draw_figure(spec, rows, str(tmp_path / "sweep.png"))
        assert (tmp_path / "sweep.png").stat().st_size > 1000
        one = dict(spec, paths=spec["paths"][:1], points=[p[:1] for p in spec["points"]])
        draw_figure(one, rows, str(tmp_path / "one.png"))
        assert (tmp_path / "one.png").stat().st_size > 1000


def test_the_sweep_files_numbers_read_as_the_task_reader_reads_them(tmp_path):
    path = tmp_path / "sweep.yaml"
    path.write_text(f"task: {DISK_TASK}\nwhat: fc\naxes:\n"
                    "  - {path: mu, values: [7e-1, 1e0]}\n"
                    "  - {path: goal.rotation_deg, range: {from: 4.5e1, to: 9e1, count: 2}}\n")
    table = fg.sweep(str(path), out=tmp_path / "out", workers=0)
    assert list(table["outcome"]) == ["planned"] * 4
    assert [(r["mu"], r["goal.rotation_deg"]) for r in rows_of(tmp_path / "out")] == \
        [("0.7", "45"), ("0.7", "90"), ("1", "45"), ("1", "90")]
    from fingergait._sweep.yaml_io import Dumper, Loader
    read = yaml.load("[7e-1, 1e3, .5, 5., +3, 017, 1_000, 0x1A, 1:30, yes, True, true, ~, "
                     "2001-12-14, .inf]", Loader=Loader)
    assert read == [0.7, 1000.0, 0.5, 5.0, 3, 17, "1_000", "0x1A", "1:30", "yes", "True", True,
                    None, "2001-12-14", math.inf]
    # A string that reads as a number is quoted; 45.0 is written 45.
    assert yaml.dump({"a": "7e-1", "b": 45.0, "c": 1e-4}, Dumper=Dumper) == \
        "a: '7e-1'\nb: 45\nc: 1e-04\n"


def test_an_fc_point_is_read_as_the_plan_of_it_would_be(tmp_path):
    spec = {"task": str(DISK_TASK), "what": "fc", "mode": "zip",
            "axes": [{"path": "hand.fingers[2].links[1]", "values": [-1, 2, 2, 2, 2]},
                     {"path": "goal.rotation_deg", "values": [90, "abc", 90, 90, 90]},
                     {"path": "mu", "values": [0.7, 0.7, "abc", 0.7, 0.7]},
                     {"path": "initial.fingers[0].contact.u", "values": [1.5, 1.5, 1.5, "x", 1.5]}]}
    table = fg.sweep(spec, workers=0)
    assert list(table["outcome"]) == ["input_error"] * 4 + ["planned"]
    assert list(table["message"])[:4] == [
        "<task>: hand.fingers[2].links[1]: must be > 0, got -1",
        "<task>: goal.rotation_deg: must be a number, got 'abc'",
        "<task>: mu: must be a number, got 'abc'",
        "<task>: initial.fingers[0].contact.u: must be a number, got 'x'"]
    # A task without initial contacts (the planner chooses them) has nothing to test.
    table = fg.sweep({"task": str(EGG_TASK), "what": "fc",
                      "axes": [{"path": "mu", "values": [0.5]}]}, workers=0)
    assert list(table["outcome"]) == ["input_error"]
    assert table["message"][0].startswith("<task>: initial.fingers: fc tests the initial contacts")


def test_an_object_parameter_that_is_not_a_number_is_its_points_row(tmp_path):
    spec = {"task": str(DISK_TASK), "what": "fc",
            "axes": [{"path": "object.r", "values": [2, "abc", None, [1]]}]}
    table = fg.sweep(spec, out=tmp_path, workers=0)
    assert list(table["outcome"]) == ["planned"] + ["input_error"] * 3
    assert list(table["message"])[1:] == [
        "<task>: object.r: must be a number, got the string 'abc'",
        "<task>: object.r: must be a number, got nothing (null)",
        "<task>: object.r: must be a number, got a list"]
    from fingergait._sweep.paths import AxisValueError
    assert issubclass(AxisValueError, fg.InputError)
    assert yaml.safe_load((tmp_path / "points" / "00000" / "task.yaml").read_text())["object"] \
        == "circle:2"
    # --resume runs such a point again (nothing of it to reuse) and keeps the rest.
    table = fg.sweep(spec, out=tmp_path, workers=0, resume=True)
    assert list(table["outcome"]) == ["planned"] + ["input_error"] * 3


@pytest.mark.parametrize("axes, message", [
    ([{"path": "goal.rotaton_deg", "values": [45]}],
     "axes[0].path: goal.rotaton_deg: not a key of a task (expected one of: rotation_deg, "),
    ([{"path": "colour", "values": [1]}], "axes[0].path: colour: not a key of a task"),
    ([{"path": "hand.fingers[*].bass", "values": [1]}],
     "axes[0].path: hand.fingers[*].bass: not a key of a task (expected one of: base, links"),
    ([{"path": "planner.budgett.x", "values": [1]}],
     "axes[0].path: planner.budgett.x: planner.budgett: not a key of a task"),
    ([{"path": "mu", "values": [0.3, 0.7]}, {"path": "mu", "values": [0.8]}],
     "axes[1].path: mu: the same path as axes[0]"),
    ([{"path": "object", "values": ["circle:2"]}, {"path": "object.r", "values": [2]}],
     "axes[1].path: object.r: overlaps axes[0]'s object"),
    ([{"path": "hand.fingers[0].base", "values": [[0, 7, -90]]},
      {"path": "hand.fingers[*].base", "values": [[0, 7, -90]]}],
     "axes[1].path: hand.fingers[*].base: overlaps axes[0]'s hand.fingers[0].base"),
])
def test_a_path_the_task_format_has_not_or_given_twice_is_refused(axes, message):
    spec = {"task": str(DISK_TASK), "what": "fc", "axes": axes}
    with pytest.raises(fg.InputError) as e:
        fg.sweep(spec, workers=0)
    assert str(e.value).startswith("<sweep>: " + message), str(e.value)


def test_a_key_the_task_has_not_but_the_format_has_is_a_path(tmp_path):
    spec = {"task": str(DISK_TASK), "what": "fc",
            "axes": [{"path": "planner.mu_margin", "values": [1, 2]},
                     {"path": "goal.tolerance_deg", "values": [0.001]},
                     {"path": "object.r", "values": [2]}]}
    assert list(fg.sweep(spec, workers=0)["outcome"]) == ["planned"] * 2


def test_a_points_file_named_by_an_axis_is_found_beside_the_sweep_file(cli, tmp_path,
                                                                      monkeypatch):
    shutil.copy(SOURCE_DIR / "scenarios" / "tasks" / "egg.txt", tmp_path / "shape.txt")
    path = tmp_path / "sweep.yaml"
    path.write_text(f"task: {EGG_TASK}\nwhat: plan\n"
                    "axes:\n  - {path: object, values: ['points:shape.txt']}\n")
    monkeypatch.chdir(SOURCE_DIR)  # where there is no shape.txt
    table = fg.sweep(str(path), out=tmp_path / "out", workers=0)
    assert list(table["outcome"]) == ["planned"], list(table["message"])
    assert rows_of(tmp_path / "out")[0]["object"] == "points:shape.txt"
    task = tmp_path / "out" / "points" / "00000" / "task.yaml"
    assert yaml.safe_load(task.read_text())["object"] == f"points:{tmp_path / 'shape.txt'}"
    r = cli("plan", task, "--out", tmp_path / "replay", "--no-frames", "--no-view")
    assert r.returncode == 0, r.stderr


@pytest.mark.parametrize("address, message", [
    ("notanaddress", "fingergait: --scheduler: 'notanaddress': not a scheduler address ("),
    ("foo://127.0.0.1:1", "fingergait: --scheduler: 'foo://127.0.0.1:1': not a scheduler "
     "address (unknown address scheme 'foo'"),
    ("tcp://127.0.0.1:99999", "fingergait: --scheduler: 'tcp://127.0.0.1:99999': not a "
     "scheduler address (port 99999 out of range"),
])
def test_a_malformed_scheduler_address_is_one_line(capsys, tmp_path, address, message):
    from fingergait._sweep import main
    assert main([str(SOURCE_DIR / "tests" / "bad" / "inputs" / "sweep_valid.yaml"), "--out",
                 str(tmp_path / "out"), "--scheduler", address]) == 2
    err = capsys.readouterr().err
    assert err.startswith(message) and err.count("\n") == 1, err
    assert not (tmp_path / "out").exists()


def test_a_number_has_one_text_whichever_way_it_is_given(tmp_path):
    base = {"task": str(DISK_TASK), "what": "fc"}
    given = dict(base, axes=[{"path": "goal.rotation_deg", "values": [45, 90]},
                             {"path": "hand.fingers[0].links[2]", "values": [1.5]}])
    ranged = dict(base, axes=[{"path": "goal.rotation_deg", "range": {"from": 45.0, "to": 90,
                                                                      "count": 2}},
                              {"path": "hand.fingers[0].links[2]", "values": [1.5e0]}])
    fg.sweep(given, out=tmp_path / "given", workers=0)
    fg.sweep(ranged, out=tmp_path / "ranged", workers=0)

    def deterministic(out):
        return [{k: v for k, v in r.items() if k not in ("wall_s", "worker")}
                for r in rows_of(out)]
    assert deterministic(tmp_path / "given") == deterministic(tmp_path / "ranged")
    assert [r["goal.rotation_deg"] for r in rows_of(tmp_path / "given")] == ["45", "90"]
    for k in (0, 1):
        name = f"points/{k:05d}/task.yaml"
        assert (tmp_path / "given" / name).read_bytes() == (tmp_path / "ranged" / name).read_bytes()
    assert "rotation_deg: 45\n" in (tmp_path / "ranged" / "points/00000/task.yaml").read_text()
    from fingergait._sweep.results import number
    assert [number(x) for x in (45.0, 45, 0.1, 1e-4, 1e22, 100000.0, -0.0, 2.5e-7, math.inf)] == \
        ["45", "45", "0.1", "1e-04", "1e+22", "100000", "-0", "2.5e-07", "inf"]
