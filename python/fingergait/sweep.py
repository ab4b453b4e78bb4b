"""``python3 -m fingergait.sweep SWEEP.yaml --out DIR [--scheduler ADDRESS] [--workers N]
[--resume]``: the command of ``fingergait sweep`` (which hands its arguments here). The sweep
itself is :func:`fingergait.sweep` (``fingergait/_sweep/``); this module is only the command,
so that importing the package never shadows that function.
"""
import os
import sys

from ._sweep import main

if __name__ == "__main__":
    code = main()
    # By now every file of the sweep is written and closed and its cluster closed: what is
    # left, the interpreter's teardown (freeing the modules of Dask, numpy and matplotlib,
    # some 0.2 s of CPU), does nothing the command needs, so the process ends here.
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)
