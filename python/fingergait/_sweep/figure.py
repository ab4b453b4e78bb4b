"""sweep.png, drawn with matplotlib's Figure and Agg canvas (not pyplot), whose import is
begun while the points run."""
from __future__ import annotations

import contextlib
import os
import tempfile
import threading
from typing import Any, Dict, List, Optional, Sequence, Tuple

from .store import umask

def figure_spec(spec: Dict[str, Any]) -> Optional[Dict[str, Any]]:
    """The spec of sweep.png, its axes those that vary (an axis of one value is a setting,
    not a dimension); None where there is no figure to draw: none or more than two vary, or
    a value is not a number."""
    numeric = all(isinstance(v, (int, float)) and not isinstance(v, bool)
                  for p in spec["points"] for v in p)
    varying = [k for k in range(len(spec["paths"])) if len({p[k] for p in spec["points"]}) > 1]
    if not numeric or not 1 <= len(varying) <= 2:
        return None
    return dict(spec, paths=[spec["paths"][k] for k in varying],
                points=[[p[k] for k in varying] for p in spec["points"]])


def figure_modules() -> Optional[Tuple[Any, Any]]:
    """matplotlib's Figure and its Agg canvas, or None without matplotlib. Not pyplot: it
    would set the backend of the whole process (a user's too) and keep figures alive."""
    try:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure
    except ImportError:
        return None
    return Figure, FigureCanvasAgg


class FigurePrefetch:
    """matplotlib imported on a thread of its own while the points run (about half a second
    of the client's, which the figure would otherwise add after them), started once a core
    of this machine has no point to run: from the start with one worker on two cores, in
    the sweep's tail with as many workers as cores."""

    def __init__(self, wanted: bool) -> None:
        self.wanted = wanted
        self.thread: Optional[threading.Thread] = None

    def running(self, points: int) -> None:
        """Told how many points are running; starts the import if a core is left free."""
        if self.wanted and self.thread is None and points < (os.cpu_count() or 1):
            # Not a daemon: an interrupted sweep's exit waits for the import to end rather
            # than tearing down the interpreter under it.
            self.thread = threading.Thread(target=figure_modules, name="fingergait-figure")
            self.thread.start()

    def join(self) -> None:
        if self.thread is not None:
            self.thread.join()


def draw_figure(spec: Dict[str, Any], rows: Sequence[Dict[str, Any]], path: str) -> None:
    """sweep.png: for one axis, stages and ε against it; for two, a map of outcome and ε."""
    shown = figure_spec(spec)
    modules = figure_modules() if shown is not None else None
    if shown is None or modules is None:
        return
    figure, canvas = modules
    fig = figure(figsize=(6.4, 4.0 if len(shown["paths"]) == 1 else 4.9), dpi=100)
    canvas(fig)
    ax = fig.subplots()
    if len(shown["paths"]) == 1:
        _plot_one_axis(ax, shown, rows)
    else:
        _plot_two_axes(fig, ax, shown, rows)
    ax.set_title(f"{os.path.basename(shown['source'])}: {shown['what']} over {len(rows)} points")
    fig.tight_layout()
    fd, tmp = tempfile.mkstemp(prefix=".sweep.png.tmp-", dir=os.path.dirname(path))
    os.fchmod(fd, 0o666 & ~umask())
    os.close(fd)
    try:
        fig.savefig(tmp, format="png", metadata={"Software": None})
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


def _nan_for_none(rows: Sequence[Dict[str, Any]], key: str) -> List[float]:
    return [r.get(key) if r.get(key) is not None else float("nan") for r in rows]


def _plot_one_axis(ax: Any, spec: Dict[str, Any], rows: Sequence[Dict[str, Any]]) -> None:
    """Stages and the smallest ε against the axis, the planned points circled."""
    x = [p[0] for p in spec["points"]]
    stages = _nan_for_none(rows, "stages")
    ok = [r.get("outcome") == "planned" for r in rows]
    ax.plot(x, stages, "o-", color="#3060a0", label="stages")
    ax.set_xlabel(spec["paths"][0])
    ax.set_ylabel("stages", color="#3060a0")
    ax2 = ax.twinx()
    ax2.plot(x, _nan_for_none(rows, "min_epsilon"), "s--", color="#c06020", label="smallest ε")
    ax2.set_ylabel("smallest ε", color="#c06020")
    ax.scatter([xi for xi, o in zip(x, ok) if o], [s for s, o in zip(stages, ok) if o],
               s=80, facecolors="none", edgecolors="k", label="planned")
    ax.legend(loc="upper left")


def _plot_two_axes(fig: Any, ax: Any, spec: Dict[str, Any],
                   rows: Sequence[Dict[str, Any]]) -> None:
    """The map over the two axes: planned points coloured by ε, every other outcome its
    own mark."""
    x = [p[0] for p in spec["points"]]
    y = [p[1] for p in spec["points"]]
    eps = _nan_for_none(rows, "min_epsilon")
    ok = [r.get("outcome") == "planned" for r in rows]
    sc = ax.scatter([xi for xi, o in zip(x, ok) if o], [yi for yi, o in zip(y, ok) if o],
                    c=[e for e, o in zip(eps, ok) if o], cmap="viridis", s=120, marker="s",
                    label=f"planned ({sum(ok)}; colour: smallest ε)")
    for outcome, mark, colour, label in (
            ("no_plan", "x", "#c02020", "no plan"),
            ("input_error", "P", "#909090", "task refused (input_error)"),
            ("run_failed", "v", "#e08000", "run failed"),
            ("internal_error", "*", "#000000", "internal error")):
        at = [(xi, yi) for xi, yi, r in zip(x, y, rows) if r.get("outcome") == outcome]
        if at:
            ax.scatter([a for a, _ in at], [b for _, b in at], marker=mark, color=colour,
                       s=70, label=f"{label} ({len(at)})")
    fig.colorbar(sc, ax=ax, label="smallest ε")
    ax.set_xlabel(spec["paths"][0])
    ax.set_ylabel(spec["paths"][1])
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2, fontsize="small",
              frameon=False)
