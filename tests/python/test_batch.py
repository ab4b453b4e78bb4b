"""Batch queries from numpy (issue 23): fg.Shape's geometry against closed forms and its
equality (the same curve), fg.fc_batch equal to fg.fc on every row, fg.mu_critical_batch
equal to fg.mu_critical on every row and both against a bisection on the exact test of
wrenches formed here, their errors, threads, the released GIL and Ctrl-C."""

import os
import pickle
import signal
import threading
import time

import numpy as np
import pytest

import fingergait as fg

ELLIPSE = "ellipse:4,2.5"
A, B = 4.0, 2.5


def ellipse_points_file(path, count=48):
    """A points file on the ellipse (4, 2.5), counter-clockwise: a spline shape."""
    t = 2 * np.pi * np.arange(count) / count
    path.write_text("".join(f"{A * np.cos(x)!r} {B * np.sin(x)!r}\n" for x in t))
    return f"points:{path}"


def random_grasps(rng, rows, n):
    """Rows of n contacts: uniform ones, and as many near the n-gon (mostly force-closure),
    with some parameters beyond [0, 2 pi) (taken modulo 2 pi)."""
    uniform = rng.uniform(-2 * np.pi, 4 * np.pi, size=(rows - rows // 2, n))
    gon = 2 * np.pi * np.arange(n) / n + rng.uniform(0, 2 * np.pi, size=(rows // 2, 1))
    gon = gon + rng.normal(scale=0.3, size=gon.shape)
    return np.vstack([uniform, gon])


def mask(mode):
    return sum(1 << (finger - 1) for finger in mode)


# ---- Shape ----

def test_shape_geometry_is_the_ellipse_closed_form():
    s = fg.Shape(ELLIPSE)
    u = np.linspace(-7.0, 13.0, 35).reshape(7, 5)
    c, sn = np.cos(u), np.sin(u)
    p = s.point(u)
    assert p.shape == (7, 5, 2) and p.dtype == np.float64
    np.testing.assert_allclose(p, np.stack([A * c, B * sn], axis=-1), rtol=0, atol=1e-14)
    d1 = np.stack([-A * sn, B * c], axis=-1)
    t = d1 / np.linalg.norm(d1, axis=-1, keepdims=True)
    np.testing.assert_allclose(s.tangent(u), t, rtol=0, atol=1e-15)
    np.testing.assert_allclose(s.normal(u), np.stack([-t[..., 1], t[..., 0]], axis=-1),
                               rtol=0, atol=1e-15)
    kappa = A * B / (A**2 * sn**2 + B**2 * c**2) ** 1.5
    k = s.curvature(u)
    assert k.shape == (7, 5)
    np.testing.assert_allclose(k, kappa, rtol=1e-14, atol=0)
    # Scalars: a (2,) point and a float curvature.
    assert s.point(0.5).shape == (2,) and isinstance(s.curvature(0.5), float)
    assert s.curvature(0.0) == pytest.approx(A / B**2, rel=1e-15)
    assert s.max_radius == A
    # The perimeter: the trapezoidal rule on a periodic analytic integrand converges
    # geometrically (20000 nodes: to rounding).
    x = 2 * np.pi * np.arange(20000) / 20000
    perimeter = np.hypot(A * np.sin(x), B * np.cos(x)).mean() * 2 * np.pi
    assert s.perimeter == pytest.approx(perimeter, rel=1e-13)
    assert s.spec == ELLIPSE and repr(s) == "Shape('ellipse:4,2.5')"


def test_shape_of_a_circle_and_of_a_points_file(tmp_path):
    c = fg.Shape("circle:2")
    u = np.linspace(0, 6, 13)
    np.testing.assert_allclose(c.curvature(u), 0.5, rtol=1e-15)
    np.testing.assert_allclose(c.normal(u), -c.point(u) / 2, atol=1e-15)
    spline = fg.Shape(ellipse_points_file(tmp_path / "e.txt"))
    assert spline.spec.startswith("points:")
    # The spline through 48 points of the ellipse is close to it, and convex.
    on = spline.point(np.linspace(0, 2 * np.pi, 200))
    np.testing.assert_allclose((on[:, 0] / A) ** 2 + (on[:, 1] / B) ** 2, 1.0, atol=2e-4)
    assert (spline.curvature(np.linspace(0, 2 * np.pi, 200)) > 0).all()


def test_shape_is_usable_wherever_a_spec_is():
    s = fg.Shape(ELLIPSE)
    contacts = [0.0, 3.14159, 1.5]
    assert fg.fc(s, 0.3, contacts) == fg.fc(ELLIPSE, 0.3, contacts)
    assert fg.fc(obj=s, mu=0.3, contacts=contacts) == fg.fc(ELLIPSE, 0.3, contacts)
    assert np.array_equal(fg.atlas(s, 0.3, fingers=3, res=16, u3=1.0),
                          fg.atlas(ELLIPSE, 0.3, fingers=3, res=16, u3=1.0))
    assert fg.mu_critical(s, contacts) == fg.mu_critical(ELLIPSE, contacts)
    assert fg.Shape(s).spec == s.spec
    again = pickle.loads(pickle.dumps(s))
    assert isinstance(again, fg.Shape) and again.spec == s.spec
    assert np.array_equal(again.point([1.0, 2.0]), s.point([1.0, 2.0]))


def test_shapes_of_one_curve_are_equal_and_hash_alike():
    s = fg.Shape(ELLIPSE)
    same = [fg.Shape("ellipse:4.0,2.50"), fg.Shape("ellipse:4e0,25e-1"), fg.Shape(s),
            pickle.loads(pickle.dumps(s))]
    for t in same:
        assert t == s and s == t and not t != s and hash(t) == hash(s)
    assert len({s, *same}) == 1 and {s: 1}[same[0]] == 1
    # Other numbers, another kind (one circle, but parametrised by another curve's code),
    # a SPEC string: not equal.
    others = [fg.Shape("ellipse:2.5,4"), fg.Shape("ellipse:4,2.5000000000000004"),
              fg.Shape("circle:2"), fg.Shape("ellipse:2,2"), fg.Shape("superellipse:4,2.5,2")]
    for t in others:
        assert t != s and not t == s
    assert fg.Shape("circle:2") != fg.Shape("ellipse:2,2")
    assert len({s, *others}) == len(others) + 1
    assert s != ELLIPSE and ELLIPSE != s and s != 4


def test_shapes_of_a_points_file_are_equal_by_their_points(tmp_path, monkeypatch):
    spec = ellipse_points_file(tmp_path / "e.txt")
    s = fg.Shape(spec)
    # The same points: equal, whatever the path that names the file or how it is written.
    monkeypatch.chdir(tmp_path)
    by_relative_path = fg.Shape("points:e.txt")
    assert by_relative_path.spec != s.spec and by_relative_path == s
    assert hash(by_relative_path) == hash(s)
    text = (tmp_path / "e.txt").read_text()
    (tmp_path / "commented.txt").write_text("# the same points\n" + text.replace(" ", "  "))
    assert fg.Shape("points:commented.txt") == s
    # The file changed (the points scaled by 1.01) after s was parsed: another curve under
    # the same SPEC, and s keeps its own.
    points = np.loadtxt(tmp_path / "e.txt")
    np.savetxt(tmp_path / "e.txt", 1.01 * points, fmt="%.17g")
    changed = fg.Shape(spec)
    assert changed.spec == s.spec and changed != s
    assert changed.point(0.0)[0] != s.point(0.0)[0]
    assert fg.Shape(ellipse_points_file(tmp_path / "other.txt", count=47)) != s
    assert fg.Shape(ellipse_points_file(tmp_path / "same.txt")) == s


def test_shape_refuses_bad_input():
    with pytest.raises(fg.InputError) as e:
        fg.Shape("ellipse:4")
    with pytest.raises(fg.InputError) as f:
        fg.fc("ellipse:4", 0.3, [0, 1])
    assert str(e.value) == str(f.value) == "object 'ellipse:4': ellipse needs two numbers A,B"
    with pytest.raises(TypeError, match="^spec: expected a SPEC string, got int"):
        fg.Shape(3)
    s = fg.Shape("circle:1")
    with pytest.raises(fg.InputError, match=r"^u\[1\]: expected a finite number, got nan$"):
        s.point([0.0, np.nan])
    with pytest.raises(fg.InputError, match=r"^u\[1, 0\]: magnitude above 1e6 is absurd"):
        s.curvature([[0.0, 1.0], [2e6, 0.0]])
    with pytest.raises(fg.InputError, match=r"^u: expected a finite number, got inf$"):
        s.normal(np.inf)
    with pytest.raises(fg.InputError, match="^u: expected numbers"):
        s.tangent("north")
    with pytest.raises(TypeError, match="^shape: expected a SPEC string or a Shape, got int"):
        fg.fc_batch(3, 0.3, [[0.0, 1.0]])


# ---- fc_batch ----

@pytest.mark.parametrize("spec", [ELLIPSE, "circle:2", "superellipse:3,2,4", "points"])
def test_fc_batch_equals_fc_on_every_row(spec, tmp_path):
    if spec == "points":
        spec = ellipse_points_file(tmp_path / "e.txt")
    rng = np.random.default_rng(23)
    s = fg.Shape(spec)
    for n, rows in ((2, 60), (3, 120), (4, 80)):
        u = random_grasps(rng, rows, n)
        mu = 0.35
        r = fg.fc_batch(s if n != 3 else spec, mu, u)  # a Shape or the SPEC
        assert r.force_closure.shape == (rows,) and r.force_closure.dtype == np.bool_
        assert r.epsilon.shape == (rows,) and r.epsilon.dtype == np.float64
        assert r.modes.dtype == np.uint64 and r.modes.shape[0] == rows
        if n >= 3:
            assert 0 < r.force_closure.sum() < rows  # both verdicts are checked
        width = 0
        for i in range(rows):
            one = fg.fc(s, mu, u[i])
            assert r.force_closure[i] == one.force_closure, (n, i)
            assert r.epsilon[i] == one.epsilon, (n, i)  # the same double
            assert r.modes_of(i) == one.modes, (n, i)
            expected = [mask(m) for m in one.modes]
            assert list(r.modes[i]) == expected + [0] * (r.modes.shape[1] - len(expected))
            width = max(width, len(one.modes))
        assert r.modes.shape[1] == width  # one column a mode slot, as many as needed
        assert not np.isnan(r.epsilon).any() and (r.epsilon[~r.force_closure] == 0).all()


def test_fc_batch_takes_any_float_array_layout():
    rng = np.random.default_rng(5)
    u = rng.uniform(0, 2 * np.pi, size=(300, 6))
    expected = fg.fc_batch(ELLIPSE, 0.3, np.ascontiguousarray(u[:, ::2]))
    for layout in (u[:, ::2], u[:, ::2].copy(order="F")):
        for a, b in zip(fg.fc_batch(ELLIPSE, 0.3, layout), expected):
            assert np.array_equal(a, b)
    single = u[:, ::2].astype(np.float32)  # converted to float64, as fc converts a float
    for a, b in zip(fg.fc_batch(ELLIPSE, 0.3, single),
                    fg.fc_batch(ELLIPSE, 0.3, single.astype(np.float64))):
        assert np.array_equal(a, b)
    assert fg.fc_batch(ELLIPSE, 0.3, [[0, 3], [1, 4]]).force_closure.tolist() == [
        fg.fc(ELLIPSE, 0.3, [0, 3]).force_closure, fg.fc(ELLIPSE, 0.3, [1, 4]).force_closure]
    empty = fg.fc_batch(ELLIPSE, 0.3, np.zeros((0, 3)))
    assert [a.shape for a in empty] == [(0,), (0, 0), (0,)]
    assert fg.mu_critical_batch(ELLIPSE, np.zeros((0, 2))).shape == (0,)


def test_threads_do_not_change_the_results():
    rng = np.random.default_rng(11)
    u = random_grasps(rng, 20000, 4)
    s = fg.Shape(ELLIPSE)
    one = fg.fc_batch(s, 0.3, u, threads=1)
    for threads in (2, 3, 0):
        other = fg.fc_batch(s, 0.3, u, threads=threads)
        for a, b in zip(one, other):
            assert a.dtype == b.dtype and a.tobytes() == b.tobytes()
    m = fg.mu_critical_batch(s, u[:3000], threads=1)
    assert m.tobytes() == fg.mu_critical_batch(s, u[:3000], threads=2).tobytes()


# ---- mu_critical ----

def ellipse_wrenches(u, mu):
    """The edge wrenches of contacts u on the ellipse (4, 2.5), formed here from the closed
    form (wrench.h's definitions): f = n +- mu t, w = [f; p x f]."""
    u = np.asarray(u, dtype=float)
    p = np.stack([A * np.cos(u), B * np.sin(u)], axis=-1)
    d1 = np.stack([-A * np.sin(u), B * np.cos(u)], axis=-1)
    t = d1 / np.linalg.norm(d1, axis=-1, keepdims=True)
    n = np.stack([-t[:, 1], t[:, 0]], axis=-1)
    f = np.concatenate([n + mu * t, n - mu * t])
    q = np.concatenate([p, p])
    return np.column_stack([f, q[:, 0] * f[:, 1] - q[:, 1] * f[:, 0]])


def bisected_mu_critical(u, hi=1e4, steps=90):
    """mu* by bisection of [0, hi] on the exact test of ellipse_wrenches (fg.fc_wrenches):
    force closure is monotone in mu; inf when not force-closure at hi."""
    if not fg.fc_wrenches(ellipse_wrenches(u, hi)):
        return np.inf
    lo = 0.0
    for _ in range(steps):
        mid = 0.5 * (lo + hi)
        if fg.fc_wrenches(ellipse_wrenches(u, mid)):
            hi = mid
        else:
            lo = mid
    return hi


@pytest.mark.parametrize("n", [2, 3, 4])
def test_mu_critical_batch_equals_mu_critical_and_a_bisection(n):
    rng = np.random.default_rng(100 + n)
    u = random_grasps(rng, 40, n)
    s = fg.Shape(ELLIPSE)
    m = fg.mu_critical_batch(s, u)
    assert m.shape == (40,) and m.dtype == np.float64 and not np.isnan(m).any()
    assert np.isfinite(m).sum() >= 10
    for i in range(len(u)):
        assert m[i] == fg.mu_critical(s, u[i]), i  # the same double
        ref = bisected_mu_critical(u[i])
        if np.isinf(ref):
            assert np.isinf(m[i]), i
            continue
        assert abs(m[i] - ref) <= 1e-8 * ref + 1e-15, (i, m[i], ref)
        if m[i] > 1e-6:  # fg.fc's own verdict on either side
            assert fg.fc(s, m[i] * (1 + 1e-6), u[i]).force_closure, i
            assert not fg.fc(s, m[i] * (1 - 1e-6), u[i]).force_closure, i


def test_fc_batch_and_mu_critical_batch_agree():
    # Force-closure at mu iff mu > mu* (up to the 1e-9 of mu*'s bracket).
    rng = np.random.default_rng(7)
    u = random_grasps(rng, 20000, 3)
    m = fg.mu_critical_batch(ELLIPSE, u)
    for mu in (0.1, 0.4):
        fc = fg.fc_batch(ELLIPSE, mu, u).force_closure
        clear = np.abs(m - mu) > 1e-8 * mu
        assert clear.sum() > 19900
        assert np.array_equal(fc[clear], (m < mu)[clear])


# ---- bad input ----

def message(call):
    with pytest.raises(fg.InputError) as e:
        call()
    return str(e.value)


@pytest.mark.parametrize("func", ["fc_batch", "mu_critical_batch"])
def test_batch_input_errors_name_the_argument_and_the_row(func):
    call = {"fc_batch": lambda c, **kw: fg.fc_batch(ELLIPSE, 0.3, c, **kw),
            "mu_critical_batch": lambda c, **kw: fg.mu_critical_batch(ELLIPSE, c, **kw)}[func]
    assert message(lambda: call([0.0, 1.0, 2.0])) == (
        "contacts: expected an (N, n) array, one grasp of n contact parameters a row, "
        "got shape (3,)")
    assert message(lambda: call(3.0)) == (
        "contacts: expected an (N, n) array, one grasp of n contact parameters a row, "
        "got shape ()")
    assert message(lambda: call(np.zeros((4, 1)))) == (
        "contacts: need at least two contacts a row, got shape (4, 1)")
    assert message(lambda: call(np.zeros((2, 65)))) == (
        "contacts: at most 64 contacts a row, got shape (2, 65)")
    assert message(lambda: call([[0.0, 1.0], [2.0]])).startswith(
        "contacts: expected an (N, n) array of numbers")
    assert message(lambda: call([[0.0, 1.0]], threads=-1)) == (
        "threads: must be 0 (all) or more, got -1")
    # Values that are not real numbers are refused, not converted (a complex array's real
    # part, a masked array without its mask, text parsed as numbers).
    for bad, got in (([[0.5 + 1j, 1.0]], "values of dtype complex128"),
                     ([["0.5", "1.0"]], "values of dtype <U3"),
                     ([[True, False]], "values of dtype bool"),
                     (None, "None")):
        assert message(lambda: call(bad)) == (
            f"contacts: expected an (N, n) array of numbers, got {got}")
    masked = np.ma.masked_array([[0.0, 3.0]], mask=[[False, True]])
    assert message(lambda: call(masked)).startswith(
        "contacts: expected an (N, n) array of numbers, got a masked array")
    # A bad row: fc's message for those contacts, named by the row (the lowest bad one,
    # however the rows are spread over threads).
    u = np.random.default_rng(3).uniform(0, 2 * np.pi, size=(100000, 3))
    u[70001, 0] = np.nan
    u[5, 1] = np.nan
    u[6, 2] = 1e7
    u[40000, 2] = u[40000, 0] + 2 * np.pi
    for threads in (1, 2):
        assert message(lambda: call(u, threads=threads)) == (
            "contacts: row 5: contact 2 must be finite and at most 1e6 in magnitude, got nan")
    for row in (6, 40000, 70001):
        with pytest.raises(fg.InputError) as one:
            fg.fc(ELLIPSE, 0.3, u[row])
        assert message(lambda: call(u[row:row + 1])) == str(one.value).replace(
            "contacts: ", "contacts: row 0: ", 1)
    assert message(lambda: call(u[6:])).startswith("contacts: row 0: contact 3 must be finite")
    assert message(lambda: call(u[40000:70000])).startswith("contacts: row 0: contacts 1 and 3 "
                                                            "coincide (u = ")


def test_fc_batch_refuses_a_bad_mu_and_spec_as_fc_does():
    for mu in (0.0, -1.0, float("nan"), float("inf"), 1e7):
        expected = message(lambda: fg.fc("circle:1", mu, [0, 3]))
        assert expected.startswith("mu: ")
        assert message(lambda: fg.fc_batch("circle:1", mu, [[0, 3]])) == expected
    assert message(lambda: fg.fc_batch("nonsense", 0.3, [[0, 3]])) == message(
        lambda: fg.fc("nonsense", 0.3, [0, 3]))
    assert message(lambda: fg.mu_critical("circle:1", [0.0])) == (
        "contacts: need at least two contacts, got 1")


def test_batch_refuses_exactly_the_contacts_fc_refuses():
    # Near-coincident pairs at several multiples of 2 pi: the batch's fast check must agree
    # with check_contacts (fg.fc) on each.
    base = 0.3
    rows = []
    for k in (0, 1, -3, 1000, 150000):
        for delta in (0.0, 3e-10, 9.9e-10, 1.01e-9, 5e-9, 1e-6, 0.1):
            rows.append([base, base + 2 * np.pi * k + delta, 2.0])
            rows.append([base + 2 * np.pi * k, base - delta, 2.0])
    for row in rows:
        try:
            fg.fc(ELLIPSE, 0.3, row)
            accepted = True
        except fg.InputError:
            accepted = False
        try:
            fg.fc_batch(ELLIPSE, 0.3, [row])
            assert accepted, row
        except fg.InputError:
            assert not accepted, row


# ---- the GIL and Ctrl-C ----

def test_the_gil_is_released_during_a_batch():
    # A batch of about 0.3 s on one thread, run by another thread, while this one counts:
    # with the GIL held this thread would stop for the whole batch.
    u = np.tile(np.random.default_rng(9).uniform(0, 2 * np.pi, size=(1000, 3)), (400, 1))
    span = []

    def batch():
        span.append(time.perf_counter())
        fg.fc_batch(ELLIPSE, 0.3, u, threads=1)
        span.append(time.perf_counter())

    worker = threading.Thread(target=batch)
    ticks = []
    worker.start()
    while worker.is_alive():
        ticks.append(time.perf_counter())
    worker.join()
    start, end = span
    inside = [t for t in ticks if start < t < end]
    assert end - start > 0.05, "the batch was too short to tell"
    gaps = np.diff([start, *inside, end])
    assert len(inside) > 1000 and gaps.max() < 0.5 * (end - start), (end - start, gaps.max())


def test_ctrl_c_stops_a_batch():
    # A million rows, some two seconds of mu_critical uninterrupted on one core.
    u = np.tile(np.random.default_rng(4).uniform(0, 2 * np.pi, size=(1000, 3)), (1000, 1))
    sent = []

    def send():
        sent.append(time.perf_counter())
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Timer(0.1, send)
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            fg.mu_critical_batch(ELLIPSE, u)
    finally:
        timer.cancel()
    assert sent and time.perf_counter() - sent[0] < 0.5
