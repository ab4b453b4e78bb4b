"""fg.atlas: equal to the atlas.npy of `fingergait atlas` on the same inputs, owned by
Python, its errors, and the GIL released during the sweep."""

import threading
import time

import numpy as np
import pytest

import fingergait as fg


@pytest.mark.parametrize("spec,mu,fingers,res,slice_u3", [
    ("ellipse:4,2.5", 0.3, 2, 64, None),
    ("ellipse:4,2.5", 0.3, 3, 48, 1.5),
    ("superellipse:3,2,4", 0.4, 3, 32, None),
])
def test_atlas_equals_atlas_npy(cli, tmp_path, spec, mu, fingers, res, slice_u3):
    args = ["atlas", "--object", spec, "--mu", repr(mu), "--fingers", fingers, "--res", res,
            "--out", tmp_path / "a"]
    if slice_u3 is not None:
        args += ["--slice", repr(slice_u3)]
    out = cli(*args)
    assert out.returncode == 0, out.stderr
    expected = np.load(tmp_path / "a" / "atlas.npy")
    a = fg.atlas(spec, mu=mu, fingers=fingers, res=res, u3=slice_u3)
    assert a.dtype == np.uint8 and expected.dtype == np.uint8
    assert a.shape == expected.shape
    assert np.array_equal(a, expected)
    assert a.any()  # not an empty map
    assert a.flags["OWNDATA"] and a.flags["C_CONTIGUOUS"] and a.flags["WRITEABLE"]


def test_atlas_two_finger_map_is_symmetric_and_binary():
    a = fg.atlas("ellipse:4,2.5", mu=0.3, fingers=2, res=40)
    assert set(np.unique(a)) <= {0, 1}
    assert np.array_equal(a, a.T)  # {1,2} is {2,1}
    assert not a.diagonal().any()  # coincident contacts are never force-closure


def test_atlas_threads_do_not_change_it():
    one = fg.atlas("circle:2", mu=0.5, fingers=3, res=24, threads=1)
    two = fg.atlas("circle:2", mu=0.5, fingers=3, res=24, threads=2)
    assert np.array_equal(one, two)


@pytest.mark.parametrize("kwargs,match", [
    (dict(fingers=4, res=32), "fingers"),
    (dict(fingers=2, res=1), ""),
    (dict(fingers=2, res=32, u3=1.0), ""),
    (dict(fingers=3, res=32, u3=float("nan")), "^u3: expected a finite number"),
])
def test_atlas_input_errors(kwargs, match):
    with pytest.raises(fg.InputError, match=match):
        fg.atlas("ellipse:4,2.5", mu=0.3, **kwargs)


def test_atlas_error_message_is_the_clis(cli, tmp_path):
    out = cli("atlas", "--object", "ellipse:4,2.5", "--mu", "0.3", "--fingers", "4", "--res",
              "32", "--out", tmp_path / "a")
    assert out.returncode == 2
    with pytest.raises(fg.InputError) as e:
        fg.atlas("ellipse:4,2.5", mu=0.3, fingers=4, res=32)
    assert str(e.value) == out.stderr.strip().removeprefix("fingergait: ")


def test_atlas_releases_the_gil():
    # A second Python thread notes the time every 1000 increments while the sweep runs.
    # Had the sweep held the GIL, the thread could only run once it returned: no note would
    # fall in the first half of the sweep.
    notes = []
    done = threading.Event()

    def count():
        n = 0
        while not done.is_set():
            n += 1
            if n % 1000 == 0:
                notes.append(time.perf_counter())

    t = threading.Thread(target=count)
    t.start()
    time.sleep(0.02)  # the thread is running
    start = time.perf_counter()
    fg.atlas("ellipse:4,2.5", mu=0.3, fingers=3, res=256)  # 16.8 M cells, ~0.2 s
    wall = time.perf_counter() - start
    done.set()
    t.join()
    assert wall > 0.05, "the sweep was too quick to tell"
    first_half = [x for x in notes if start < x < start + wall / 2]
    assert len(first_half) >= 10, (len(first_half), len(notes), wall)
