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
        elif isinstance(node, ast.ImportFrom):
            for alias in node.names:
                names[alias.asname or alias.name] = node
        elif isinstance(node, (ast.AnnAssign, ast.Assign)):
            target = node.target if isinstance(node, ast.AnnAssign) else node.targets[0]
            names[target.id] = node
    return {k: v for k, v in names.items() if not k.startswith("_") or k == "__version__"}


def test_every_stub_name_exists_in_the_module():
    names = stub_names()
    assert {"fc", "fc_wrenches", "atlas", "load_scenario", "scenario_from_yaml", "run",
            "render", "plan", "Run", "Plan", "Scenario", "InputError", "RunError",
            "NoPlan"} <= set(names)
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
