"""Scenario.phases: the phases of a scenario as read-only dataclasses of their kind and their
fields, named by the YAML keys (record/scenario_yaml.h), every default filled in, checked
against the YAML text of the shipped scenarios and against scenario.yaml's resolved text."""

import dataclasses
import math

import pytest
import yaml

import fingergait as fg
from conftest import SOURCE_DIR

SCENARIOS = SOURCE_DIR / "scenarios"

# The defaults of a key left out (sim/scenario.h's member initialisers; a slide's mu_kinetic
# is the scenario's mu).
DEFAULTS = {
    "roll": {"rotation_deg": 0.0, "center": (0.0, 0.0), "translation": (0.0, 0.0),
             "duration": 1.0, "rolling_weight": 0.0, "until": "end"},
    "gait": {"duration": 0.5, "lift": 0.3, "settle": 0.0, "samples": 30, "seed": 1, "via": (),
             "via_joints_deg": (), "phi3_deg": None, "elbow": None, "joints_deg": None},
    "slide": {"duration": 1.0, "normal_force": 1.0, "rotation_deg": 0.0,
              "center": (0.0, 0.0), "translation": (0.0, 0.0), "rolling_weight": 0.0,
              "until": "end", "max_holding_force": None},
}
TYPES = {"roll": fg.RollPhase, "gait": fg.GaitPhase, "slide": fg.SlidePhase}


def as_python(value):
    """A YAML value as a phase holds it: lists as tuples, numbers as they are."""
    if isinstance(value, list):
        return tuple(as_python(v) for v in value)
    return value


def expected_phases(text):
    """The phases of a scenario's YAML text, each a dict of every field: the keys given in
    the text, the defaults for the others."""
    doc = yaml.safe_load(text)
    out = []
    for entry in doc["phases"]:
        (kind, fields), = entry.items()
        d = {"kind": kind, **DEFAULTS[kind]}
        if kind == "slide":
            d["mu_kinetic"] = doc["mu"]
        if kind == "gait" and fields.get("u") is not None and "phi3_deg" in fields:
            d["elbow"] = 1  # elbow defaults to 1 beside a given phi3_deg
        d.update({k: as_python(v) for k, v in fields.items()})
        out.append(d)
    return out


def assert_phases_equal(phases, expected):
    assert len(phases) == len(expected)
    for i, (phase, want) in enumerate(zip(phases, expected)):
        assert type(phase) is TYPES[want["kind"]], i
        got = dataclasses.asdict(phase)
        assert set(got) == set(want), (i, set(got) ^ set(want))
        for key, value in want.items():
            # Exactly the number the file gives (an angle's degrees too, not the radians
            # converted back); an int in the file is an int-valued float here.
            assert got[key] == value, (i, key, got[key], value)
            assert type(got[key]) is type(value) or isinstance(value, int), (i, key)


@pytest.mark.parametrize("name", ["ellipse_rotate_120.yaml", "ellipse_slide.yaml"])
def test_phases_of_the_shipped_scenarios_equal_their_yaml(name):
    path = SCENARIOS / name
    sc = fg.load_scenario(path)
    assert_phases_equal(sc.phases, expected_phases(path.read_text()))


def test_ellipse_rotate_120_phases_spelled_out():
    phases = fg.load_scenario(SCENARIOS / "ellipse_rotate_120.yaml").phases
    assert len(phases) == 17
    assert [p.kind for p in phases] == ["roll", "gait", "gait", "gait"] * 4 + ["roll"]
    roll = phases[0]
    assert roll == fg.RollPhase(kind="roll", rotation_deg=24.0, center=(0.0, 0.0),
                                translation=(0.0, 0.0), duration=1.0, rolling_weight=3.0,
                                until="end")
    put_down = phases[1]
    assert (put_down.finger, put_down.u, put_down.phi3_deg, put_down.elbow) == (
        3, 1.2740903539558606, -78.815634, 1)
    assert (put_down.duration, put_down.lift, put_down.samples) == (0.5, 0.3, 20)
    assert put_down.settle == 0.0
    assert put_down.joints_deg is None and put_down.via == () and put_down.seed == 1
    parked = phases[3]
    assert parked.u is None and parked.phi3_deg is None and parked.elbow is None
    assert parked.joints_deg == (-60.0, 140.0, 80.0)
    assert phases[5].elbow == -1 and phases[5].phi3_deg == -95.857167
    assert phases[11].joints_deg == (30.0, 120.0, 100.0)


def test_ellipse_slide_phases_spelled_out():
    sc = fg.load_scenario(SCENARIOS / "ellipse_slide.yaml")
    assert [p.kind for p in sc.phases] == ["roll", "gait", "slide", "gait", "roll"]
    slide = sc.phases[2]
    assert slide == fg.SlidePhase(
        kind="slide", finger=1, u=1.7976891295541595, duration=0.5, normal_force=1.0,
        mu_kinetic=0.3, rotation_deg=0.0, center=(0.0, 0.0), translation=(0.0, 0.0),
        rolling_weight=10.0, until="end", max_holding_force=None)
    assert slide.mu_kinetic == sc.mu  # the default


def test_phases_are_read_only():
    sc = fg.load_scenario(SCENARIOS / "ellipse_slide.yaml")
    with pytest.raises(dataclasses.FrozenInstanceError):
        sc.phases[0].duration = 2.0
    assert isinstance(sc.phases, tuple)
    with pytest.raises(AttributeError):
        sc.phases = ()
    # A fresh tuple each time: nothing a caller does to one reaches the scenario.
    assert sc.phases == sc.phases and sc.phases is not sc.phases


# Every optional form: until: event, a bounded holding force, via and via_joints_deg, a gait
# whose posture the engine chooses.
FORMS = (SOURCE_DIR / "tests/support/three_fingers_on_ellipse.yaml").read_text() + """phases:
  - slide: {finger: 3, u: 0.9, duration: 1.0, normal_force: 1.5, max_holding_force: 7,
            until: event, mu_kinetic: 0.2}
  - roll: {rotation_deg: -12.5, center: [0.5, -1], translation: [0.25, 0], until: event,
           rolling_weight: 3}
  - gait: {finger: 3, u: null, joints_deg: [-60, 130, 80], via_joints_deg: [[-50, 120, 80]]}
  - gait: {finger: 3, u: 0.9, via: [[3, 4], [4.5, 2]], seed: 7, samples: 12}
"""


def test_every_optional_form():
    sc = fg.scenario_from_yaml(FORMS, "forms.yaml")
    assert_phases_equal(sc.phases, expected_phases(FORMS))
    slide, roll, park, gait = sc.phases
    assert slide.until == "event" and slide.max_holding_force == 7.0
    assert roll.rotation_deg == -12.5 and roll.center == (0.5, -1.0)
    assert park.via_joints_deg == ((-50.0, 120.0, 80.0),) and park.via == ()
    assert gait.via == ((3.0, 4.0), (4.5, 2.0)) and gait.seed == 7
    assert gait.phi3_deg is None and gait.elbow is None  # the engine chooses


def resolved_cases():
    files = sorted(SCENARIOS.glob("*.yaml"))
    return [pytest.param(p, id=p.name) for p in files]


@pytest.mark.parametrize("path", resolved_cases())
def test_phases_equal_the_resolved_scenario_yaml(path):
    # scenario.yaml (Scenario.yaml) writes every field of every phase: what it writes the
    # phases hold, to the bit; what it leaves out (phi3_deg and elbow where the engine
    # chooses, joints_deg of a contact, empty via lists) they hold as None or ().
    sc = fg.load_scenario(path)
    resolved = yaml.safe_load(sc.yaml)["phases"]
    assert len(resolved) == len(sc.phases)
    for phase, entry in zip(sc.phases, resolved):
        (kind, fields), = entry.items()
        got = dataclasses.asdict(phase)
        assert got.pop("kind") == kind
        for key, value in got.items():
            if key in fields:
                want = as_python(fields[key])
                assert value == want and not (isinstance(value, float) and math.isnan(value)), \
                    (path.name, key, value, want)
            else:
                assert value in (None, ()), (path.name, key, value)
        assert set(fields) <= set(got), set(fields) - set(got)


def test_plan_and_run_scenarios_list_their_phases():
    p = fg.plan(SCENARIOS / "tasks" / "disk_three_fingers_90.yaml")
    kinds = [ph.kind for ph in p.scenario.phases]
    assert kinds.count("roll") == p.stats["rolls"] and kinds.count("gait") >= p.stats["gaits"]
    assert p.run().scenario.phases == p.scenario.phases
