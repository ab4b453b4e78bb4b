"""What the package's modules share: the path type and the keyword renames."""
from __future__ import annotations

import functools
import os
import warnings
from typing import Any, Callable, TypeVar, Union

PathLike = Union[str, "os.PathLike[str]"]
_F = TypeVar("_F", bound=Callable[..., Any])


def _renamed_keywords(**renames: str) -> Callable[[_F], _F]:
    """Accepts each old keyword name (renames: old=new) with a DeprecationWarning, as the new
    one; both at once is a TypeError. The signature (inspect, help) shows the new names."""
    def decorate(func: _F) -> _F:
        @functools.wraps(func)
        def wrapper(*args: Any, **kwargs: Any) -> Any:
            for old, new in renames.items():
                if old in kwargs:
                    if new in kwargs:
                        raise TypeError(f"{func.__qualname__}() got both {new!r} and its "
                                        f"deprecated name {old!r}")
                    warnings.warn(f"{func.__qualname__}(): the keyword {old!r} is deprecated, "
                                  f"use {new!r}", DeprecationWarning, stacklevel=2)
                    kwargs[new] = kwargs.pop(old)
            return func(*args, **kwargs)
        wrapper._renamed_keywords = dict(renames)  # type: ignore[attr-defined]
        return wrapper  # type: ignore[return-value]
    return decorate
