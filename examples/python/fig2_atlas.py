#!/usr/bin/env python3
"""Fig. 2 of Chen & Burdick (1993) with matplotlib: the force-closure regions of C_2 for two
fingers on the ellipse (4 cos u, 2.5 sin u) with mu = 0.3, from fg.atlas.

    python3 examples/python/fig2_atlas.py [--res 512] [--out fig2.png]
"""

import argparse
import math

import matplotlib

matplotlib.use("Agg")  # headless: write a file, never open a window
import matplotlib.pyplot as plt  # noqa: E402

import fingergait as fg  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--res", type=int, default=512, help="cells per axis")
    parser.add_argument("--out", default="fig2.png", help="the PNG to write")
    args = parser.parse_args()

    a = fg.atlas("ellipse:4,2.5", mu=0.3, fingers=2, res=args.res)  # a[i1, i2], 1: FC
    fig, ax = plt.subplots(figsize=(6, 6))
    # Cell i stands for u = (i + 0.5) 2 pi / res: the extent puts cell edges at 0 … 2 pi.
    ax.imshow(a.T, origin="lower", extent=(0, 2 * math.pi, 0, 2 * math.pi),
              cmap="Greys", vmin=0, vmax=1.6, interpolation="nearest")
    ticks = [0, math.pi / 2, math.pi, 3 * math.pi / 2, 2 * math.pi]
    labels = ["0", "π/2", "π", "3π/2", "2π"]
    ax.set_xticks(ticks, labels)
    ax.set_yticks(ticks, labels)
    ax.set_xlabel("u₁")
    ax.set_ylabel("u₂")
    ax.set_title(f"C₂ of the ellipse (4, 2.5), μ = 0.3: force-closure {a.mean():.1%}")
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out} ({args.res}x{args.res} cells, {int(a.sum())} force-closure)")


if __name__ == "__main__":
    main()
