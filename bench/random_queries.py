#!/usr/bin/env python3
"""Random planning queries (issue 25): N tasks drawn from a seed, planned with a time limit
each, every plan checked independently, and the success rate, the time distribution and every
failure's message printed.

    PYTHONPATH=build/python python3 bench/random_queries.py [-n 100] [--seed 1]
        [--timeout 10] [--clock wall|cpu] [--jobs 1] [--out out/random_queries] [--only I,J,...]

The draw. Task i (0-based) comes from its own generator, numpy.random.default_rng([seed, i]),
so it does not depend on N, and is drawn in this order:
  - the object, one of three kinds with probability 1/3 each:
      ellipse:A,B        A ~ U[2, 4.5], B = A * U[0.5, 0.9]
      superellipse:A,B,P A ~ U[2, 4.5], B = A * U[0.5, 0.9], P ~ U[2.5, 6]
      circle:R           R ~ U[1.5, 3]
    (lengths rounded to 0.01, P to 0.1);
  - mu ~ U[0.3, 1], rounded to 0.01;
  - the hand: n = 3 or 4 fingers with probability 1/2 each, all equal: the hand of
    scenarios/tasks/ellipse_three_fingers_360.yaml (for the ellipse 4 x 2.5, whose largest
    radius is 4: bases 7 from the centre, links 3, 3, 1.5, tip radius 0.7, link width 0.3)
    scaled by rho / 4, rho the object's largest radius (A for an ellipse, R for a circle, the
    largest polar radius of a superellipse): bases 1.75 rho from the object's centre, links
    0.75, 0.75, 0.375 rho, tip radius 0.175 rho, link width 0.075 rho (rounded to 0.001).
    The bases stand at the angles phi0 + 360 k / n, phi0 ~ U[0, 360 / n), each facing the
    centre (base angle phi + 180);
  - the goal: |rotation| ~ U[90, 360] degrees rounded to 1, its sign + or - with probability
    1/2; with probability 1/3 also a translation of length rho * U[0.05, 0.25] in a direction
    ~ U[0, 360) degrees (rounded to 0.001), moved along with the rotation;
  - no initial grasp (the planner chooses it), the planner's defaults.

Each task is written to OUT/tasks/task_III.yaml before it is planned, so that any query is
replayed by `fingergait plan OUT/tasks/task_III.yaml --out DIR`. It is planned with
fg.plan(path) in a worker process; a plan not returned within --timeout seconds of its start
(10 by default) counts as a failure ("timeout") and the worker is killed and replaced. The
seconds are wall-clock by default; --clock cpu measures the worker's CPU time instead (a
search is single-threaded), which a shared machine's load disturbs far less.

The check, independent of the planner's own: the plan (OUT/plans/task_III.yaml) replayed with
fg.run from its YAML text and every row of the replay judged from the task's raw numbers —
  - force closure: the touching fingers' edge wrenches, computed here from the shape's own
    formula (p(u), its tangent t, the inward normal n = J t, f = n +- mu t, moment p x f),
    positively span R^3: rank 3 and the LP max s, W c = 0, sum c = 1, c_i >= s, solved by
    scipy's HiGHS (not GLPK, not fingergait), has s > 1e-9 (the formulation of
    tests/support/lp_force_closure.h);
  - contact: each touching finger's tip centre by forward kinematics of its joints lies at
    p_W(u) - r n_W(u), the object's point at u pushed out by the tip radius, within 1e-8;
    the row's logged residual below 1e-8;
  - no body inside the object: points around every link's rectangle and every free tip's
    circle lie outside the object's implicit boundary; the logged clearance above 0;
  - every roll `until: end`, every phase starting and ending at rest (summary.json's joint
    speeds below 1e-12);
  - the pose reached: the final rotation within goal.tolerance (1e-6 rad) of the goal, the
    translation within 1e-6 * max(1, rho) (record/scenario_yaml.h).
A task succeeds when it is planned within the time limit and its plan passes every check.
The rate, the distribution of planning times and each failure's message are printed, the
messages also grouped by class (numbers replaced by '#'), and OUT/results.json holds every
record.
"""

from __future__ import annotations

import argparse
import json
import math
import multiprocessing as mp
import os
import re
import sys
import time
from collections import Counter
from multiprocessing.connection import wait
from typing import Any, Dict, List, Optional, Tuple

import numpy as np
from scipy.optimize import linprog

# ---- the draw ----


def superellipse_radius(a: float, b: float, p: float, u: np.ndarray) -> np.ndarray:
    """The polar radius of |x/a|^p + |y/b|^p = 1 at polar angle u."""
    return (np.abs(np.cos(u) / a) ** p + np.abs(np.sin(u) / b) ** p) ** (-1.0 / p)


def largest_radius(obj: Dict[str, Any]) -> float:
    if obj["kind"] == "circle":
        return obj["r"]
    if obj["kind"] == "ellipse":
        return max(obj["a"], obj["b"])
    u = np.linspace(0.0, 2 * math.pi, 20001)
    return float(superellipse_radius(obj["a"], obj["b"], obj["p"], u).max())


def draw_task(seed: int, i: int) -> Dict[str, Any]:
    """Task i of the seed's stream: its parts as numbers (the module's docstring says how)."""
    rng = np.random.default_rng([seed, i])
    kind = ["ellipse", "superellipse", "circle"][int(rng.integers(3))]
    obj: Dict[str, Any] = {"kind": kind}
    if kind == "circle":
        obj["r"] = round(float(rng.uniform(1.5, 3.0)), 2)
        obj["spec"] = f"circle:{obj['r']:g}"
    else:
        a = round(float(rng.uniform(2.0, 4.5)), 2)
        obj["a"], obj["b"] = a, round(a * float(rng.uniform(0.5, 0.9)), 2)
        if kind == "ellipse":
            obj["spec"] = f"ellipse:{obj['a']:g},{obj['b']:g}"
        else:
            obj["p"] = round(float(rng.uniform(2.5, 6.0)), 1)
            obj["spec"] = f"superellipse:{obj['a']:g},{obj['b']:g},{obj['p']:g}"
    rho = largest_radius(obj)
    mu = round(float(rng.uniform(0.3, 1.0)), 2)
    n = int(rng.choice([3, 4]))
    phi0 = float(rng.uniform(0.0, 360.0 / n))
    k = rho / 4.0
    fingers = []
    for j in range(n):
        phi = phi0 + 360.0 * j / n
        x, y = 7.0 * k * math.cos(math.radians(phi)), 7.0 * k * math.sin(math.radians(phi))
        fingers.append({"base": [round(x, 6) + 0.0, round(y, 6) + 0.0,
                                 round((phi + 360.0) % 360.0 - 180.0, 6)],
                        "links": [round(3 * k, 3), round(3 * k, 3), round(1.5 * k, 3)]})
    rotation = int(round(float(rng.uniform(90.0, 360.0)))) * (1 if rng.random() < 0.5 else -1)
    translation = None
    if rng.random() < 1.0 / 3.0:
        length = rho * float(rng.uniform(0.05, 0.25))
        direction = math.radians(float(rng.uniform(0.0, 360.0)))
        translation = [round(length * math.cos(direction), 3) + 0.0,
                       round(length * math.sin(direction), 3) + 0.0]
    return {"index": i, "seed": seed, "object": obj, "rho": rho, "mu": mu,
            "tip_radius": round(0.7 * k, 3), "link_width": round(0.3 * k, 3),
            "fingers": fingers, "rotation_deg": rotation, "translation": translation}


def task_yaml(t: Dict[str, Any]) -> str:
    """The task file, in the format of record/scenario_yaml.h."""
    lines = [f"# Random query {t['index']} of seed {t['seed']} (bench/random_queries.py): "
             f"{t['object']['kind']}, {len(t['fingers'])} equal fingers, mu {t['mu']:g}, "
             f"{t['rotation_deg']:+d} deg" +
             (f", moved by ({t['translation'][0]:g}, {t['translation'][1]:g})"
              if t["translation"] else "") + ".",
             "# Replay: fingergait plan THIS_FILE --out DIR",
             f"object: {t['object']['spec']}",
             f"mu: {t['mu']:g}",
             "hand:",
             f"  tip_radius: {t['tip_radius']:g}",
             f"  link_width: {t['link_width']:g}",
             "  fingers:"]
    for f in t["fingers"]:
        lines.append("    - base: [" + ", ".join(f"{v:.10g}" for v in f["base"]) + "]")
        lines.append("      links: [" + ", ".join(f"{v:g}" for v in f["links"]) + "]")
    lines += ["initial:", "  pose: [0, 0, 0]", "goal:", f"  rotation_deg: {t['rotation_deg']}"]
    if t["translation"]:
        lines.append(f"  translation: [{t['translation'][0]:g}, {t['translation'][1]:g}]")
    return "\n".join(lines) + "\n"


# ---- the independent check ----


def curve_point(obj: Dict[str, Any], u: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """p(u) and the unit tangent t(u) (counter-clockwise), in the object's frame, from the
    shape's own formula: arrays of shape (len(u), 2)."""
    c, s = np.cos(u), np.sin(u)
    if obj["kind"] == "circle":
        p = obj["r"] * np.stack([c, s], 1)
        d = np.stack([-s, c], 1)
    elif obj["kind"] == "ellipse":
        p = np.stack([obj["a"] * c, obj["b"] * s], 1)
        d = np.stack([-obj["a"] * s, obj["b"] * c], 1)
    else:
        a, b, e = obj["a"], obj["b"], obj["p"]
        # r = S^(-1/e), S = |c/a|^e + |s/b|^e; r' = -(1/e) S^(-1/e - 1) S'.
        big_s = np.abs(c / a) ** e + np.abs(s / b) ** e
        ds = (e * np.abs(c / a) ** (e - 1) * np.sign(c) * (-s) / a +
              e * np.abs(s / b) ** (e - 1) * np.sign(s) * c / b)
        r = big_s ** (-1.0 / e)
        dr = -(1.0 / e) * big_s ** (-1.0 / e - 1.0) * ds
        p = np.stack([r * c, r * s], 1)
        d = np.stack([dr * c - r * s, dr * s + r * c], 1)
    return p, d / np.linalg.norm(d, axis=1, keepdims=True)


def inside(obj: Dict[str, Any], xy: np.ndarray) -> np.ndarray:
    """Points (object frame) strictly inside the object, by its implicit equation, with a
    margin of 1e-9 relative."""
    x, y = xy[:, 0], xy[:, 1]
    if obj["kind"] == "circle":
        f = (x * x + y * y) / obj["r"] ** 2
    elif obj["kind"] == "ellipse":
        f = (x / obj["a"]) ** 2 + (y / obj["b"]) ** 2
    else:
        f = np.abs(x / obj["a"]) ** obj["p"] + np.abs(y / obj["b"]) ** obj["p"]
    return f < 1.0 - 1e-9


def lp_force_closure(w: np.ndarray) -> bool:
    """w: (m, 3) wrenches. Positive spanning of R^3: rank 3 and max s subject to W c = 0,
    sum c = 1, c_i - s >= 0, c >= 0 with s > 1e-9 (columns normalised; HiGHS)."""
    w = w[np.linalg.norm(w, axis=1) > 0]
    w = w / np.linalg.norm(w, axis=1, keepdims=True)
    sv = np.linalg.svd(w.T, compute_uv=False)
    if len(sv) < 3 or sv[2] <= 1e-9 * sv[0]:
        return False
    m = len(w)
    cost = np.zeros(m + 1)
    cost[-1] = -1.0
    a_eq = np.zeros((4, m + 1))
    a_eq[:3, :m] = w.T
    a_eq[3, :m] = 1.0
    b_eq = np.array([0.0, 0.0, 0.0, 1.0])
    a_ub = np.hstack([-np.eye(m), np.ones((m, 1))])
    res = linprog(cost, A_ub=a_ub, b_ub=np.zeros(m), A_eq=a_eq, b_eq=b_eq,
                  bounds=[(0, None)] * m + [(None, None)], method="highs")
    return bool(res.status == 0 and -res.fun > 1e-9)


def rot(theta: np.ndarray) -> np.ndarray:
    c, s = np.cos(theta), np.sin(theta)
    return np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], -2)


def check_plan(t: Dict[str, Any], run: Any, scenario: Any) -> List[str]:
    """The failures of a plan's replay against the task's raw numbers; empty when it passes."""
    bad: List[str] = []
    obj, mu, r_tip, width = t["object"], t["mu"], t["tip_radius"], t["link_width"]
    n = len(t["fingers"])
    rows = len(run.t)
    # Rolls until: end; phases at rest at both ends.
    for k, ph in enumerate(scenario.phases):
        if ph.kind == "roll" and ph.until != "end":
            bad.append(f"phase {k}: a roll until: {ph.until}")
    for k, ph in enumerate(run.summary["phases"]):
        for key in ("joint_speed_first", "joint_speed_last"):
            if ph.get(key, 0.0) >= 1e-12:
                bad.append(f"phase {k}: {key} {ph[key]:.3g}")
    # The pose reached.
    goal = math.radians(t["rotation_deg"])
    if abs((run.theta[-1] - run.theta[0]) - goal) > 1e-6:
        bad.append(f"rotation reached {math.degrees(run.theta[-1] - run.theta[0]):.9g} deg of "
                   f"{t['rotation_deg']} (tolerance 1e-6 rad)")
    want = np.array(t["translation"] or [0.0, 0.0])
    moved = np.array([run.x[-1] - run.x[0], run.y[-1] - run.y[0]])
    if np.linalg.norm(moved - want) > 1e-6 * max(1.0, t["rho"]):
        bad.append(f"translation reached ({moved[0]:.6g}, {moved[1]:.6g}) of "
                   f"({want[0]:g}, {want[1]:g})")
    # Forward kinematics of every finger at every row: joints and the tip centre, world frame.
    base = np.array([f["base"] for f in t["fingers"]])                 # (n, 3)
    links = np.array([f["links"] for f in t["fingers"]])               # (n, 3)
    phi = np.radians(base[:, 2])[None, :, None] + np.cumsum(run.q, axis=2)   # (T, n, 3)
    seg = links[None, :, :, None] * np.stack([np.cos(phi), np.sin(phi)], -1)  # (T, n, 3, 2)
    joints = base[None, :, None, :2] + np.concatenate(
        [np.zeros((rows, n, 1, 2)), np.cumsum(seg, axis=2)], axis=2)        # (T, n, 4, 2)
    tip = joints[:, :, 3, :]
    R = rot(run.theta)                                                  # (T, 2, 2)
    p_wo = np.stack([run.x, run.y], 1)
    # Contacts: tip centre at p_W(u) - r n_W(u).
    worst_contact, fc_bad, inside_bad = 0.0, [], []
    for i in range(n):
        on = run.contact[:, i]
        if not on.any():
            continue
        p, tt = curve_point(obj, run.u[on, i])
        nn = np.stack([-tt[:, 1], tt[:, 0]], 1)
        p_w = p_wo[on] + np.einsum("kab,kb->ka", R[on], p)
        n_w = np.einsum("kab,kb->ka", R[on], nn)
        err = np.linalg.norm(tip[on, i] - (p_w - r_tip * n_w), axis=1)
        worst_contact = max(worst_contact, float(err.max()))
    if worst_contact > 1e-8:
        bad.append(f"a tip centre {worst_contact:.3g} from where its contact puts it")
    if run.residual.max() >= 1e-8:
        k = int(np.argmax(run.residual))
        bad.append(f"residual {run.residual.max():.3g} >= 1e-8 (row {k}, phase {run.phase[k]})")
    if run.clearance.min() <= 0.0:
        bad.append(f"clearance {run.clearance.min():.3g} <= 0")
    # Force closure, row by row, of the touching fingers (a slide's holders); rows with the
    # same contacts (a gait's, the object still) are judged once.
    verdicts: Dict[Tuple[float, ...], bool] = {}
    for k in range(rows):
        on = run.contact[k].copy()
        if run.kind[k] == "slide":
            on[run.summary["phases"][int(run.phase[k])]["finger"] - 1] = False
        u = run.u[k, on]
        same = tuple(np.where(on, run.u[k], np.inf))
        if same in verdicts:
            if not verdicts[same]:
                fc_bad.append(k)
            continue
        p, tt = curve_point(obj, u)
        nn = np.stack([-tt[:, 1], tt[:, 0]], 1)
        w = []
        for j in range(len(u)):
            for sgn in (1.0, -1.0):
                f = nn[j] + sgn * mu * tt[j]
                w.append([f[0], f[1], p[j, 0] * f[1] - p[j, 1] * f[0]])
        verdicts[same] = len(u) >= 2 and lp_force_closure(np.array(w))
        if not verdicts[same]:
            fc_bad.append(k)
    if fc_bad:
        k = fc_bad[0]
        bad.append(f"{len(fc_bad)} rows not force-closure by the LP (first t = {run.t[k]:.6g}, "
                   f"phase {run.phase[k]})")
    # No link or free tip inside the object: points on every link's rectangle and on every
    # free tip's circle, in the object's frame.
    s = np.linspace(0.0, 1.0, 9)
    ang = np.linspace(0.0, 2 * math.pi, 16, endpoint=False)
    R_t = np.transpose(R, (0, 2, 1))
    for i in range(n):
        pts = []
        for j in range(3):
            a, b = joints[:, i, j], joints[:, i, j + 1]
            d = (b - a) / np.linalg.norm(b - a, axis=1, keepdims=True)
            nrm = np.stack([-d[:, 1], d[:, 0]], 1)
            for side in (-0.5 * width, 0.5 * width):
                pts += [a + (b - a) * x + side * nrm for x in s]
        for x in ang:
            circ = tip[:, i] + r_tip * np.array([math.cos(x), math.sin(x)])
            # A touching tip meets the object at a point; only a free tip is held off it.
            pts.append(np.where(run.contact[:, i, None], np.nan, circ))
        for q in pts:
            local = np.einsum("kab,kb->ka", R_t, q - p_wo)
            hit = inside(obj, np.nan_to_num(local, nan=1e9))
            if hit.any():
                inside_bad.append((i, int(np.argmax(hit))))
                break
    for i, k in inside_bad:
        bad.append(f"finger {i + 1} inside the object at t = {run.t[k]:.6g}")
    return bad


# ---- planning in a worker ----


def worker(conn: Any) -> None:
    """Plans the tasks sent to it: ("plan", index, path, task) -> ("started", index), then
    ("planned", index, wall, cpu, yaml, stats) followed by ("checked", index, failures), or
    ("noplan" | "error", index, wall, cpu, message); wall and cpu are the search's seconds."""
    import fingergait as fg
    while True:
        msg = conn.recv()
        if msg is None:
            return
        _, index, path, t = msg
        conn.send(("started", index))
        wall, cpu = time.perf_counter(), time.process_time()
        try:
            p = fg.plan(path)
        except fg.NoPlan as e:
            conn.send(("noplan", index, time.perf_counter() - wall, time.process_time() - cpu,
                       str(e)))
            continue
        except Exception as e:  # a bug or bad input: the message is the finding
            conn.send(("error", index, time.perf_counter() - wall, time.process_time() - cpu,
                       f"{type(e).__name__}: {e}"))
            continue
        conn.send(("planned", index, time.perf_counter() - wall, time.process_time() - cpu,
                   p.yaml, p.stats))
        try:
            run = p.run()
            failures = check_plan(t, run, p.scenario)
        except fg.RunError as e:
            failures = [f"the replay failed: {e}"]
        conn.send(("checked", index, failures))


CLOCK_TICK = os.sysconf("SC_CLK_TCK")


class Worker:
    """A worker process and the task it has, with when its search started on both clocks."""

    def __init__(self, ctx: Any) -> None:
        self.conn, child = ctx.Pipe()
        self.proc = ctx.Process(target=worker, args=(child,), daemon=True)
        self.proc.start()
        child.close()
        self.index: Optional[int] = None
        self.searching = False
        self.wall0 = self.cpu0 = 0.0

    def cpu(self) -> float:
        """The process's CPU seconds (user + system, /proc/PID/stat)."""
        with open(f"/proc/{self.proc.pid}/stat") as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / CLOCK_TICK

    def elapsed(self, clock: str) -> float:
        """Seconds of the search so far on the clock ("wall" or "cpu"); 0 when not searching."""
        if not self.searching:
            return 0.0
        return time.monotonic() - self.wall0 if clock == "wall" else self.cpu() - self.cpu0

    def kill(self) -> None:
        self.proc.kill()
        self.proc.join()
        self.conn.close()


def classify(message: str) -> str:
    """A failure's class: its message with the numbers replaced by '#'."""
    m = re.sub(r"^no plan: reached -?[0-9.e+-]+° of -?[0-9.e+-]+°: ", "no plan: ", message)
    return re.sub(r"-?\d+(\.\d+)?(e[+-]?\d+)?", "#", m)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("-n", type=int, default=100, help="tasks to draw (default 100)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--timeout", type=float, default=10.0, help="seconds per plan (10)")
    ap.add_argument("--clock", choices=["wall", "cpu"], default="wall",
                    help="the clock of the time limit and of the times reported: wall (the "
                         "default) or the worker's CPU time, steadier on a shared machine")
    ap.add_argument("--jobs", type=int, default=1, help="plans at a time (1)")
    ap.add_argument("--out", default="out/random_queries")
    ap.add_argument("--only", default="", help="comma-separated task indices to run")
    args = ap.parse_args()
    os.makedirs(os.path.join(args.out, "tasks"), exist_ok=True)
    os.makedirs(os.path.join(args.out, "plans"), exist_ok=True)
    indices = ([int(x) for x in args.only.split(",")] if args.only else list(range(args.n)))
    tasks = {}
    for i in indices:
        t = draw_task(args.seed, i)
        path = os.path.join(args.out, "tasks", f"task_{i:03d}.yaml")
        with open(path, "w") as f:
            f.write(task_yaml(t))
        tasks[i] = (t, path)

    ctx = mp.get_context("spawn")
    workers = [Worker(ctx) for _ in range(max(1, args.jobs))]
    todo = list(indices)
    results: Dict[int, Dict[str, Any]] = {}
    wall0 = time.time()
    while todo or any(w.index is not None for w in workers):
        for w in workers:
            if w.index is None and todo:
                i = todo.pop(0)
                w.index, w.searching = i, False
                w.conn.send(("plan", i, tasks[i][1], tasks[i][0]))
        busy = [w for w in workers if w.index is not None]
        left = [args.timeout - w.elapsed(args.clock) for w in busy if w.searching]
        # CPU time is polled; wall time is waited for exactly.
        poll = 0.2 if args.clock == "cpu" else 1.0
        ready = wait([w.conn for w in busy], timeout=max(0.0, min(left + [poll])))
        for k, w in enumerate(list(workers)):
            if w.index is None:
                continue
            i = w.index
            if w.conn in ready:
                try:
                    msg = w.conn.recv()
                except EOFError:  # the worker died (a crash is a finding too)
                    msg = ("error", i, math.nan, math.nan,
                           f"the worker died (exit code {w.proc.exitcode})")
                    w.kill()
                    workers[k] = w = Worker(ctx)
                kind = msg[0]
                if kind == "started":
                    w.searching, w.wall0, w.cpu0 = True, time.monotonic(), w.cpu()
                    continue
                w.searching = False
                rec = results.setdefault(i, {"index": i, "task": tasks[i][1]})
                if kind in ("planned", "noplan", "error"):
                    rec.update(wall=msg[2], cpu=msg[3],
                               seconds=msg[2] if args.clock == "wall" else msg[3])
                if kind == "planned":
                    rec.update(status="planned", stats=msg[5])
                    with open(os.path.join(args.out, "plans", f"task_{i:03d}.yaml"), "w") as f:
                        f.write(msg[4])
                    continue  # the check follows
                if kind == "checked":
                    rec["check"] = msg[2]
                    if rec["seconds"] > args.timeout:
                        rec.update(status="timeout", message=f"planned in {rec['seconds']:.2f} s "
                                   f"({args.clock}), over the {args.timeout:g} s limit")
                    elif msg[2]:
                        rec.update(status="check_failed", message="check: " + "; ".join(msg[2]))
                    else:
                        rec["status"] = "ok"
                else:
                    rec.update(status=kind,
                               message=("no plan: " if kind == "noplan" else "error: ") + msg[4])
                w.index = None
                report(rec, tasks[i][0])
            elif w.searching and w.elapsed(args.clock) >= args.timeout:
                rec = {"index": i, "task": tasks[i][1], "status": "timeout",
                       "seconds": args.timeout,
                       "message": f"no plan within {args.timeout:g} s ({args.clock}; killed)"}
                results[i] = rec
                report(rec, tasks[i][0])
                w.kill()
                workers[k] = Worker(ctx)
    for w in workers:
        w.conn.send(None)
        w.proc.join()
    summarize(results, tasks, args, time.time() - wall0)
    return 0


def describe(t: Dict[str, Any]) -> str:
    move = (f" +({t['translation'][0]:g},{t['translation'][1]:g})" if t["translation"] else "")
    return (f"{t['object']['spec']:<24} {len(t['fingers'])}f mu {t['mu']:<4g} "
            f"{t['rotation_deg']:+4d}°{move}")


def report(rec: Dict[str, Any], t: Dict[str, Any]) -> None:
    secs = rec.get("seconds", math.nan)
    line = f"{rec['index']:3d} {describe(t):<58} {rec['status']:<12} {secs:6.2f} s"
    if rec["status"] != "ok":
        line += "  " + rec.get("message", "")
    print(line, flush=True)


def summarize(results: Dict[int, Dict[str, Any]], tasks: Dict[int, Any],
              args: argparse.Namespace, wall: float) -> None:
    recs = [results[i] for i in sorted(results)]
    n = len(recs)
    ok = sum(r["status"] == "ok" for r in recs)
    counts = Counter(r["status"] for r in recs)
    print(f"\nseed {args.seed}, {n} tasks, timeout {args.timeout:g} s ({args.clock} clock), "
          f"{args.jobs} at a time, "
          f"{wall:.0f} s in all")
    print(f"success: {ok}/{n} = {100.0 * ok / max(1, n):.1f}%  (" +
          ", ".join(f"{k} {v}" for k, v in sorted(counts.items())) + ")")
    secs = np.array([r["seconds"] for r in recs if r.get("status") in ("ok", "check_failed")])
    if len(secs):
        q = np.percentile(secs, [0, 25, 50, 75, 90, 100])
        print(f"planning time of the plans found ({args.clock}, s): " +
              "min {:.2f}, quartiles {:.2f} {:.2f} {:.2f}, 90% {:.2f}, max {:.2f}".format(*q))
        found = [r for r in recs if r.get("status") in ("ok", "check_failed")]
        print("  median wall {:.2f} s, median CPU {:.2f} s".format(
            float(np.median([r["wall"] for r in found])),
            float(np.median([r["cpu"] for r in found]))))
        edges = [0, 0.5, 1, 2, 5, 10, math.inf]
        hist = [int(((secs >= a) & (secs < b)).sum()) for a, b in zip(edges, edges[1:])]
        print("  " + ", ".join(f"[{a:g}, {b:g}) s: {h}" for a, b, h in
                               zip(edges, edges[1:], hist)))
    by_kind: Dict[str, Counter] = {}
    for r in recs:
        kind = tasks[r["index"]][0]["object"]["kind"]
        by_kind.setdefault(kind, Counter())[r["status"] == "ok"] += 1
    print("by shape: " + ", ".join(f"{k} {c[True]}/{c[True] + c[False]}"
                                    for k, c in sorted(by_kind.items())))
    moved = Counter(r["status"] == "ok" for r in recs if tasks[r["index"]][0]["translation"])
    print(f"with a translation: {moved[True]}/{moved[True] + moved[False]}")
    fails = [r for r in recs if r["status"] != "ok"]
    if fails:
        print("\nfailures:")
        for r in fails:
            print(f"  {r['task']}: {r['status']}: {r.get('message', '')}")
        print("\nfailure classes:")
        for cls, c in Counter(classify(r.get("message", r["status"])) for r in fails).most_common():
            print(f"  {c:3d}  {cls}")
    with open(os.path.join(args.out, "results.json"), "w") as f:
        json.dump({"seed": args.seed, "timeout": args.timeout, "clock": args.clock,
                   "results": recs}, f, indent=1,
                  default=float)


if __name__ == "__main__":
    sys.exit(main())
