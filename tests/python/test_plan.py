"""fg.plan: the plan and its statistics equal to `fingergait plan`'s plan.yaml and plan.json
for the same task, from a file or a dict; Plan.run; NoPlan; a dict's bad input named by key
path, a file's by line."""

import json
import math
import re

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


def edited(task, path, value=None, remove=False):
    """task with the entry at path (a list of keys and indices) set to value, or removed."""
    *parents, last = path
    node = task
    for step in parents:
        node = node[step]
    if remove:
        del node[last]
    else:
        node[last] = value
    return task


@pytest.mark.parametrize("path, value, remove, message", [
    # A bad value deep in a list.
    (["hand", "fingers", 2, "links", 1], -1, False,
     "<task>: hand.fingers[2].links[1]: must be > 0, got -1"),
    (["initial", "fingers", 1, "contact", "u"], 210, False,
     "<task>: initial.fingers[1].contact.u: must be within [-2π, 2π]: u is in radians (the "
     "object parameter), got 210"),
    # Unknown keys, every one of a map named.
    (["initial", "fingers", 0, "u_deg"], 90, False,
     "<task>: initial.fingers[0].u_deg: unknown key (expected one of: contact, joints_deg)"),
    (["goal", "speed"], {"colour": 1}, False,
     "<task>: goal.speed: unknown key (expected one of: rotation_deg, translation, pose, "
     "tolerance_deg, tolerance_position)"),
    # Missing required keys, named under the map that lacks them.
    (["goal", "rotation_deg"], None, True,
     "<task>: goal: gives no motion: give rotation_deg, translation or pose"),
    (["hand", "fingers", 1, "base"], None, True,
     "<task>: hand.fingers[1].base: missing (required)"),
    (["hand"], None, True, "<task>: hand: missing (required)"),
    # The goal's guard against radians.
    (["goal", "rotation_deg"], 3.14159, False,
     "<task>: goal.rotation_deg: rotation_deg is in degrees; 3.14159 looks like radians (180°?): "
     "write the angle in degrees"),
    # The pre-flight's reach, at the finger's base.
    (["hand", "fingers", 0, "base"], [0, 20, -90], False,
     "<task>: hand.fingers[0].base: finger 1 cannot reach the object"),
])
def test_a_dict_task_is_refused_by_key_path(tmp_path, path, value, remove, message):
    task = edited(yaml.safe_load(DISK_TASK.read_text()), path, value, remove)
    with pytest.raises(fg.InputError) as e:
        fg.plan(task)
    assert str(e.value).startswith(message)
    assert " line " not in str(e.value)
    # The same task as a file: the same words, at a line of the file.
    file = tmp_path / "t.yaml"
    file.write_text(yaml.safe_dump(task, sort_keys=False))
    with pytest.raises(fg.InputError) as in_file:
        fg.plan(file)
    assert re.sub("^" + re.escape(f"{file} line ") + r"\d+: ", "<task>: ",
                  str(in_file.value)) == str(e.value)


def test_a_dict_task_names_every_unknown_key_by_path():
    task = yaml.safe_load(DISK_TASK.read_text())
    task["goal"].update(speed=2, colour="red")
    with pytest.raises(fg.InputError, match=re.escape(
            "<task>: goal.speed: unknown key; also unknown: goal.colour (expected one of:")):
        fg.plan(task)


def test_ctrl_c_stops_a_search():
    from test_run import interrupted_after
    task = DISK_TASK.with_name("ellipse_rotate_360.yaml")  # some 7 s uninterrupted
    assert interrupted_after(0.2, lambda: fg.plan(task)) < 0.5


def test_a_pose_goal_from_a_dict_is_planned_and_reached():
    # The disk from (0, 0, 0) to the absolute pose (0.5, 0.3, 0°): a pure translation.
    task = yaml.safe_load(DISK_TASK.read_text())
    task["goal"] = {"pose": [0.5, 0.3, 0]}
    p = fg.plan(task)
    assert p.stats["goal_rotation"] == 0.0
    assert p.stats["goal_translation"] == [0.5, 0.3]
    assert math.hypot(p.stats["translation"][0] - 0.5, p.stats["translation"][1] - 0.3) < 1e-6
    run = p.run()
    assert math.hypot(run.x[-1] - 0.5, run.y[-1] - 0.3) < 1e-6 and abs(run.theta[-1]) < 1e-6


def test_no_plan_for_a_translation_says_how_far_it_moved():
    task = yaml.safe_load(DISK_TASK.read_text())
    task["goal"] = {"translation": [0.5, 0.3]}
    task["planner"] = {"budget": 1}
    with pytest.raises(fg.NoPlan) as e:
        fg.plan(task)
    assert str(e.value).startswith("reached 0° of 0° and a translation of (0, 0) of (0.5, 0.3): ")
