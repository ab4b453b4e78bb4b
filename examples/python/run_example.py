#!/usr/bin/env python3
"""Runs the 120° rotation of the ellipse by three fingers (section 7.3 of Chen & Burdick,
scenarios/ellipse_rotate_120.yaml) and plots the object's angle θ and the force-closure
margin ε against t, the gait phases shaded.

    python3 examples/python/run_example.py [--scenario FILE] [--out theta_epsilon.png]
"""

import argparse
import math
import pathlib

import matplotlib

matplotlib.use("Agg")  # headless: write a file, never open a window
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import fingergait as fg  # noqa: E402

EXAMPLE = pathlib.Path(__file__).resolve().parents[2] / "scenarios" / "ellipse_rotate_120.yaml"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--scenario", default=str(EXAMPLE), help="the scenario to run")
    parser.add_argument("--out", default="theta_epsilon.png", help="the PNG to write")
    args = parser.parse_args()

    run = fg.run(args.scenario)
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(8, 5))
    top.plot(run.t, np.degrees(run.theta), color="black")
    top.set_ylabel("θ (°)")
    # ε where the fingers in contact are force-closure; gaps where they are not.
    bottom.plot(run.t, np.where(run.fc, run.epsilon, np.nan), color="tab:blue")
    bottom.set_ylabel("ε (L1)")
    bottom.set_xlabel("t (s)")
    for phase in run.summary["phases"]:
        if phase["kind"] == "gait":
            for ax in (top, bottom):
                ax.axvspan(phase["t_start"], phase["t_end"], color="0.9", lw=0)
    top.set_title(f"{run.scenario.object}, μ = {run.scenario.mu}: "
                  f"θ = {math.degrees(run.theta[-1]):.3f}° after {len(run)} rows "
                  "(gaits shaded)")
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}: final θ {math.degrees(run.theta[-1]):.6f}°, "
          f"smallest ε in force closure {run.epsilon[run.fc].min():.4g}")


if __name__ == "__main__":
    main()
