#!/usr/bin/env python3
"""The matplotlib peer of `fingergait render RUNDIR --only frames` (issue 26, bench/README.md).

    python3 bench/peers/matplotlib_frames.py RUNDIR OUTDIR [--frames 40] [--size 960x720] [--jobs 1]

Draws the frames of a run (RUNDIR/scenario.yaml and RUNDIR/trajectory.csv) with matplotlib's
Agg backend as fingergait draws them (figures/src/frame_scene.cpp): the object filled and
outlined with its orientation arrow, each finger's base plate, links (rectangles of the link
width), joints and tip disk, orange when the finger is in one of the row's force-closure
contact modes and grey otherwise (a lifted finger is in none), each touching contact's point and
friction sector edges n ± μt, and the caption. The view is fingergait's fit_view: every body
over the whole trajectory. Frame k of N shows the last row at or before
t_first + (t_last − t_first) k / (N − 1), written as OUTDIR/frame_0001.png … (RGB, zlib
level 1).

The efficient way: one figure and its artists made once, their data updated per frame, the Agg
canvas drawn and its buffer handed to Pillow as RGB (no savefig machinery); with --jobs N
(default 1), N forked workers share the frames (faster on an idle machine; on the shared one
of bench/README.md one process was). Only
`ellipse:A,B` objects. Exit status: 0 done, 2 bad input, 3 a worker failed.
"""

import argparse
import os
import sys

import numpy as np

import matplotlib

matplotlib.use("Agg")
from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.collections import LineCollection, PolyCollection  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402
from PIL import Image  # noqa: E402
import yaml  # noqa: E402

# fingergait's frame constants (figures/include/fingergait/figures/frame_scene.h and
# figures/src/frame_scene.cpp).
BACKGROUND = (1.0, 1.0, 1.0)
OBJECT_FILL = (0.72, 0.80, 0.90)
OBJECT_OUTLINE = (0.20, 0.28, 0.42)
OBJECT_MARK = (0.10, 0.18, 0.45)
FINGER_IDLE = (0.62, 0.62, 0.64)
FINGER_ACTIVE = (0.96, 0.58, 0.20)
FINGER_OUTLINE = (0.15, 0.15, 0.17)
BASE_FILL = tuple(0.6 * c for c in FINGER_IDLE)
JOINT = (0.12, 0.12, 0.14)
CONTACT = (0.80, 0.08, 0.08)
OBJECT_SAMPLES = 256
SECTOR_LENGTH = 0.25  # · ρ
JOINT_RADIUS = 0.55  # · link width
BASE_HALF_SIDE = 1.2  # · link width
CONTACT_RADIUS = 0.03  # · ρ
MARK_REACH, MARK_HEAD = 0.75, 0.08
LABEL_SIZE, LABEL_X, LABEL_Y = 20.0, 12.0, 28.0  # pixels at 720 rows


def fail(message):
    print(f"matplotlib_frames: {message}", file=sys.stderr)
    sys.exit(2)


def load_run(rundir):
    try:
        with open(os.path.join(rundir, "scenario.yaml")) as f:
            sc = yaml.safe_load(f)
        obj = str(sc["object"])
        if not obj.startswith("ellipse:"):
            fail(f"only ellipse:A,B objects are supported, the run has '{obj}'")
        a, b = (float(v) for v in obj[len("ellipse:") :].split(","))
        hand = sc["hand"]
        fingers = []
        for f in hand["fingers"]:
            fingers.append(
                dict(
                    base=np.array(f["base"], dtype=float),
                    links=np.array(f["links"], dtype=float),
                    tip=float(f.get("tip_radius", hand.get("tip_radius"))),
                    width=float(f.get("link_width", hand.get("link_width"))),
                )
            )
        mu = float(sc["mu"])
    except (OSError, KeyError, TypeError, ValueError, yaml.YAMLError) as e:
        fail(f"{rundir}/scenario.yaml: {e!r}")
    path = os.path.join(rundir, "trajectory.csv")
    try:
        with open(path) as f:
            header = f.readline().strip().split(",")
            lines = [line.rstrip("\n").split(",") for line in f if line.strip()]
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    col = {name: k for k, name in enumerate(header)}
    n = len(fingers)
    names = ["t", "phase", "x", "y", "theta"]
    names += [f"q{i}_{j}" for i in range(1, n + 1) for j in (1, 2, 3)]
    names += [f"contact{i}" for i in range(1, n + 1)] + ["fc"]
    for name in names + ["kind", "modes"] + [f"u{i}" for i in range(1, n + 1)]:
        if name not in col:
            fail(f"{path}: no column '{name}'")
    if not lines:
        fail(f"{path}: no rows")
    try:
        num = np.array([[float(r[col[c]]) for c in names] for r in lines])
        u = np.array([[float(r[col[f"u{i}"]] or "nan") for i in range(1, n + 1)] for r in lines])
    except (ValueError, IndexError) as e:
        fail(f"{path}: {e}")
    rows = dict(zip(names, num.T))
    rows["u"] = u
    rows["kind"] = [r[col["kind"]] for r in lines]
    rows["modes"] = [r[col["modes"]] for r in lines]
    if np.any(np.diff(rows["t"]) < 0):
        fail(f"{path}: time goes back")
    return a, b, mu, fingers, rows


def finger_points(f, q):
    """Base, joints 2 and 3, and the tip centre (4 × 2), and the link angles."""
    phi = np.deg2rad(f["base"][2]) + np.cumsum(q)
    steps = f["links"][:, None] * np.stack([np.cos(phi), np.sin(phi)], axis=1)
    return np.vstack([f["base"][:2], f["base"][:2] + np.cumsum(steps, axis=0)]), phi


def link_rectangles(f, pts, phi):
    side = 0.5 * f["width"] * np.stack([-np.sin(phi), np.cos(phi)], axis=1)
    a, b = pts[:3], pts[1:]
    return np.stack([a - side, b - side, b + side, a + side], axis=1)  # 3 × 4 × 2


def rotation(theta):
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, -s], [s, c]])


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("rundir")
    p.add_argument("outdir")
    p.add_argument("--frames", type=int, default=40)
    p.add_argument("--size", default="960x720")
    p.add_argument("--jobs", type=int, default=1)
    args = p.parse_args()
    try:
        width, height = (int(v) for v in args.size.split("x"))
    except ValueError:
        fail(f"--size must be WIDTHxHEIGHT, got '{args.size}'")
    if width < 1 or height < 1 or args.frames < 1 or args.jobs < 1:
        fail("--size, --frames and --jobs must be positive")
    a, b, mu, fingers, rows = load_run(args.rundir)
    try:
        os.makedirs(args.outdir, exist_ok=True)
    except OSError as e:
        fail(f"cannot create output directory '{args.outdir}': {e.strerror}")
    n = len(fingers)
    rho = max(a, b)
    px = height / 720.0

    # The object in its own frame, and its orientation mark (along x, ¾ of the way out).
    s = 2 * np.pi * np.arange(OBJECT_SAMPLES) / OBJECT_SAMPLES
    outline_o = np.stack([a * np.cos(s), b * np.sin(s)], axis=1)
    tip, head = MARK_REACH * a, min(MARK_HEAD * rho, 0.5 * MARK_REACH * a)
    mark_o = np.array([[-MARK_REACH * a, 0.0], [tip - head, 0.0]])
    arrow_o = np.array([[tip, 0.0], [tip - head, 0.5 * head], [tip - head, -0.5 * head]])
    bases = []
    for f in fingers:
        h = BASE_HALF_SIDE * f["width"]
        corners = np.array([[-h, -h], [h, -h], [h, h], [-h, h]])
        bases.append(corners @ rotation(np.deg2rad(f["base"][2])).T + f["base"][:2])

    # The view: fit_view's bounds over every row, its margins and the label's room on top,
    # widened to the frame's aspect (matplotlib's equal aspect, centred).
    t = rows["t"]
    q = np.stack([rows[f"q{i}_{j}"] for i in range(1, n + 1) for j in (1, 2, 3)], axis=1)
    q = q.reshape(len(t), n, 3)
    pose = np.stack([rows["x"], rows["y"], rows["theta"]], axis=1)
    lo, hi = np.min(np.vstack(bases), axis=0), np.max(np.vstack(bases), axis=0)
    c, s_ = np.cos(pose[:, 2]), np.sin(pose[:, 2])
    ox = pose[:, :1] + c[:, None] * outline_o[:, 0] - s_[:, None] * outline_o[:, 1]
    oy = pose[:, 1:2] + s_[:, None] * outline_o[:, 0] + c[:, None] * outline_o[:, 1]
    lo = np.minimum(lo, [ox.min(), oy.min()])
    hi = np.maximum(hi, [ox.max(), oy.max()])
    for i, f in enumerate(fingers):
        phi = np.deg2rad(f["base"][2]) + np.cumsum(q[:, i, :], axis=1)
        steps = f["links"][:, None] * np.stack([np.cos(phi), np.sin(phi)], axis=2)  # rows×3×2
        pts = f["base"][:2] + np.concatenate([np.zeros((len(t), 1, 2)), np.cumsum(steps, 1)], 1)
        r = max(0.5, JOINT_RADIUS) * f["width"]
        joints_xy, tips_xy = pts[:, :3].reshape(-1, 2), pts[:, 3]
        lo = np.minimum(lo, np.minimum(joints_xy.min(0) - r, tips_xy.min(0) - f["tip"]))
        hi = np.maximum(hi, np.maximum(joints_xy.max(0) + r, tips_xy.max(0) + f["tip"]))
    margin = 0.06 * max(hi[0] - lo[0], hi[1] - lo[1])
    x0, x1 = lo[0] - margin, hi[0] + margin
    y0, y1 = lo[1] - margin, hi[1] + margin
    y1 += 0.10 * (y1 - y0)
    scale = min(width / (x1 - x0), height / (y1 - y0))  # pixels per unit
    cx, cy = 0.5 * (x0 + x1), 0.5 * (y0 + y1)
    dpi = 100.0
    pt = 72.0 / dpi  # points per pixel

    fig = Figure(figsize=(width / dpi, height / dpi), dpi=dpi, facecolor=BACKGROUND)
    canvas = FigureCanvasAgg(fig)
    ax = fig.add_axes([0, 0, 1, 1])
    ax.set_axis_off()
    ax.set_xlim(cx - 0.5 * width / scale, cx + 0.5 * width / scale)
    ax.set_ylim(cy - 0.5 * height / scale, cy + 0.5 * height / scale)
    obj = ax.add_patch(
        Polygon(outline_o, closed=True, fc=OBJECT_FILL, ec=OBJECT_OUTLINE, lw=1.5 * px * pt)
    )
    (mark,) = ax.plot([], [], color=OBJECT_MARK, lw=2.5 * px * pt, solid_capstyle="butt")
    arrow = ax.add_patch(Polygon(arrow_o, closed=True, fc=OBJECT_MARK, ec="none"))
    dot = ax.add_patch(Circle((0, 0), 0.03 * rho, fc=OBJECT_MARK, ec="none"))
    for base in bases:
        ax.add_patch(Polygon(base, closed=True, fc=BASE_FILL, ec=FINGER_OUTLINE, lw=1.2 * px * pt))
    links = ax.add_collection(
        PolyCollection(np.zeros((3 * n, 4, 2)), edgecolors=FINGER_OUTLINE, linewidths=1.2 * px * pt)
    )
    tips = [
        ax.add_patch(Circle((0, 0), f["tip"], ec=FINGER_OUTLINE, lw=1.2 * px * pt)) for f in fingers
    ]
    joint_size = 2 * JOINT_RADIUS * fingers[0]["width"] * scale * pt  # marker diameter, points
    (joints,) = ax.plot([], [], "o", ms=joint_size, mfc=JOINT, mec="none", ls="none")
    sectors = ax.add_collection(LineCollection([], colors=CONTACT, linewidths=2.0 * px * pt))
    contact_size = 2 * CONTACT_RADIUS * rho * scale * pt
    (contacts,) = ax.plot([], [], "o", ms=contact_size, mfc=CONTACT, mec="none", ls="none")
    label = fig.text(
        LABEL_X * px / width, 1 - LABEL_Y * px / height, "", fontsize=LABEL_SIZE * px * pt
    )

    def draw(k):
        tk = t[0] + (t[-1] - t[0]) * k / max(args.frames - 1, 1)
        r = int(np.searchsorted(t, tk, side="right")) - 1
        if k == args.frames - 1 and k > 0:
            r = len(t) - 1
        R, p0 = rotation(pose[r, 2]), pose[r, :2]
        obj.set_xy(outline_o @ R.T + p0)
        mark.set_data(*(mark_o @ R.T + p0).T)
        arrow.set_xy(arrow_o @ R.T + p0)
        dot.center = p0
        active = set()  # the fingers of the modes, "12 23": one digit per finger (≤ 9 fingers)
        for m in rows["modes"][r].split():
            active.update(int(ch) - 1 for ch in m)
        rects, colours, joint_pts = [], [], []
        for i, f in enumerate(fingers):
            pts, phi = finger_points(f, q[r, i])
            colour = FINGER_ACTIVE if i in active else FINGER_IDLE
            rects.append(link_rectangles(f, pts, phi))
            colours += [colour] * 3
            tips[i].center = pts[3]
            tips[i].set_facecolor(colour)
            joint_pts.append(pts[:3])
        links.set_verts(np.concatenate(rects))
        links.set_facecolors(colours)
        joints.set_data(*np.concatenate(joint_pts).T)
        segs, cpts = [], []
        for i in range(n):
            if rows[f"contact{i + 1}"][r] != 1:
                continue
            u = rows["u"][r, i]
            pc = R @ [a * np.cos(u), b * np.sin(u)] + p0
            tan = R @ np.array([-a * np.sin(u), b * np.cos(u)])
            tan /= np.linalg.norm(tan)
            nrm = np.array([-tan[1], tan[0]])
            for sign in (1.0, -1.0):
                e = nrm + sign * mu * tan
                segs.append([pc, pc + SECTOR_LENGTH * rho * e / np.linalg.norm(e)])
            cpts.append(pc)
        sectors.set_segments(segs)
        contacts.set_data(*(np.array(cpts).T if cpts else ([], [])))
        text = f"frame {k + 1}  t = {t[r]:.3f}  phase {int(rows['phase'][r])} ({rows['kind'][r]})  "
        text += "force-closure" if rows["fc"][r] == 1 else "not force-closure"
        if rows["modes"][r]:
            text += f"  modes {rows['modes'][r]}"
        label.set_text(text)
        canvas.draw()
        image = Image.frombuffer("RGBA", (width, height), canvas.buffer_rgba(), "raw", "RGBA", 0, 1)
        # Opaque: RGB is 3/4 of the bytes to compress (a fifth faster than RGBA or savefig).
        path = os.path.join(args.outdir, f"frame_{k + 1:04d}.png")
        image.convert("RGB").save(path, compress_level=1)

    # Worker j draws frames j, j + N, …; the first is this process.
    jobs = min(args.jobs, args.frames)
    children = []
    for j in range(1, jobs):
        pid = os.fork()
        if pid == 0:
            try:
                for k in range(j, args.frames, jobs):
                    draw(k)
            except BaseException as e:  # noqa: BLE001 - reported through the exit status
                print(f"matplotlib_frames: worker {j}: {e!r}", file=sys.stderr)
                os._exit(3)
            os._exit(0)
        children.append(pid)
    for k in range(0, args.frames, jobs):
        draw(k)
    status = 0
    for pid in children:
        _, code = os.waitpid(pid, 0)
        status = status or os.waitstatus_to_exitcode(code)
    if status:
        sys.exit(3)
    print(
        f"wrote {args.frames} frames {args.outdir}/frame_0001.png … "
        f"frame_{args.frames:04d}.png ({width}x{height})"
    )


if __name__ == "__main__":
    main()
