"""``python3 -m fingergait.sweep`` (``fingergait sweep``): the command line, its messages and
exit codes."""
from __future__ import annotations

import argparse
import sys
from typing import Any, Optional, Sequence

from .results import OUTCOMES
from .runner import sweep
from .spec import SweepError

class _ArgumentParser(argparse.ArgumentParser):
    """argparse's, with a wrong command line as one line (the CLI's bad-input contract)."""

    def error(self, message: str):  # type: ignore[override]
        print(f"fingergait: sweep: {message} (fingergait sweep --help)", file=sys.stderr)
        raise SystemExit(2)


def connect(address: str) -> Any:
    """A client of the Dask scheduler at address; SweepError naming --scheduler and the
    address for one that is malformed (checked first where Dask can, so that no client is
    half made) or that does not answer within 10 s."""
    from distributed import Client
    from distributed.comm.addressing import parse_address, parse_host_port
    from distributed.comm.registry import get_backend

    def malformed(e: Exception) -> SweepError:
        return SweepError(f"--scheduler: {address!r}: not a scheduler address ({e}; "
                          "expected tcp://HOST:PORT)")
    try:
        scheme, location = parse_address(address)
        get_backend(scheme)  # a scheme Dask knows
        if scheme in ("tcp", "tls", "ws", "wss"):
            port = parse_host_port(location)[1]
            if not 0 < port < 65536:
                raise ValueError(f"port {port} out of range")
    except ValueError as e:
        raise malformed(e) from None
    try:
        return Client(address, timeout=10)
    except ValueError as e:
        raise malformed(e) from None
    except OSError as e:  # no scheduler there, or none that answers
        raise SweepError(f"--scheduler: {address!r}: {e}") from None


def main(argv: Optional[Sequence[str]] = None) -> int:
    ap = _ArgumentParser(prog="fingergait sweep",
                         description="Plan, run or test every point of a sweep on Dask")
    ap.add_argument("sweep", help="SWEEP.yaml")
    ap.add_argument("--out", required=True, help="Output directory")
    ap.add_argument("--scheduler", help="A Dask scheduler's address (tcp://HOST:PORT); "
                    "default: an embedded LocalCluster on 127.0.0.1")
    ap.add_argument("--workers", type=int, help="The embedded cluster's worker processes "
                    "(default: the cores; 0: one after the other in this process)")
    ap.add_argument("--resume", action="store_true", help="Skip the points already in --out")
    try:
        args = ap.parse_args(argv)
    except SystemExit as e:
        return 2 if e.code else 0
    if args.workers is not None and args.workers < 0:
        print(f"fingergait: --workers: must be ≥ 0, got {args.workers}", file=sys.stderr)
        return 2
    client = None
    try:
        if args.scheduler:
            client = connect(args.scheduler)
        # This process's threads are its own (Dask's, the bar's): its workers can be forks.
        rows = sweep(args.sweep, out=args.out, client=client, workers=args.workers,
                     resume=args.resume, worker_start="fork")
    except SweepError as e:
        print(f"fingergait: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt as e:
        print(f"fingergait: interrupted; {e}; --resume runs the rest", file=sys.stderr)
        return 130
    except OSError as e:
        print(f"fingergait: {e}", file=sys.stderr)
        return 2
    finally:
        if client is not None:
            client.close()
    counts = {o: sum(r["outcome"] == o for r in rows) for o in OUTCOMES}
    print(f"{args.sweep}: {len(rows)} points: " +
          ", ".join(f"{v} {k}" for k, v in counts.items() if v) + f"; wrote {args.out}/results.csv")
    return 0


if __name__ == "__main__":
    sys.exit(main())
