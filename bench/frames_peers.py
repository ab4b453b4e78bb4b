#!/usr/bin/env python3
"""The frame export against its peers, side by side (issue 26, bench/README.md).

Makes the 120° example's run (`fingergait run SCENARIO --no-frames`) and its MuJoCo export in
a temporary directory, then times three whole processes that each write the same frames
(count and size) as PNGs at zlib level 1:

  fingergait  fingergait render RUNDIR --only frames
  mujoco      fingergait_mujoco_frames MODEL.xml TRAJECTORY.csv OUTDIR   (bench/peers/)
  matplotlib  python3 bench/peers/matplotlib_frames.py RUNDIR OUTDIR     (bench/peers/)

each peer in two settings: MuJoCo with llvmpipe's rasteriser threads off and on
(LP_NUM_THREADS=0, its default, and 2), matplotlib in one process and in one per CPU (--jobs).
After one warm-up run of each, the five run in turns (fingergait, mujoco LP 0, matplotlib 1,
mujoco LP 2, matplotlib N, fingergait, ...) for ROUNDS rounds: wall time (perf_counter around
subprocess.run) and CPU time (user + system of the child, getrusage(RUSAGE_CHILDREN) deltas).
Every run's output directory is emptied before it starts (outside the timing) and checked
after it: FRAMES PNGs of the asked size. Prints min / median / max of each, and each peer's
median ratios against fingergait in its faster setting (the lower median wall time).

    cmake --build build -j2 --target fingergait fingergait_mujoco_frames
    python3 bench/frames_peers.py --build build [--baseline OLD/cli/fingergait]

--baseline times another fingergait build too (right after this one in every round, on a
copy of the run) and prints the median of the rounds' paired ratios.
"""

import argparse
import os
import resource
import shutil
import statistics
import struct
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(cmd, env=None):
    """Runs cmd; returns (wall s, CPU s). Exits with its output when it fails."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    proc = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if proc.returncode != 0:
        sys.exit(f"frames_peers: {' '.join(cmd)} failed ({proc.returncode}):\n"
                 f"{proc.stdout.decode(errors='replace')}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu


def check_frames(name, outdir, frames, width, height):
    """outdir holds frame_0001.png … of width × height (their PNG headers), and nothing else."""
    expected = [f"frame_{k:04d}.png" for k in range(1, frames + 1)]
    found = sorted(f for f in os.listdir(outdir) if f.endswith(".png"))
    if found != expected:
        sys.exit(f"frames_peers: {name} wrote {len(found)} PNGs in {outdir}, expected {frames}")
    for f in found:
        with open(os.path.join(outdir, f), "rb") as fh:
            head = fh.read(24)
        if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
            sys.exit(f"frames_peers: {name}: {f} is not a PNG")
        w, h = struct.unpack(">II", head[16:24])
        if (w, h) != (width, height):
            sys.exit(f"frames_peers: {name}: {f} is {w}x{h}, expected {width}x{height}")


def commit():
    try:
        out = subprocess.run(["git", "-C", ROOT, "describe", "--always", "--dirty"],
                             capture_output=True, text=True, check=True)
        return out.stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "?"


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--build", default="build", help="build directory (default: build)")
    p.add_argument("--scenario", default=os.path.join(ROOT, "scenarios/ellipse_rotate_120.yaml"))
    p.add_argument("--rounds", type=int, default=7)
    p.add_argument("--frames", type=int, default=40)
    p.add_argument("--size", default="960x720")
    p.add_argument("--python", default=sys.executable, help="the matplotlib peer's interpreter")
    p.add_argument("--keep", action="store_true", help="keep the temporary directory")
    p.add_argument("--baseline", help="another fingergait executable (an older build) to time "
                   "in the same rounds, on a copy of the run")
    args = p.parse_args()
    width, height = (int(v) for v in args.size.split("x"))

    fingergait = os.path.join(args.build, "cli", "fingergait")
    mujoco = os.path.join(args.build, "bench", "peers", "fingergait_mujoco_frames")
    for exe in (fingergait, mujoco):
        if not os.access(exe, os.X_OK):
            sys.exit(f"frames_peers: no {exe}: cmake --build {args.build} "
                     "--target fingergait fingergait_mujoco_frames")

    tmp = tempfile.mkdtemp(prefix="frames_peers.")
    try:
        rundir, mjdir = os.path.join(tmp, "run"), os.path.join(tmp, "mj")
        run([fingergait, "run", args.scenario, "--out", rundir, "--no-frames", "--no-view"])
        run([fingergait, "export", rundir, "--mujoco", mjdir])
        size = ["--frames", str(args.frames), "--size", args.size]
        mujoco_cmd = [mujoco, os.path.join(mjdir, "model.xml"),
                      os.path.join(rundir, "trajectory.csv"), os.path.join(tmp, "mujoco")] + size
        mpl_cmd = [args.python, os.path.join(ROOT, "bench/peers/matplotlib_frames.py"), rundir,
                   os.path.join(tmp, "matplotlib")] + size
        # (name, peer, command, output directory, environment): each peer in two settings,
        # llvmpipe's own threads off and on (LP_NUM_THREADS 0 and 2) for MuJoCo, one process
        # and one per CPU for matplotlib; the faster is the peer's figure.
        mujoco_out, mpl_out = os.path.join(tmp, "mujoco"), os.path.join(tmp, "matplotlib")
        base_run = os.path.join(tmp, "run_baseline")
        if args.baseline:
            shutil.copytree(rundir, base_run)
        ncpu = len(os.sched_getaffinity(0))
        commands = [
            ("fingergait", "fingergait", [fingergait, "render", rundir, "--only", "frames"] + size,
             os.path.join(rundir, "frames"), None),
            ("mujoco LP 0", "mujoco", mujoco_cmd, mujoco_out, dict(os.environ, LP_NUM_THREADS="0")),
            ("matplotlib 1", "matplotlib", mpl_cmd + ["--jobs", "1"], mpl_out, None),
            ("mujoco LP 2", "mujoco", mujoco_cmd, mujoco_out, dict(os.environ, LP_NUM_THREADS="2")),
            (f"matplotlib {ncpu}", "matplotlib", mpl_cmd + ["--jobs", str(ncpu)], mpl_out, None),
        ]
        if args.baseline:
            commands.insert(1, ("baseline", "baseline",
                                [args.baseline, "render", base_run, "--only", "frames"] + size,
                                os.path.join(base_run, "frames"), None))

        load0 = os.getloadavg()
        times = {name: [] for name, *_ in commands}
        for r in range(args.rounds + 1):  # round 0: the warm-up
            for name, _, cmd, outdir, env in commands:
                shutil.rmtree(outdir, ignore_errors=True)
                wall, cpu = run(cmd, env)
                check_frames(name, outdir, args.frames, width, height)
                if r > 0:
                    times[name].append((wall, cpu))
        load1 = os.getloadavg()
    finally:
        if args.keep:
            print(f"kept {tmp}")
        else:
            shutil.rmtree(tmp, ignore_errors=True)

    print(f"{args.frames} frames at {args.size}, {args.rounds} rounds after a warm-up; "
          f"commit {commit()}, {os.cpu_count()} CPUs, load average {load0[0]:.2f} at the start, "
          f"{load1[0]:.2f} at the end")
    print(f"{'':14}{'wall min':>10}{'median':>9}{'max':>9}{'CPU min':>11}{'median':>9}{'max':>9}")
    medians = {}
    for name, runs in times.items():
        wall = sorted(w for w, _ in runs)
        cpu = sorted(c for _, c in runs)
        medians[name] = (statistics.median(wall), statistics.median(cpu))
        print(f"{name:14}{wall[0]:9.3f}s{medians[name][0]:8.3f}s{wall[-1]:8.3f}s"
              f"{cpu[0]:10.3f}s{medians[name][1]:8.3f}s{cpu[-1]:8.3f}s")
    fg_wall, fg_cpu = medians["fingergait"]
    if args.baseline:
        pairs = list(zip(times["baseline"], times["fingergait"]))
        print(f"baseline/fingergait (medians of the {len(pairs)} paired rounds' ratios): "
              f"wall {statistics.median(b[0] / f[0] for b, f in pairs):.2f}x, "
              f"CPU {statistics.median(b[1] / f[1] for b, f in pairs):.2f}x")
    for peer in ("mujoco", "matplotlib"):
        best = min((name for name, p, *_ in commands if p == peer), key=lambda n: medians[n][0])
        print(f"{peer}/fingergait (medians; {best}, the faster setting): "
              f"wall {medians[best][0] / fg_wall:.2f}x, CPU {medians[best][1] / fg_cpu:.2f}x")

if __name__ == "__main__":
    main()
