"""The package's surface: every public name of the type stubs exists in the module with
the same kind, every public function and class has a docstring, the error types' bases."""

import ast
import inspect
import pathlib

import fingergait as fg

STUB = pathlib.Path(fg.__file__).with_name("__init__.pyi")


def stub_names():
    tree = ast.parse(STUB.read_text())
    names = {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names[node.name] = node
        elif isinstance(node, ast.ImportFrom) and node.level > 0:  # the package's own names,
            for alias in node.names:                                 # not typing's
                names[alias.asname or alias.name] = node
        elif isinstance(node, (ast.AnnAssign, ast.Assign)):
            target = node.target if isinstance(node, ast.AnnAssign) else node.targets[0]
            names[target.id] = node
    return {k: v for k, v in names.items() if not k.startswith("_") or k == "__version__"}


def test_every_stub_name_exists_in_the_module():
    names = stub_names()
    assert {"fc", "fc_wrenches", "atlas", "load_scenario", "scenario_from_yaml", "run",
            "render", "plan", "Run", "Plan", "Scenario", "InputError", "RunError",
            "NoPlan", "Shape", "FcBatchResult", "fc_batch", "mu_critical",
            "mu_critical_batch"} <= set(names)
    for name, node in names.items():
        assert hasattr(fg, name), name
        obj = getattr(fg, name)
        if isinstance(node, ast.FunctionDef):
            assert inspect.isfunction(obj), name
            stub_params = [a.arg for a in node.args.args]
            assert list(inspect.signature(obj).parameters) == stub_params, name
        if isinstance(node, ast.ClassDef):
            assert inspect.isclass(obj), name
            for member in node.body:
                if isinstance(member, ast.FunctionDef):
                    assert hasattr(obj, member.name), f"{name}.{member.name}"
                elif isinstance(member, ast.AnnAssign):
                    assert member.target.id in obj.__annotations__ or hasattr(
                        obj, member.target.id), f"{name}.{member.target.id}"


def test_every_public_name_is_in_the_stubs_and_documented():
    names = stub_names()
    for name in fg.__all__:
        assert name in names, name
        obj = getattr(fg, name)
        assert inspect.getdoc(obj), name
        if inspect.isclass(obj):
            for attr, value in vars(obj).items():
                if not attr.startswith("_") and (callable(value) or isinstance(value, property)):
                    assert inspect.getdoc(value), f"{name}.{attr}"
    assert fg.__doc__ and fg._core.__doc__


def test_error_types():
    assert issubclass(fg.InputError, ValueError)
    assert issubclass(fg.RunError, Exception) and issubclass(fg.NoPlan, Exception)
    assert not issubclass(fg.RunError, ValueError)


def test_internal_errors_are_python_exceptions():
    # A C++ exception never reaches the interpreter: a bad argument type is a TypeError.
    import pytest
    with pytest.raises(TypeError):
        fg._core.fc(1, 0.3, [0.0, 1.0])


GOOD = '''
import numpy as np
import fingergait as fg

r = fg.fc("ellipse:4,2.5", mu=0.3, contacts=[0.0, 3.14159, 1.5])
ok: bool = r.force_closure
modes: list = r.modes
a: np.ndarray = fg.atlas("ellipse:4,2.5", mu=0.3, fingers=2, res=64, u3=None)
b: bool = fg.fc_wrenches(np.zeros((3, 3)))
c: bool = fg.fc(obj="circle:1", mu=0.3, contacts=[0.0, 1.0]).force_closure
run = fg.run(fg.load_scenario("s.yaml"))
t: np.ndarray = run.t
run.write("out", frames=False, size=(10, 10))
run.write(path="out")
fg.render("out", size=(1, 2), frames=3, only=["sheet"])
fg.render(path="out")
p = fg.plan({"goal": {"rotation_deg": 90}})
text: str = p.yaml
sc: fg.Scenario = p.scenario
same: fg.Scenario = run.scenario
for phase in sc.phases:
    if isinstance(phase, fg.RollPhase):
        deg: float = phase.rotation_deg
    elif isinstance(phase, fg.GaitPhase):
        finger: int = phase.finger
        u: "float | None" = phase.u
    else:
        force: "float | None" = phase.max_holding_force
n: int = len(sc.phases)
try:
    p.run()
except fg.RunError as e:
    kind: str = e.kind
    partial: fg.Run = e.run
shape = fg.Shape("ellipse:4,2.5")
rho: float = shape.max_radius
points: np.ndarray = shape.point(np.zeros(4))
kappa = shape.curvature([0.0, 1.0])
same_fc: bool = fg.fc(shape, 0.3, [0.0, 1.0]).force_closure
batch: fg.FcBatchResult = fg.fc_batch(shape, mu=0.3, contacts=np.zeros((2, 3)), threads=2)
closed: np.ndarray = batch.force_closure
row_modes: list = batch.modes_of(0)
mu_star: float = fg.mu_critical("circle:1", [0.0, 1.0])
mu_stars: np.ndarray = fg.mu_critical_batch(shape, [[0.0, 1.0]], threads=1)
a2: np.ndarray = fg.atlas(shape, 0.3, fingers=2, res=64)
'''
# Each line from 3 on is one error: old names, a wrong type, the removed and read-only ones.
BAD = '''
import fingergait as fg
fg.fc("circle:1", mu="0.3", contacts=[0.0, 1.0])
fg.atlas("circle:1", 0.3, fingers=2, res=64, slices=1.0)
x: str = fg.run("s.yaml").t
fg.fc(object="circle:1", mu=0.3, contacts=[0.0, 1.0])
fg.atlas("circle:1", 0.3, slice=1.0)
fg.render(dir="out")
text: str = fg.plan("t.yaml").scenario
n: int = fg.load_scenario("s.yaml").phases
fg.load_scenario("s.yaml").phases[0].duration = 2.0
f: bool = fg.plan("t.yaml").found
fg.fc_batch("circle:1", 0.3, [[0.0, 1.0]], threads="2")
fg.mu_critical(3, [0.0, 1.0])
r: str = fg.Shape("circle:1").max_radius
fg.fc_batch(obj="circle:1", mu=0.3, contacts=[[0.0, 1.0]])
'''


def test_stubs_type_check(tmp_path):
    # mypy (Debian's) against the stubs: the good calls pass, each bad one is an error.
    import subprocess
    import sys
    (tmp_path / "good.py").write_text(GOOD)
    (tmp_path / "bad.py").write_text(BAD)
    # An installed package (site-packages, with py.typed) mypy finds itself; the build
    # tree's it finds through MYPYPATH, which must not name a site directory.
    env = {"PATH": "/usr/bin:/bin"}
    if STUB.parents[1].name not in ("site-packages", "dist-packages"):
        env["MYPYPATH"] = str(STUB.parents[1])
    r = subprocess.run([sys.executable, "-m", "mypy", "--no-incremental", "--cache-dir",
                        str(tmp_path / "cache"), "good.py", "bad.py"], cwd=tmp_path,
                       capture_output=True, text=True, check=False, env=env)
    assert r.returncode == 1, r.stdout + r.stderr  # 1: errors found (2 would be a crash)
    errors = [line for line in r.stdout.splitlines() if ": error:" in line]
    assert all(line.startswith("bad.py:") for line in errors), r.stdout
    assert sorted({int(line.split(":")[1]) for line in errors}) == list(range(3, 17)), r.stdout
