"""fg.fc and fg.fc_wrenches against `fingergait fc` on the same inputs, and their errors."""

import json

import numpy as np
import pytest

import fingergait as fg


@pytest.mark.parametrize("spec,mu,contacts", [
    ("ellipse:4,2.5", 0.3, [0.0, 3.14159, 1.5]),
    ("ellipse:4,2.5", 0.3, [0.0, 1.0]),
    ("circle:2", 0.7, [0.5, 2.5, 4.0, 5.5]),
    ("superellipse:3,2,4", 0.2, [0.1, 1.7, 3.3, 4.9]),
])
def test_fc_agrees_with_the_cli(cli, spec, mu, contacts):
    r = fg.fc(spec, mu=mu, contacts=contacts)
    out = cli("fc", "--object", spec, "--mu", repr(mu),
              "--contacts", ",".join(repr(u) for u in contacts), "--json")
    assert out.returncode == 0, out.stderr
    expected = json.loads(out.stdout)
    assert isinstance(r.force_closure, bool)
    assert r.force_closure == expected["force_closure"]
    assert r.modes == [tuple(m) for m in expected["modes"]]
    assert all(isinstance(m, tuple) for m in r.modes)
    assert r.epsilon == expected["epsilon"]  # the same double


def test_fc_readme_example():
    r = fg.fc("ellipse:4,2.5", mu=0.3, contacts=[0.0, 3.14159, 1.5])
    assert r.force_closure and r.modes == [(1, 2)]
    assert r.epsilon == 0.20751195121808486
    fc, modes, eps = r  # a named tuple
    assert (fc, modes, eps) == (r.force_closure, r.modes, r.epsilon)


@pytest.mark.parametrize("kwargs,cli_args", [
    (dict(obj="ellipse:4", mu=0.3, contacts=[0, 1]),
     ["--object", "ellipse:4", "--mu", "0.3", "--contacts", "0,1"]),
    (dict(obj="ellipse:4,2.5", mu=0.3, contacts=[0.5]),
     ["--object", "ellipse:4,2.5", "--mu", "0.3", "--contacts", "0.5"]),
    (dict(obj="ellipse:4,2.5", mu=0.3, contacts=[0, 6.283185307179586]),
     ["--object", "ellipse:4,2.5", "--mu", "0.3", "--contacts", "0,6.283185307179586"]),
    (dict(obj="nonsense", mu=0.3, contacts=[0, 1]),
     ["--object", "nonsense", "--mu", "0.3", "--contacts", "0,1"]),
])
def test_fc_input_errors_carry_the_cli_message(cli, kwargs, cli_args):
    out = cli("fc", *cli_args)
    assert out.returncode == 2
    message = out.stderr.strip().removeprefix("fingergait: ")
    with pytest.raises(fg.InputError) as e:
        fg.fc(**kwargs)
    # The flag's name is the keyword's: "--contacts: …" is "contacts: …".
    assert str(e.value) == message.replace("--contacts", "contacts")
    assert isinstance(e.value, ValueError)


@pytest.mark.parametrize("mu", [0.0, -1.0, float("nan"), float("inf"), 1e7])
def test_fc_refuses_a_bad_mu(mu):
    with pytest.raises(fg.InputError, match="^mu: "):
        fg.fc("circle:1", mu=mu, contacts=[0, 3])


def test_fc_refuses_non_finite_contacts():
    with pytest.raises(fg.InputError, match="contacts: contact 2 must be finite"):
        fg.fc("circle:1", mu=0.5, contacts=[0, float("nan")])


def test_fc_wrenches_agrees_with_the_cli(cli):
    rng = np.random.default_rng(12)
    for m in (3, 4, 6, 10, 25):
        for _ in range(4):
            w = rng.normal(size=(m, 3))
            text = "".join(f"{a!r} {b!r} {c!r}\n" for a, b, c in w)
            out = cli("fc", "--wrenches", "-", input=text)
            assert out.returncode == 0, out.stderr
            assert fg.fc_wrenches(w) == json.loads(out.stdout)["force_closure"]


def test_fc_wrenches_known_answers():
    # The six unit wrenches ±e_i positively span R^3; dropping one does not.
    basis = np.vstack([np.eye(3), -np.eye(3)])
    assert fg.fc_wrenches(basis) is True
    assert fg.fc_wrenches(basis[:5]) is False
    assert fg.fc_wrenches(basis.astype(np.float32)) is True  # any float array
    assert fg.fc_wrenches(np.asfortranarray(basis)) is True
    assert fg.fc_wrenches(basis.tolist()) is True


@pytest.mark.parametrize("bad,match", [
    (np.zeros((4, 2)), r"expected an \(m, 3\) array"),
    (np.zeros(3), r"got shape \(3,\)"),
    (np.zeros((0, 3)), "no wrenches"),
    (np.array([[1.0, 0.0, np.nan]]), "row 0 is not finite"),
])
def test_fc_wrenches_refuses_bad_arrays(bad, match):
    with pytest.raises(fg.InputError, match=match):
        fg.fc_wrenches(bad)
