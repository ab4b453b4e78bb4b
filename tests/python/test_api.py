"""The package's conventions (issue 24): no parameter named after a Python builtin, the
former names still accepted as keywords with a DeprecationWarning, numpydoc docstrings
(Parameters, Returns, Raises, Examples) on every public function, class and method whose
examples hold when run, Plan.scenario of Run.scenario's type, and no always-true
attribute."""

import builtins
import dataclasses
import doctest
import inspect
import os
import warnings

import numpy as np
import pytest

import fingergait as fg
import fingergait._batch
import fingergait._plan
import fingergait._run
import fingergait._scenario
import fingergait.errors
from conftest import DISK_TASK, EXAMPLE, SOURCE_DIR

BUILTINS = set(dir(builtins))


def public_callables():
    """(name, callable) of every public function of the package and every public method
    and property of its public classes."""
    for name in fg.__all__:
        obj = getattr(fg, name)
        if inspect.isfunction(obj):
            yield name, obj
        elif inspect.isclass(obj):
            yield name, obj
            for attr, value in vars(obj).items():
                if attr.startswith("_") and attr != "__init__":
                    continue
                if isinstance(value, property):
                    yield f"{name}.{attr}", value.fget
                elif inspect.isfunction(value):
                    yield f"{name}.{attr}", value


@pytest.mark.parametrize("name,obj", list(public_callables()), ids=lambda x: str(x)[:40])
def test_no_parameter_is_named_after_a_builtin(name, obj):
    if inspect.isclass(obj):
        if not dataclasses.is_dataclass(obj):
            return  # its __init__ is listed on its own
        params = [f.name for f in dataclasses.fields(obj)]
    else:
        params = list(inspect.signature(obj).parameters)
    assert not [p for p in params if p in BUILTINS], (name, params)


def test_the_module_core_has_no_builtin_parameter_names():
    # The extension's own signatures, which pybind11 writes into the docstrings: its
    # functions and the methods of its classes.
    import re
    routines = [getattr(fg._core, n) for n in dir(fg._core) if not n.startswith("_")]
    for cls in [r for r in routines if inspect.isclass(r)]:
        routines += [getattr(cls, n) for n in dir(cls) if not n.startswith("_")]
    checked = 0
    for routine in routines:
        doc = getattr(routine, "__doc__", None) or ""
        first = doc.splitlines()[0] if doc else ""
        if not re.match(r"^\w+\(", first):
            continue
        params = re.findall(r"[(,] ?(\w+):", first)
        assert not [p for p in params if p in BUILTINS], first
        checked += 1
    assert checked >= 10


# (call, the deprecated keyword, the new one): each the same result, with a warning.
def _fc(**kw):
    return fg.fc(mu=0.3, contacts=[0.0, 3.14159, 1.5], **kw)


def _atlas(**kw):
    return fg.atlas(mu=0.3, fingers=3, res=16, **kw)


def test_fc_accepts_object_with_a_warning():
    new = _fc(obj="ellipse:4,2.5")
    with pytest.warns(DeprecationWarning, match=r"fc\(\): the keyword 'object' is deprecated, "
                                                r"use 'obj'"):
        old = _fc(object="ellipse:4,2.5")
    assert old == new and new.force_closure
    assert fg.fc("ellipse:4,2.5", 0.3, [0.0, 3.14159, 1.5]) == new  # positional as ever


def test_atlas_accepts_object_and_slice_with_warnings():
    new = _atlas(obj="ellipse:4,2.5", u3=1.5)
    with pytest.warns(DeprecationWarning) as record:
        old = _atlas(object="ellipse:4,2.5", slice=1.5)
    assert sorted(str(w.message) for w in record) == [
        "atlas(): the keyword 'object' is deprecated, use 'obj'",
        "atlas(): the keyword 'slice' is deprecated, use 'u3'"]
    assert np.array_equal(old, new) and new.shape == (16, 16)
    with pytest.warns(DeprecationWarning), pytest.raises(fg.InputError, match="^u3: "):
        _atlas(obj="ellipse:4,2.5", slice=float("nan"))  # the message names the new keyword


def test_both_names_at_once_is_a_type_error():
    with pytest.raises(TypeError, match="got both 'obj' and its deprecated name 'object'"):
        _fc(obj="circle:1", object="circle:1")


def test_no_warning_with_the_new_names(tmp_path):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        _fc(obj="ellipse:4,2.5")
        _atlas(obj="ellipse:4,2.5", u3=1.0)
        run = fg.run(SOURCE_DIR / "scenarios" / "circle_roll.yaml")
        run.write(path=tmp_path / "r", frames=False)
        fg.render(path=tmp_path / "r", size=(40, 30), frames=1, only=["sheet"])


def test_write_and_render_accept_dir_with_a_warning(tmp_path):
    run = fg.run(SOURCE_DIR / "scenarios" / "circle_roll.yaml")
    with pytest.warns(DeprecationWarning, match=r"Run.write\(\): the keyword 'dir' is "
                                                r"deprecated, use 'path'"):
        run.write(dir=tmp_path / "old", frames=False)
    run.write(tmp_path / "new", frames=False)
    for name in ("trajectory.csv", "scenario.yaml"):
        assert (tmp_path / "old" / name).read_bytes() == (tmp_path / "new" / name).read_bytes()
    with pytest.warns(DeprecationWarning, match=r"render\(\): the keyword 'dir' is "
                                                r"deprecated, use 'path'"):
        fg.render(dir=tmp_path / "old", size=(40, 30), frames=1, only=["sheet"])
    assert (tmp_path / "old" / "contact_sheet.png").exists()
    with pytest.raises(fg.InputError, match="^path '.*' is not a directory"):
        fg.render(tmp_path / "missing")


def test_signatures_show_only_the_new_names():
    assert list(inspect.signature(fg.fc).parameters) == ["obj", "mu", "contacts"]
    assert list(inspect.signature(fg.atlas).parameters) == [
        "obj", "mu", "fingers", "res", "u3", "threads"]
    assert list(inspect.signature(fg.render).parameters)[0] == "path"
    assert list(inspect.signature(fg.Run.write).parameters)[:2] == ["self", "path"]
    assert "obj : str" in fg.fc.__doc__ and "u3 : float" in fg.atlas.__doc__


# ---- numpydoc ----

def section(doc, title):
    return f"\n{title}\n{'-' * len(title)}\n" in "\n" + inspect.cleandoc(doc) + "\n"


FUNCTIONS = [n for n in fg.__all__ if inspect.isfunction(getattr(fg, n))]
CLASSES = [n for n in fg.__all__ if inspect.isclass(getattr(fg, n))]


@pytest.mark.parametrize("name", FUNCTIONS)
def test_functions_have_numpydoc_sections(name):
    func = getattr(fg, name)
    doc = func.__doc__
    for title in ("Parameters", "Returns", "Raises", "Examples"):
        assert section(doc, title), (name, title)
    # Every parameter documented, by its current name.
    for param in inspect.signature(func).parameters:
        assert f"\n{param} : " in inspect.cleandoc(doc), (name, param)


@pytest.mark.parametrize("name", CLASSES)
def test_classes_have_numpydoc_sections(name):
    cls = getattr(fg, name)
    doc = cls.__doc__
    assert section(doc, "Examples"), name
    assert section(doc, "Attributes") or section(doc, "Parameters"), name
    for attr, value in vars(cls).items():
        if attr.startswith("_") or not inspect.isfunction(value):
            continue
        mdoc = value.__doc__
        assert mdoc and section(mdoc, "Returns") and section(mdoc, "Examples"), (name, attr)
        params = [p for p in inspect.signature(value).parameters if p != "self"]
        if params:
            assert section(mdoc, "Parameters"), (name, attr)
            for param in params:
                assert f"\n{param} : " in inspect.cleandoc(mdoc), (name, attr, param)


def test_help_shows_the_docstring():
    import pydoc
    text = pydoc.render_doc(fg.fc, renderer=pydoc.plaintext)
    assert "fc(obj: 'Union[str, Shape]', mu: 'float', contacts: 'Sequence[float]')" in text
    assert "Parameters\n    ----------" in text and "Examples\n    --------" in text


# The modules whose names the package exports.
EXPORTING_MODULES = (fingergait.errors, fingergait._batch, fingergait._scenario, fingergait._run,
                     fingergait._plan)


def docstring_examples():
    finder = doctest.DocTestFinder(exclude_empty=True)
    tests = [t for module in (fg,) + EXPORTING_MODULES for t in finder.find(module)]
    return [pytest.param(t, id=t.name) for t in sorted(tests, key=lambda t: t.name)
            if t.examples]


@pytest.mark.parametrize("test", docstring_examples())
def test_docstring_examples_hold(test, tmp_path, monkeypatch):
    # Run in an empty directory that sees the source tree's scenarios (what they name).
    (tmp_path / "scenarios").symlink_to(SOURCE_DIR / "scenarios")
    monkeypatch.chdir(tmp_path)
    test.globs.update(fg=fg, np=np, dataclasses=dataclasses)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    out = []
    result = runner.run(test, out=out.append)
    assert result.failed == 0, "".join(out)


def test_every_public_docstring_has_examples():
    names = {t.name.split(".", 1)[1] for t in doctest.DocTestFinder().find(fg) if t.examples}
    for module in EXPORTING_MODULES:  # names defined there, exported
        names |= {t.name.split(".", 2)[2] for t in doctest.DocTestFinder().find(module)
                  if t.examples}
    assert set(fg.__all__) <= names, set(fg.__all__) - names


# ---- Plan.scenario, always-true attributes ----

@pytest.fixture(scope="module")
def disk_plan():
    return fg.plan(DISK_TASK)


def test_plan_scenario_is_run_scenario_type(disk_plan):
    run = fg.run(EXAMPLE)
    assert type(disk_plan.scenario) is type(run.scenario) is fg.Scenario
    replay = disk_plan.run()
    assert type(replay.scenario) is fg.Scenario
    assert replay.scenario.yaml == disk_plan.scenario.yaml
    # The plan's text is plan.yaml's: its scenario is that text read back.
    assert isinstance(disk_plan.yaml, str) and disk_plan.yaml.startswith("# A plan found")
    assert fg.scenario_from_yaml(disk_plan.yaml, "x.yaml").yaml == disk_plan.scenario.yaml
    assert disk_plan.scenario.source == os.path.join(os.path.dirname(str(DISK_TASK)),
                                                     "plan.yaml")


def test_plan_found_is_deprecated(disk_plan):
    # A Plan exists only when a plan was found: its `found` could only ever be True.
    assert "found" not in fg.Plan.__annotations__
    with pytest.warns(DeprecationWarning, match="Plan.found is always True"):
        assert disk_plan.found is True
    stub = (fg.__file__[:-len("__init__.py")] + "__init__.pyi")
    assert "def found" not in open(stub).read()


def test_run_failure_is_meaningful():
    # Run.failure is None for a returned run, set for the partial run a RunError carries.
    text = (SOURCE_DIR / "scenarios" / "circle_roll.yaml").read_text()
    assert fg.run(fg.scenario_from_yaml(text, "ok.yaml")).failure is None
    with pytest.raises(fg.RunError) as e:
        fg.run(fg.scenario_from_yaml(text + "integrator: {max_steps: 5}\n", "fails.yaml"))
    assert e.value.run.failure["kind"] == "solver"
