"""``python3 -m fingergait.sweep SWEEP.yaml --out DIR [--scheduler ADDRESS] [--workers N]
[--resume]``: the command of ``fingergait sweep`` (which hands its arguments here). The sweep
itself is :func:`fingergait.sweep` (``fingergait/_sweep.py``); this module is only the command,
so that importing the package never shadows that function.
"""
import sys

from ._sweep import main

if __name__ == "__main__":
    sys.exit(main())
