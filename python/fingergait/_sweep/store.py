"""The output directory: each point's directory written whole or not at all, files replaced
atomically, and what a killed sweep left half-written cleaned away."""
from __future__ import annotations

import contextlib
import json
import os
import shutil
import tempfile
from typing import Any, Dict, Optional

def point_dir(out: str, k: int) -> str:
    return os.path.join(out, "points", f"{k:05d}")


def umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def write_atomic(path: str, text: str) -> None:
    d = os.path.dirname(path)
    os.makedirs(d, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix="." + os.path.basename(path) + ".tmp-", dir=d)
    try:
        os.fchmod(fd, 0o666 & ~umask())  # as open() would make it, not mkstemp's 0600
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


_TMP = ".tmp-"  # in the name of whatever is being written; none is left once a write ends


def store(out: str, result: Dict[str, Any]) -> None:
    """A point's directory, whole or not at all: its files and result.json (the mark of a
    point on disk) written into a hidden directory beside it, which is then renamed."""
    final = point_dir(out, result["point"])
    points = os.path.dirname(final)
    os.makedirs(points, exist_ok=True)
    tmp = tempfile.mkdtemp(prefix="." + os.path.basename(final) + _TMP, dir=points)
    try:
        os.chmod(tmp, 0o777 & ~umask())  # as os.mkdir would make it, not mkdtemp's 0700
        for name, text in result["files"].items():
            with open(os.path.join(tmp, name), "w", encoding="utf-8") as f:
                f.write(text)
        with open(os.path.join(tmp, "result.json"), "w", encoding="utf-8") as f:
            f.write(json.dumps({"point": result["point"], "row": result["row"]}, sort_keys=True))
        if os.path.isdir(final):  # the point run again (no --resume): the new one replaces it
            shutil.rmtree(final)
        os.rename(tmp, final)
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def clean(out: str) -> None:
    """What a sweep killed outright (SIGKILL, power) may have left half-written: hidden
    temporary files and point directories, never a finished point."""
    for d in (out, os.path.join(out, "points")):
        with contextlib.suppress(OSError):
            for name in os.listdir(d):
                if name.startswith(".") and _TMP in name:
                    path = os.path.join(d, name)
                    if os.path.isdir(path):
                        shutil.rmtree(path, ignore_errors=True)
                    else:
                        with contextlib.suppress(OSError):
                            os.unlink(path)


def stored_result(out: str, k: int, task_yaml: str) -> Optional[Dict[str, Any]]:
    """Point k's result on disk, if it is there and is of this point's task (a directory of
    another sweep's points is run again, not reused)."""
    d = point_dir(out, k)
    try:
        with open(os.path.join(d, "task.yaml"), encoding="utf-8") as f:
            if f.read() != task_yaml:
                return None
        with open(os.path.join(d, "result.json"), encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError):
        return None
