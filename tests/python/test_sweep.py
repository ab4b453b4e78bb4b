"""fingergait sweep and fg.sweep (issue 23): a 12-point sweep (μ × the goal over the disk task)
gives the same results.csv, less wall_s and worker, one point after the other, on an embedded
two-worker LocalCluster, on a dask-scheduler with two dask-worker processes started here on
127.0.0.1, and with a worker killed mid-sweep; --resume runs only what is missing; the sweep
files that are wrong as a whole are refused with one line, exit 2; a point the task refuses
is that point's row, its message naming the key path."""
import csv
import io
import os
import shutil
import signal
import socket
import subprocess
import sys
import time

import pytest

import fingergait as fg
from conftest import DISK_TASK, SOURCE_DIR

SWEEP = {"task": str(DISK_TASK), "what": "plan",
         "axes": [{"path": "mu", "values": [0.6, 0.7, 0.8, 1.0]},
                  {"path": "goal.rotation_deg", "values": [45, 90, -90]}]}


def write_sweep(tmp_path, spec, name="sweep.yaml"):
    import yaml
    path = tmp_path / name
    path.write_text(yaml.safe_dump(spec, sort_keys=False))
    return path


def deterministic_part(results_csv):
    """results.csv less its wall_s and worker columns."""
    rows = list(csv.reader(io.StringIO(results_csv.read_text())))
    drop = {rows[0].index("wall_s"), rows[0].index("worker")}
    return [[c for i, c in enumerate(r) if i not in drop] for r in rows]


@pytest.fixture(scope="module")
def sequential(tmp_path_factory):
    out = tmp_path_factory.mktemp("sweep") / "sequential"
    table = fg.sweep(SWEEP, out=out, workers=0)
    return out, table


def test_a_sequential_sweep_writes_every_point(sequential):
    out, table = sequential
    assert list(table["point"]) == list(range(12))
    assert list(table["outcome"]) == ["planned"] * 12
    rows = deterministic_part(out / "results.csv")
    assert rows[0] == ["point", "mu", "goal.rotation_deg", "outcome", "stages", "rolls", "gaits",
                       "slides", "min_epsilon", "mu_margin", "rotation_deg", "message",
                       "simulated_rows"]
    assert [r[1:3] for r in rows[1:4]] == [["0.6", "45"], ["0.6", "90"], ["0.6", "-90"]]
    # Every point replays alone from its directory: its task and its plan.
    for k in range(12):
        d = out / "points" / f"{k:05d}"
        assert (d / "plan.yaml").exists() and (d / "task.yaml").exists()
    again = fg.run(fg.load_scenario(out / "points" / "00004" / "plan.yaml"))
    assert abs(again.summary["final_theta"] - 90 * 3.141592653589793 / 180) < 1e-6
    assert (out / "sweep.png").stat().st_size > 1000
    import json
    info = json.loads((out / "sweep.json").read_text())
    assert info["counts"]["planned"] == 12 and info["points"] == 12


def test_two_local_workers_give_the_sequential_results(cli, sequential, tmp_path):
    path = write_sweep(tmp_path, SWEEP)
    r = cli("sweep", path, "--out", tmp_path / "two", "--workers", "2")
    assert r.returncode == 0, r.stderr
    assert deterministic_part(tmp_path / "two" / "results.csv") == \
        deterministic_part(sequential[0] / "results.csv")
    import json
    info = json.loads((tmp_path / "two" / "sweep.json").read_text())
    assert info["workers"] == 2 and info["scheduler"].startswith("tcp://127.0.0.1:")


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_cluster(workers):
    port = free_port()
    env = dict(os.environ)
    scheduler = subprocess.Popen(
        ["dask-scheduler", "--host", "127.0.0.1", "--port", str(port), "--no-dashboard"],
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    address = f"tcp://127.0.0.1:{port}"
    procs = [subprocess.Popen(["dask-worker", address, "--nthreads", "1", "--no-dashboard",
                               "--no-nanny", "--host", "127.0.0.1"],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
             for _ in range(workers)]
    from distributed import Client
    client = Client(address, timeout=30)
    client.wait_for_workers(workers, timeout=60)
    return scheduler, procs, client


def stop_cluster(scheduler, procs, client):
    client.close()
    for p in procs + [scheduler]:
        if p.poll() is None:
            p.terminate()
    for p in procs + [scheduler]:
        try:
            p.wait(timeout=20)
        except subprocess.TimeoutExpired:
            p.kill()


def test_a_scheduler_and_two_workers_give_the_sequential_results(sequential, tmp_path):
    scheduler, procs, client = start_cluster(2)
    try:
        fg.sweep(SWEEP, out=tmp_path / "cluster", client=client)
        workers = {r["worker"] for r in
                   csv.DictReader(io.StringIO((tmp_path / "cluster" / "results.csv").read_text()))}
        assert len(workers) >= 1
    finally:
        stop_cluster(scheduler, procs, client)
    assert deterministic_part(tmp_path / "cluster" / "results.csv") == \
        deterministic_part(sequential[0] / "results.csv")


SLOW_SWEEP = {"task": str(SOURCE_DIR / "scenarios" / "tasks" / "ellipse_rotate_120.yaml"),
              "axes": [{"path": "goal.rotation_deg",
                        "values": [-120, -100, -80, 120, 100, 80]}]}


@pytest.fixture(scope="module")
def slow_reference(tmp_path_factory):
    """The slower sweep (the paper's task, a few tenths of a second a point), one point after
    the other."""
    out = tmp_path_factory.mktemp("slow") / "reference"
    return out, fg.sweep(SLOW_SWEEP, out=out, workers=0)


def test_a_worker_killed_mid_sweep_costs_only_its_points(slow_reference, tmp_path):
    # Slower points (the paper's task, a few tenths of a second each), so that one worker can
    # be killed while points run.
    spec = SLOW_SWEEP
    reference = slow_reference[1]
    scheduler, procs, client = start_cluster(2)
    try:
        import threading
        done = {}

        def run():
            done["table"] = fg.sweep(spec, out=tmp_path / "killed", client=client)
        t = threading.Thread(target=run)
        t.start()
        deadline = time.time() + 60
        while time.time() < deadline and not list((tmp_path / "killed").glob("points/*/result.json")):
            time.sleep(0.02)
        procs[0].send_signal(signal.SIGKILL)  # one worker gone while the others run
        t.join(timeout=300)
        assert not t.is_alive()
    finally:
        stop_cluster(scheduler, procs, client)
    assert list(done["table"]["outcome"]) == list(reference["outcome"])
    assert deterministic_part(tmp_path / "killed" / "results.csv") == \
        deterministic_part(slow_reference[0] / "results.csv")


def test_resume_runs_only_the_missing_points(sequential, tmp_path):
    out = tmp_path / "resumed"
    shutil.copytree(sequential[0], out)
    (out / "results.csv").unlink()
    kept = out / "points" / "00000" / "result.json"
    stamp = kept.stat().st_mtime_ns
    for k in (3, 7, 11):
        shutil.rmtree(out / "points" / f"{k:05d}")
    table = fg.sweep(SWEEP, out=out, workers=0, resume=True)
    assert list(table["outcome"]) == ["planned"] * 12
    assert kept.stat().st_mtime_ns == stamp  # not run again
    assert (out / "points" / "00007" / "plan.yaml").exists()
    assert deterministic_part(out / "results.csv") == \
        deterministic_part(sequential[0] / "results.csv")


def test_a_point_the_task_refuses_is_its_row(tmp_path):
    spec = {"task": str(DISK_TASK), "axes": [{"path": "mu", "values": [0.7, -1.0]}]}
    table = fg.sweep(spec, workers=0)
    assert list(table["outcome"]) == ["planned", "input_error"]
    assert "mu" in table["message"][1]


CIRCLE = SOURCE_DIR / "scenarios" / "circle_roll.yaml"


def circle_without_links():
    import yaml
    scenario = yaml.safe_load(CIRCLE.read_text())
    del scenario["hand"]["fingers"][1]["links"]
    return scenario


@pytest.mark.parametrize("which, source, axis, message", [
    ("scenario", CIRCLE, {"path": "hand.fingers[1].links[1]", "values": [-1]},
     "<point>: hand.fingers[1].links[1]: must be > 0, got -1"),
    ("scenario", None, {"path": "mu", "values": [0.3]},
     "<point>: hand.fingers[1].links: missing (required)"),
    ("task", DISK_TASK, {"path": "goal.rotation_deg", "values": [3.14159]},
     "<task>: goal.rotation_deg: rotation_deg is in degrees; 3.14159 looks like radians"),
])
def test_a_point_the_loader_refuses_is_named_by_key_path(which, source, axis, message):
    # A point is its dict written out: its message names the key path, as the axes do, not
    # a line of that text.
    spec = {which: str(source) if source else circle_without_links(), "axes": [axis]}
    table = fg.sweep(spec, workers=0)
    assert list(table["outcome"]) == ["input_error"]
    assert table["message"][0].startswith(message), table["message"][0]
    assert " line " not in table["message"][0]


@pytest.mark.parametrize("edit, message", [
    ({"axes": []}, "axes: must be a non-empty list"),
    ({"axes": [{"path": "hand.fingers[9].links", "values": [1]}]}, "axes[0].path: hand.fingers[9].links: no [9] there"),
    ({"axes": [{"path": "object.q", "values": [1]}]}, "axes[0].path: object.q: circle has no parameter 'q'"),
    ({"axes": [{"path": "mu", "values": [1], "range": {"from": 0, "to": 1, "count": 2}}]},
     "axes[0]: needs exactly one of values, range, random"),
    ({"axes": [{"path": "mu", "range": {"from": 0, "to": 1, "count": 0}}]},
     "axes[0].range.count: must be a whole number ≥ 1"),
    ({"mode": "zip", "axes": [{"path": "mu", "values": [1, 2]}, {"path": "seed", "values": [1]}]},
     "mode: zip needs axes of one length, got 2, 1"),
    ({"what": "dance"}, "what: must be plan, run or fc"),
    ({"colour": 1}, "colour: unknown key"),
    # A path into a key the task format has not, as its loader says (not a point's row).
    ({"axes": [{"path": "goal.rotaton_deg", "values": [45]}]},
     "axes[0].path: goal.rotaton_deg: not a key of a task (expected one of: rotation_deg, "),
    ({"scenario": str(CIRCLE), "what": "run",
      "axes": [{"path": "initial.fingers[0].u_deg", "values": [90]}]},
     "axes[0].path: initial.fingers[0].u_deg: not a key of a scenario (expected one of: "
     "contact, joints_deg)"),
])
def test_a_wrong_sweep_file_is_refused_with_one_line(cli, tmp_path, edit, message):
    spec = {k: v for k, v in SWEEP.items() if not ("scenario" in edit and k == "task")}
    spec.update(edit)
    path = write_sweep(tmp_path, spec)
    r = cli("sweep", path, "--out", tmp_path / "out")
    assert r.returncode == 2, r.stderr
    assert r.stderr.count("\n") == 1 and message in r.stderr, r.stderr
    assert not (tmp_path / "out" / "results.csv").exists()
    with pytest.raises(fg.InputError, match=message.replace("[", r"\[").replace("]", r"\]")
                       .replace("(", r"\(").replace(")", r"\)")):
        fg.sweep(spec, workers=0)


def test_the_programs_sweep_help_is_the_sweep_commands(cli):
    # `fingergait sweep --help` is answered by python3 -m fingergait.sweep, with its options.
    r = cli("sweep", "--help")
    assert r.returncode == 0, r.stderr
    for option in ("--out", "--scheduler", "--workers", "--resume"):
        assert option in r.stdout, r.stdout


def test_random_axes_are_drawn_from_the_seed_and_written_per_point(tmp_path):
    spec = {"task": str(DISK_TASK), "what": "fc", "seed": 5,
            "axes": [{"path": "mu", "random": {"low": 0.2, "high": 1.0, "count": 4}}]}
    a = fg.sweep(spec, out=tmp_path / "a", workers=0)
    b = fg.sweep(spec, workers=0)
    assert list(a["mu"]) == list(b["mu"]) and len(set(a["mu"])) == 4
    assert all(0.2 <= m <= 1.0 for m in a["mu"])
    import yaml
    task = yaml.safe_load((tmp_path / "a" / "points" / "00002" / "task.yaml").read_text())
    assert task["mu"] == a["mu"][2]


# ---- batches, ranges, Ctrl-C, the progress bar ------------------------------------------

FC_SWEEP = {"task": str(DISK_TASK), "what": "fc",
            "axes": [{"path": "initial.fingers[1].contact.u", "values": [3.0, 3.6651914291880923, 4.2]},
                     {"path": "mu", "range": {"from": 0.2, "to": 1.2, "count": 51}}]}


def test_short_points_are_batched_and_the_results_do_not_change(tmp_path):
    from distributed import Client, LocalCluster, get_task_stream
    from fingergait import _sweep
    sequential = tmp_path / "sequential"
    fg.sweep(FC_SWEEP, out=sequential, workers=0)
    tasks = {}
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=False, protocol="tcp://",
                      host="127.0.0.1",
                      dashboard_address="127.0.0.1:0", scheduler_kwargs={"dashboard": False}) \
            as cluster, Client(cluster) as client:
        for batch in (False, True):
            with get_task_stream(client) as stream:
                _sweep.sweep(FC_SWEEP, out=tmp_path / f"batch_{batch}", client=client,
                             batch=batch)
            tasks[batch] = [t["key"] for t in stream.data]
    # Unbatched, a task a point, keyed by its id; batched, far fewer tasks, keyed by their
    # first and last point.
    assert sorted(tasks[False]) == sorted(f"fingergait-point-{k}" for k in range(153))
    assert len(tasks[True]) <= 153 // 4, tasks[True]
    spans = sorted(tuple(int(x) for x in key.split("-")[2:]) for key in tasks[True])
    covered = [k for span in spans for k in range(span[0], span[-1] + 1)]
    assert covered == list(range(153))
    # The same files, byte for byte (less wall_s and worker in results.csv).
    for batch in (False, True):
        out = tmp_path / f"batch_{batch}"
        assert deterministic_part(out / "results.csv") == \
            deterministic_part(sequential / "results.csv")
        for k in (0, 76, 152):
            for name in ("task.yaml",):
                assert (out / "points" / f"{k:05d}" / name).read_bytes() == \
                    (sequential / "points" / f"{k:05d}" / name).read_bytes()
    # wall_s and worker are still each point's own.
    rows = list(csv.DictReader(io.StringIO((tmp_path / "batch_True" / "results.csv").read_text())))
    assert len({r["wall_s"] for r in rows}) > 100


def test_a_range_gives_short_decimals(tmp_path):
    spec = {"task": str(DISK_TASK), "what": "fc",
            "axes": [{"path": "mu", "range": {"from": 0.2, "to": 1.0, "count": 17}}]}
    fg.sweep(spec, out=tmp_path, workers=0)
    mus = [r["mu"] for r in csv.DictReader(io.StringIO((tmp_path / "results.csv").read_text()))]
    assert mus == ["0.2", "0.25", "0.3", "0.35", "0.4", "0.45", "0.5", "0.55", "0.6", "0.65",
                   "0.7", "0.75", "0.8", "0.85", "0.9", "0.95", "1"]
    import yaml
    assert yaml.safe_load((tmp_path / "points" / "00002" / "task.yaml").read_text())["mu"] == 0.3


def sweep_processes(sid):
    """The processes of session sid still alive (the sweep, its cluster's workers)."""
    found = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                with open(f"/proc/{entry}/stat") as f:
                    fields = f.read().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(fields[3]) == sid and fields[0] != "Z":
                found.append(int(entry))
    return found


def test_ctrl_c_keeps_every_finished_point_and_resume_completes(cli, slow_reference, tmp_path):
    path = write_sweep(tmp_path, SLOW_SWEEP)
    out = tmp_path / "out"
    exe = os.environ["FINGERGAIT_EXE"]
    # Ctrl-C at a terminal: SIGINT to the whole process group (the program and its workers).
    proc = subprocess.Popen([exe, "sweep", str(path), "--out", str(out), "--workers", "2"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True)
    deadline = time.time() + 120
    while time.time() < deadline and not list(out.glob("points/*/result.json")):
        time.sleep(0.01)
    os.killpg(proc.pid, signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    assert err.count("\n") == 1 and "interrupted" in err and "--resume" in err, err
    # Nothing of the cluster is left running.
    deadline = time.time() + 10
    while time.time() < deadline and sweep_processes(proc.pid):
        time.sleep(0.1)
    assert sweep_processes(proc.pid) == []
    # DIR is consistent: every point's directory whole, nothing half-written, no results.csv.
    kept = sorted(p.name for p in (out / "points").iterdir())
    assert kept and all(name.isdigit() for name in kept), kept
    assert len(kept) < 6
    for name in kept:
        assert sorted(p.name for p in (out / "points" / name).iterdir()) == \
            ["plan.json", "plan.yaml", "result.json", "task.yaml"]
    assert not [p for p in out.rglob("*") if ".tmp-" in p.name]
    assert not (out / "results.csv").exists()
    stamps = {name: (out / "points" / name / "result.json").stat().st_mtime_ns for name in kept}
    r = cli("sweep", path, "--out", out, "--resume", "--workers", "0")
    assert r.returncode == 0, r.stderr
    assert all((out / "points" / name / "result.json").stat().st_mtime_ns == stamps[name]
               for name in kept)  # not run again
    assert deterministic_part(out / "results.csv") == \
        deterministic_part(slow_reference[0] / "results.csv")


def test_the_progress_bar_counts_points_planned_failed_and_the_time_left(tmp_path):
    import pty
    spec = {"task": str(DISK_TASK), "what": "fc",
            "axes": [{"path": "mu", "values": [0.1, 0.7, 1.0]}]}
    path = write_sweep(tmp_path, spec)
    leader, follower = pty.openpty()  # a terminal, where tqdm draws its bar
    proc = subprocess.Popen([sys.executable, "-m", "fingergait.sweep", str(path), "--out",
                             str(tmp_path / "out"), "--workers", "0"],
                            stdout=subprocess.DEVNULL, stderr=follower)
    os.close(follower)
    text = b""
    while True:
        try:
            chunk = os.read(leader, 4096)
        except OSError:
            break
        if not chunk:
            break
        text += chunk
    os.close(leader)
    assert proc.wait(timeout=60) == 0
    last = [t for t in text.decode().replace("\n", "\r").split("\r") if t.strip()][-1]
    assert "3/3" in last and "planned=2" in last and "failed=1" in last, last
    assert "<00:00" in last, last  # elapsed<remaining


def test_a_ctrl_c_that_falls_in_a_destructor_is_not_lost(capfd):
    from fingergait._sweep.interrupt import Interrupt

    class Released:
        def __del__(self):  # as a Dask future's release, where Ctrl-C may land
            signal.raise_signal(signal.SIGINT)

    interrupt = Interrupt()
    if not interrupt.installed:
        pytest.skip("SIGINT is not Python's default here")
    started = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        with interrupt:
            Released()  # destroyed at once: the KeyboardInterrupt is raised in __del__
            time.sleep(5)
    assert time.monotonic() - started < 2
    assert "Exception ignored" not in capfd.readouterr().err
