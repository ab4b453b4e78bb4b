"""Ctrl-C during a sweep: never half a point on disk."""
from __future__ import annotations

import contextlib
import signal
import sys
import threading
from typing import Any

class Interrupt:
    """Ctrl-C (SIGINT) while the sweep runs in the main thread: a KeyboardInterrupt, except
    inside `with self.deferred():` (a point being written, the final files), where it waits
    for the block's end; so an interrupted sweep never leaves half a point.

    Python drops an exception raised in a destructor, printing it: a KeyboardInterrupt that
    falls in one (a Dask future's, released as the loop moves on) would be lost, the sweep
    running on to its end. While the sweep runs, such a one is not printed and the signal
    is sent again a moment later (:meth:`_unraisable`)."""

    def __init__(self) -> None:
        self.depth = 0
        self.pending = False
        self.active = False
        self.previous: Any = None
        self.previous_hook: Any = None
        self.installed = (threading.current_thread() is threading.main_thread() and
                          signal.getsignal(signal.SIGINT) is signal.default_int_handler)

    def _handler(self, signum: int, frame: Any) -> None:
        if self.depth:
            self.pending = True
        else:
            raise KeyboardInterrupt

    def _unraisable(self, unraisable: Any) -> None:
        if (self.active and unraisable.exc_type is not None and
                issubclass(unraisable.exc_type, KeyboardInterrupt)):
            threading.Timer(0.005, self._again).start()  # out of the destructor by then
        else:
            self.previous_hook(unraisable)

    def _again(self) -> None:
        if self.active:
            signal.pthread_kill(threading.main_thread().ident, signal.SIGINT)

    def __enter__(self) -> "Interrupt":
        if self.installed:
            self.previous = signal.signal(signal.SIGINT, self._handler)
            self.previous_hook, sys.unraisablehook = sys.unraisablehook, self._unraisable
            self.active = True
        return self

    def __exit__(self, *exc: Any) -> None:
        if self.installed:
            self.active = False
            sys.unraisablehook = self.previous_hook
            signal.signal(signal.SIGINT, self.previous)

    @contextlib.contextmanager
    def deferred(self):
        self.depth += 1
        try:
            yield
        finally:
            self.depth -= 1
        if not self.depth and self.pending:
            self.pending = False
            raise KeyboardInterrupt
