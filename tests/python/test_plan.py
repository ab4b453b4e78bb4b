"""fg.plan: the plan and its statistics equal to `fingergait plan`'s plan.yaml and plan.json
for the same task, from a file or a dict; Plan.run; NoPlan."""

import json
import math

import pytest
import yaml

import fingergait as fg
from conftest import DISK_TASK, SOURCE_DIR


@pytest.fixture(scope="module")
def disk_plan():
    return fg.plan(DISK_TASK)


def test_plan_equals_the_cli_plan(cli, tmp_path, disk_plan):
    r = cli("plan", DISK_TASK, "--out", tmp_path / "p", "--no-run")
    assert r.returncode == 0, r.stderr
    assert disk_plan.yaml == (tmp_path / "p" / "plan.yaml").read_text()
    # The plan's scenario is plan.yaml read back: what `fingergait run plan.yaml` runs.
    again = fg.load_scenario(tmp_path / "p" / "plan.yaml")
    assert disk_plan.scenario.yaml == again.yaml
    expected = json.loads((tmp_path / "p" / "plan.json").read_text())
    stats = dict(disk_plan.stats)
    assert list(stats) == list(expected)
    stats.pop("wall_s"), expected.pop("wall_s")
    assert stats == expected
    assert disk_plan.stats["found"] is True and disk_plan.stats["gaits"] >= 2


def test_plan_run_reaches_the_goal(disk_plan):
    run = disk_plan.run()
    assert isinstance(run, fg.Run) and run.failure is None
    assert math.isclose(run.theta[-1], math.radians(90), abs_tol=1e-6)
    assert run.epsilon[run.fc].min() > 0


def test_plan_from_a_dict_is_the_same_plan(disk_plan):
    task = yaml.safe_load(DISK_TASK.read_text())
    p = fg.plan(task)
    # The same search; only the header's task name differs.
    assert p.yaml.split("\n", 1)[1] == disk_plan.yaml.split("\n", 1)[1]
    assert p.scenario.yaml == disk_plan.scenario.yaml


def test_no_plan_raises_no_plan():
    task = yaml.safe_load(DISK_TASK.read_text())
    task["mu"] = 0.05  # the initial grasp does not hold
    with pytest.raises(fg.NoPlan) as e:
        fg.plan(task)
    # The CLI's words: how far the search got, then what ended it.
    assert str(e.value) == "reached 0° of 90°: " + e.value.stats["blocked_by"]
    assert e.value.blocked_by == e.value.stats["blocked_by"]
    assert e.value.stats["found"] is False
    assert "phases:" in e.value.partial
    assert "is not force-closure with mu = 0.05" in str(e.value)


def test_a_task_that_allows_slides_gets_a_slide():
    # The paper's task clockwise from its grasp: with allow_slide a move becomes a slide.
    task = yaml.safe_load((SOURCE_DIR / "scenarios/tasks/ellipse_rotate_120.yaml").read_text())
    task["goal"]["rotation_deg"] = -120
    task["planner"] = {"allow_slide": True}
    p = fg.plan(task)
    assert p.stats["slides"] >= 1 and "- slide: {finger:" in p.yaml
    assert any("slide " in s["ended_by"] for s in p.stats["stage_records"])
    assert f"{p.stats['slides']} slide" in repr(p)
    assert p.stats["slides"] == sum(ph.kind == "slide" for ph in p.scenario.phases)
    run = p.run()
    assert run.failure is None and (run.kind == "slide").any()
    assert math.isclose(run.theta[-1], math.radians(-120), abs_tol=1e-6)


def test_plan_input_error():
    task = yaml.safe_load(DISK_TASK.read_text())
    task["mu"] = -1
    with pytest.raises(fg.InputError, match="mu: must be > 0, got -1"):
        fg.plan(task)


def test_ctrl_c_stops_a_search():
    from test_run import interrupted_after
    task = DISK_TASK.with_name("ellipse_rotate_360.yaml")  # some 7 s uninterrupted
    assert interrupted_after(0.2, lambda: fg.plan(task)) < 0.5
