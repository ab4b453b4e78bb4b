"""sweep.png, drawn with matplotlib's Figure and Agg canvas (not pyplot), whose import is
begun while the points run."""
from __future__ import annotations

import contextlib
import math
import os
import tempfile
import threading
from typing import Any, Dict, List, Optional, Sequence, Tuple

from .results import value_text
from .store import umask

def figure_spec(spec: Dict[str, Any]) -> Optional[Dict[str, Any]]:
    """The spec of sweep.png, its axes those that vary (an axis of one value is a setting,
    not a dimension); None where none or more than two vary. Values are told apart by their
    text in results.csv (so that 45 and 45.0 are one, and a list such as
    hand.fingers[*].base's is a value like any other)."""
    texts = [[value_text(v) for v in p] for p in spec["points"]]
    varying = [k for k in range(len(spec["paths"])) if len({t[k] for t in texts}) > 1]
    if not 1 <= len(varying) <= 2:
        return None
    return dict(spec, paths=[spec["paths"][k] for k in varying],
                points=[[p[k] for k in varying] for p in spec["points"]])


def _coordinates(values: Sequence[Any]) -> Tuple[List[float], Optional[List[str]]]:
    """An axis's values as coordinates: numbers as they are; else (a list, a SPEC string, a
    boolean) categories, the distinct values at 0, 1, ... in the order they come, and
    their labels (their text, shortened)."""
    if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values):
        return [float(v) for v in values], None
    order: Dict[str, int] = {}
    for v in values:
        order.setdefault(value_text(v), len(order))
    labels = [t if len(t) <= 24 else t[:23] + "…" for t in order]
    return [float(order[value_text(v)]) for v in values], labels


def _axis(ax: Any, which: str, path: str, labels: Optional[List[str]]) -> None:
    """Names an axis of the plot by its path; a categorical one gets its labels."""
    getattr(ax, f"set_{which}label")(path)
    if labels is not None:
        getattr(ax, f"set_{which}ticks")(range(len(labels)), labels, fontsize="small",
                                         rotation=20 if which == "x" else 0)
        getattr(ax, f"set_{which}lim")(-0.5, len(labels) - 0.5)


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
    x, labels = _coordinates([p[0] for p in spec["points"]])
    stages = _nan_for_none(rows, "stages")
    ok = [r.get("outcome") == "planned" for r in rows]
    ax.plot(x, stages, "o-", color="#3060a0", label="stages")
    _axis(ax, "x", spec["paths"][0], labels)
    ax.set_ylabel("stages", color="#3060a0")
    ax2 = ax.twinx()
    ax2.plot(x, _nan_for_none(rows, "min_epsilon"), "s--", color="#c06020", label="smallest ε")
    ax2.set_ylabel("smallest ε", color="#c06020")
    ax.scatter([xi for xi, o in zip(x, ok) if o], [s for s, o in zip(stages, ok) if o],
               s=80, facecolors="none", edgecolors="k", label="planned")
    ax.legend(loc="upper left")


def _plot_two_axes(fig: Any, ax: Any, spec: Dict[str, Any],
                   rows: Sequence[Dict[str, Any]]) -> None:
    """The map over the two axes: planned points coloured by ε (one colour where none has
    an ε), every other outcome its own mark."""
    x, x_labels = _coordinates([p[0] for p in spec["points"]])
    y, y_labels = _coordinates([p[1] for p in spec["points"]])
    eps = _nan_for_none(rows, "min_epsilon")
    ok = [r.get("outcome") == "planned" for r in rows]
    shown = [e for e, o in zip(eps, ok) if o]
    coloured = any(math.isfinite(e) for e in shown)
    at = ([xi for xi, o in zip(x, ok) if o], [yi for yi, o in zip(y, ok) if o])
    if coloured:
        sc = ax.scatter(*at, c=shown, cmap="viridis", s=120, marker="s",
                        label=f"planned ({sum(ok)}; colour: smallest ε)")
        fig.colorbar(sc, ax=ax, label="smallest ε")
    elif at[0]:
        ax.scatter(*at, color="#3060a0", s=120, marker="s", label=f"planned ({sum(ok)})")
    for outcome, mark, colour, label in (
            ("no_plan", "x", "#c02020", "no plan"),
            ("input_error", "P", "#909090", "task refused (input_error)"),
            ("run_failed", "v", "#e08000", "run failed"),
            ("internal_error", "*", "#000000", "internal error")):
        marked = [(xi, yi) for xi, yi, r in zip(x, y, rows) if r.get("outcome") == outcome]
        if marked:
            ax.scatter([a for a, _ in marked], [b for _, b in marked], marker=mark,
                       color=colour, s=70, label=f"{label} ({len(marked)})")
    _axis(ax, "x", spec["paths"][0], x_labels)
    _axis(ax, "y", spec["paths"][1], y_labels)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2, fontsize="small",
              frameon=False)
