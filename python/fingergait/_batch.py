"""Batch queries from numpy (issue 23): an object parsed once, and many grasps at once.

:class:`Shape` is a SPEC parsed into its curve once; every function that takes a SPEC takes a
Shape too (:func:`fc`, :func:`atlas`, :func:`mu_critical` and the batch functions), so a user
who asks many questions of one object pays the parse once. :func:`fc_batch` and
:func:`mu_critical_batch` answer one question per row of an (N, n) array of contact
parameters, in C++ on threads with the GIL released: each row's answer is the one-grasp
function's (:func:`fc`, :func:`mu_critical`) on that row, bit for bit.

Conventions of the batch functions: rows are numbered from 0, as numpy indexes them, and the
contacts (fingers) of a row from 1, as :func:`fc` numbers them in its modes and messages. A
row that :func:`fc` would refuse (a non-finite parameter, one above 1e6 in magnitude, two
contacts that coincide on the circle) fails the whole call with an InputError naming the
lowest such row: ``contacts: row 7: contact 2 must be finite and at most 1e6 in magnitude,
got nan``. Ctrl-C stops a batch (KeyboardInterrupt).

The names here are the package's: they are re-exported from :mod:`fingergait` (whose
tests find their docstring examples here).
"""

from __future__ import annotations

from typing import Any, List, NamedTuple, Optional, Sequence, Tuple, Union

import numpy as np

from . import _fingergait as _core
from .errors import InputError

__all__ = ["FcBatchResult", "Shape", "fc_batch", "mu_critical", "mu_critical_batch"]


class Shape:
    """An object's boundary curve, parsed once from its SPEC.

    Usable wherever a SPEC is (:func:`fc`, :func:`atlas`, :func:`fc_batch`,
    :func:`mu_critical`, :func:`mu_critical_batch`), and it gives the curve's geometry
    (core/curve.h) at arrays of parameters u: p(u), the unit tangent t = p'/|p'|, the inward
    normal n = R(+90 deg) t and the curvature (x'y'' - y'x'') / |p'|^3, each u of any finite
    value up to 1e6 in magnitude, taken modulo 2 pi. Immutable; pickled as its SPEC (a
    ``points:FILE`` shape reads its file again where it is unpickled).

    Two Shapes are equal when they are the same curve, the same p(u) at every u, so that
    every query of the one is answered as of the other: the same kind and numbers, which
    for ``ellipse``, ``circle`` and ``superellipse`` the canonical SPEC spells exactly, and
    for ``points:FILE`` the same points as read (one file named by two paths is one curve;
    a file changed between two parses gives two). Kinds differ even where they trace one
    set: ``circle:2`` and ``ellipse:2,2`` are different Shapes. A Shape is hashable, alike
    for equal Shapes, and never equal to a SPEC string.

    Parameters
    ----------
    spec : str
        The object, a SPEC: ``ellipse:A,B``, ``circle:R``, ``superellipse:A,B,P`` or
        ``points:FILE`` (a file of ``x y`` lines, counter-clockwise).

    Attributes
    ----------
    spec : str
        The canonical SPEC.
    max_radius : float
        rho = max |p(u)|, the largest distance from the object's origin to its boundary, by
        which epsilon divides moments.
    perimeter : float
        The length of the boundary.

    Raises
    ------
    InputError
        For a malformed SPEC, with the CLI's message.

    Examples
    --------
    >>> s = fg.Shape("ellipse:4,2.5")
    >>> s
    Shape('ellipse:4,2.5')
    >>> s.point([0.0, np.pi / 2]).round(12)
    array([[4. , 0. ],
           [0. , 2.5]])
    >>> s.normal(0.0), float(s.curvature(0.0))       # 4 / 2.5**2
    (array([-1., -0.]), 0.64)
    >>> fg.fc(s, mu=0.3, contacts=[0.0, 3.14159, 1.5]).modes
    [(1, 2)]
    >>> s == fg.Shape("ellipse:4.0,2.50"), s == fg.Shape("ellipse:2.5,4")
    (True, False)
    """

    __slots__ = ("_handle", "_hash")

    def __init__(self, spec: Union[str, "Shape"]) -> None:
        if isinstance(spec, Shape):
            self._handle = spec._handle
        elif isinstance(spec, str):
            self._handle = _core.Shape(spec)
        else:
            raise TypeError(f"spec: expected a SPEC string, got {type(spec).__name__}")
        self._hash: Optional[int] = None

    @property
    def spec(self) -> str:
        """The canonical SPEC, e.g. ``"ellipse:4,2.5"``."""
        return str(self._handle.spec)

    @property
    def max_radius(self) -> float:
        """rho = max_u |p(u)|, the largest distance from the origin to the boundary."""
        return float(self._handle.max_radius)

    @property
    def perimeter(self) -> float:
        """The length of the boundary, by adaptive Gauss-Kronrod quadrature (~1e-14)."""
        return float(self._handle.perimeter)

    def point(self, u: Any) -> np.ndarray:
        """The boundary points p(u) in the object frame.

        Parameters
        ----------
        u : float or array_like of float
            Curve parameters (radians), any shape.

        Returns
        -------
        numpy.ndarray of float64, shape u.shape + (2,)
            ``(x, y)`` of each point.

        Raises
        ------
        InputError
            For a u that is not finite or above 1e6 in magnitude, naming its index:
            ``u[3]: expected a finite number, got nan``.

        Examples
        --------
        >>> fg.Shape("circle:2").point(np.zeros((2, 3))).shape
        (2, 3, 2)
        """
        return self._handle.points(_parameters(u))  # type: ignore[no-any-return]

    def tangent(self, u: Any) -> np.ndarray:
        """The unit tangents t(u) = p'(u) / |p'(u)|, counter-clockwise.

        Parameters
        ----------
        u : float or array_like of float
            Curve parameters (radians), any shape.

        Returns
        -------
        numpy.ndarray of float64, shape u.shape + (2,)
            The unit tangent at each u.

        Raises
        ------
        InputError
            For a u that is not finite or above 1e6 in magnitude, naming its index.

        Examples
        --------
        >>> fg.Shape("circle:2").tangent(np.pi / 2).round(12)
        array([-1.,  0.])
        """
        return self._handle.tangents(_parameters(u))  # type: ignore[no-any-return]

    def normal(self, u: Any) -> np.ndarray:
        """The inward unit normals n(u) = R(+90 deg) t(u) = (-t_y, t_x).

        Parameters
        ----------
        u : float or array_like of float
            Curve parameters (radians), any shape.

        Returns
        -------
        numpy.ndarray of float64, shape u.shape + (2,)
            The inward unit normal at each u.

        Raises
        ------
        InputError
            For a u that is not finite or above 1e6 in magnitude, naming its index.

        Examples
        --------
        >>> fg.Shape("ellipse:4,2.5").normal([0.0, np.pi / 2]).round(12) + 0.0   # no -0.
        array([[-1.,  0.],
               [ 0., -1.]])
        """
        return self._handle.normals(_parameters(u))  # type: ignore[no-any-return]

    def curvature(self, u: Any) -> Any:
        """The curvatures kappa(u) = (x'y'' - y'x'') / |p'|^3, positive on a convex arc.

        Parameters
        ----------
        u : float or array_like of float
            Curve parameters (radians), any shape.

        Returns
        -------
        float or numpy.ndarray of float64, shape u.shape
            A float for a scalar u, else an array of u's shape.

        Raises
        ------
        InputError
            For a u that is not finite or above 1e6 in magnitude, naming its index.

        Examples
        --------
        >>> s = fg.Shape("ellipse:4,2.5")
        >>> s.curvature(np.pi / 2), s.curvature([0.0])    # b / a**2, a / b**2
        (0.15625, array([0.64]))
        """
        k = self._handle.curvatures(_parameters(u))
        return float(k) if k.ndim == 0 else k

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, Shape):
            return NotImplemented
        return self._handle is other._handle or bool(self._handle == other._handle)

    def __hash__(self) -> int:
        # Kept: a points shape's hash reads all its points.
        if self._hash is None:
            self._hash = hash(self._handle)
        return self._hash

    def __reduce__(self) -> Tuple[Any, Tuple[str]]:
        return (Shape, (self.spec,))

    def __repr__(self) -> str:
        return f"Shape({self.spec!r})"


ObjectLike = Union[str, Shape]


def _real(x: Any, what: str, expected: str) -> np.ndarray:
    """x as an array of float64, where it is real numbers: a masked array (whose mask would
    be lost), complex, boolean, text or object values are refused, not converted."""
    if isinstance(x, np.ma.MaskedArray):
        raise InputError(f"{what}: expected {expected}, got a masked array (its mask would be "
                         "ignored: pass the rows to test, or .filled())")
    try:
        a = np.asarray(x)
    except (TypeError, ValueError) as e:
        raise InputError(f"{what}: expected {expected}, {e}") from None
    if a.dtype.kind not in "iuf":
        got = "None" if x is None else f"values of dtype {a.dtype}"
        raise InputError(f"{what}: expected {expected}, got {got}")
    return a.astype(np.float64, copy=False)


def _parameters(u: Any) -> np.ndarray:
    return _real(u, "u", "numbers")


def _object(obj: Any) -> Any:
    """What the extension takes for an object: a Shape's parsed curve, or the SPEC string."""
    return obj._handle if isinstance(obj, Shape) else obj


def _contacts(contacts: Any) -> np.ndarray:
    a = _real(contacts, "contacts", "an (N, n) array of numbers")
    if a.ndim != 2:  # the extension's words; a scalar would reach it as shape (1,)
        raise InputError("contacts: expected an (N, n) array, one grasp of n contact parameters "
                         f"a row, got shape {a.shape}")
    return np.ascontiguousarray(a)


class FcBatchResult(NamedTuple):
    """The force-closure tests of N grasps, returned by :func:`fc_batch`.

    A named tuple ``(force_closure, modes, epsilon)`` of arrays, row r being
    :func:`fc`'s :class:`FcResult` of contacts row r, whose fields it names in the same order.

    Attributes
    ----------
    force_closure : numpy.ndarray of bool, shape (N,)
        Whether each row's contacts are force-closure (Definition 3.1, decided exactly).
    modes : numpy.ndarray of uint64, shape (N, k)
        Each row's FC contact modes (FCGRASPID's minimal force-closure finger sets) as bit
        masks, bit i - 1 set for finger i (``1 << 0 | 1 << 1 == 3`` is fingers 1 and 2), in
        :func:`fc`'s order, then zeros. k is the most modes of any row: one column per mode
        slot, 0 when no row is force-closure. A row has modes exactly when it is
        force-closure.
    epsilon : numpy.ndarray of float64, shape (N,)
        The Ferrari-Canny L1 margin of each row, moments divided by the object's
        ``max_radius``; 0 where not force-closure.

    Examples
    --------
    >>> r = fg.fc_batch("ellipse:4,2.5", 0.3, [[0.0, 3.14159, 1.5], [0.0, 0.5, 1.0]])
    >>> r.force_closure, r.modes
    (array([ True, False]), array([[3],
           [0]], dtype=uint64))
    >>> r.modes_of(0), r.modes_of(1)
    ([(1, 2)], [])
    >>> closed, modes, eps = r
    """

    force_closure: np.ndarray
    """(N,) bool, whether each row's contacts are force-closure."""
    modes: np.ndarray
    """(N, k) uint64, each row's FC modes as bit masks (bit i - 1: finger i), then zeros."""
    epsilon: np.ndarray
    """(N,) float64, each row's Ferrari-Canny L1 margin; 0 where not force-closure."""

    def modes_of(self, row: int) -> List[Tuple[int, ...]]:
        """A row's modes as :func:`fc` gives them: tuples of fingers numbered from 1.

        Parameters
        ----------
        row : int
            The row, from 0 (negative counts from the end, as numpy does).

        Returns
        -------
        list of tuple of int
            ``fc(...).modes`` of that row: empty when not force-closure.

        Examples
        --------
        >>> r = fg.fc_batch("circle:1", 0.5, [[0.0, 2.1, 4.2, 1.0]])
        >>> r.modes[0], r.modes_of(0)
        (array([ 7, 12], dtype=uint64), [(1, 2, 3), (3, 4)])
        """
        return [tuple(i + 1 for i in range(64) if int(m) >> i & 1)
                for m in self.modes[row] if m]


def fc_batch(shape: ObjectLike, mu: float, contacts: Any, threads: int = 0) -> FcBatchResult:
    """The force-closure verdict, FC contact modes and margin of each of N grasps.

    Row r of the result is :func:`fc` of ``contacts[r]``, computed by the same C++ calls on
    the same doubles (so equal to it bit for bit), without fc's cost of parsing the SPEC and
    converting a list for every grasp: about 0.45 us a grasp of 3 contacts on one core. The
    GIL is released and the rows are spread over ``threads`` threads; Ctrl-C stops the
    call (KeyboardInterrupt).

    Parameters
    ----------
    shape : Shape or str
        The object: a :class:`Shape`, or a SPEC (parsed once for the call).
    mu : float
        The Coulomb friction coefficient, in (0, 1e6], the same for every row.
    contacts : array_like of float, shape (N, n)
        One grasp a row: its n contact parameters u_i (radians), 2 <= n <= 64, each
        finite, at most 1e6 in magnitude and pairwise distinct on the circle (as
        :func:`fc` demands). N may be 0.
    threads : int, default 0
        Worker threads; 0 uses every hardware thread. The results do not depend on it.

    Returns
    -------
    FcBatchResult
        ``(force_closure, modes, epsilon)``: (N,) bool, (N, k) uint64 bit masks of the
        modes (bit i - 1 for finger i, one column a mode slot, zero-padded; see
        :class:`FcBatchResult`) and (N,) float64.

    Raises
    ------
    InputError
        For a malformed SPEC, a bad ``mu``, ``contacts`` not of shape (N, n) with
        2 <= n <= 64, a row :func:`fc` refuses (the message names the lowest such row, from
        0: ``contacts: row 7: contacts 1 and 3 coincide (u = 0 and 6.283185307179586)``), or
        a negative ``threads``.
    KeyboardInterrupt
        On Ctrl-C.

    Examples
    --------
    >>> s = fg.Shape("ellipse:4,2.5")
    >>> u = np.random.default_rng(1).uniform(0, 2 * np.pi, size=(100_000, 3))
    >>> r = fg.fc_batch(s, mu=0.3, contacts=u)
    >>> r.force_closure.shape, r.modes.shape, r.epsilon.dtype
    ((100000,), (100000, 2), dtype('float64'))
    >>> i = int(np.argmax(r.epsilon))
    >>> fg.fc(s, 0.3, u[i]) == (r.force_closure[i], r.modes_of(i), r.epsilon[i])
    True
    """
    closed, modes, eps = _core.fc_batch(_object(shape), float(mu), _contacts(contacts),
                                        int(threads))
    return FcBatchResult(closed, modes, eps)


def mu_critical(obj: ObjectLike, contacts: Sequence[float]) -> float:
    """The least friction coefficient at which a grasp is force-closure.

    mu* = inf { mu >= 0 : the grasp at friction mu is force-closure } (core/friction_margin.h),
    the value a run reports in ``Run.mu_critical``: the contacts resist every wrench iff
    mu > mu* (or already at mu = 0, possible from 4 contacts on). Found from the sign changes
    of the grasp map's triple scalar products in mu and confirmed by the exact test, to
    within 1e-9 relative; inf when the grasp is not force-closure even at mu = 1e4.

    Parameters
    ----------
    obj : Shape or str
        The object: a :class:`Shape` or a SPEC (as for :func:`fc`).
    contacts : sequence of float
        The contact parameters u_i (radians), 2 to 64 of them, pairwise distinct.

    Returns
    -------
    float
        mu*, >= 0; inf when no mu up to 1e4 makes the contacts force-closure.

    Raises
    ------
    InputError
        For a malformed SPEC, fewer than 2 or more than 64 contacts, a non-finite or
        repeated contact, with :func:`fc`'s message.

    Examples
    --------
    >>> m = fg.mu_critical("ellipse:4,2.5", [0.5, 2.5, 4.2])
    >>> m
    0.22130224783272223
    >>> fg.fc("ellipse:4,2.5", 1.001 * m, [0.5, 2.5, 4.2]).force_closure
    True
    >>> fg.fc("ellipse:4,2.5", 0.999 * m, [0.5, 2.5, 4.2]).force_closure
    False
    """
    return float(_core.mu_critical(_object(obj), [float(u) for u in contacts]))


def mu_critical_batch(shape: ObjectLike, contacts: Any, threads: int = 0) -> np.ndarray:
    """The least friction coefficient at which each of N grasps is force-closure.

    Element r is :func:`mu_critical` of ``contacts[r]``, by the same C++ call. The GIL is
    released and the rows spread over ``threads`` threads; Ctrl-C stops the call. About
    2.2 us a grasp of 3 contacts on one core.

    Parameters
    ----------
    shape : Shape or str
        The object: a :class:`Shape`, or a SPEC (parsed once for the call).
    contacts : array_like of float, shape (N, n)
        One grasp a row, as for :func:`fc_batch`.
    threads : int, default 0
        Worker threads; 0 uses every hardware thread. The result does not depend on it.

    Returns
    -------
    numpy.ndarray of float64, shape (N,)
        mu* of each row, >= 0; inf where no mu up to 1e4 makes the row force-closure.

    Raises
    ------
    InputError
        For a malformed SPEC, ``contacts`` not of shape (N, n) with 2 <= n <= 64, a row
        :func:`fc` refuses (naming the lowest such row, from 0), or a negative ``threads``.
    KeyboardInterrupt
        On Ctrl-C.

    Examples
    --------
    >>> s = fg.Shape("ellipse:4,2.5")
    >>> u = np.random.default_rng(2).uniform(0, 2 * np.pi, size=(1000, 3))
    >>> m = fg.mu_critical_batch(s, u)
    >>> m[0] == fg.mu_critical(s, u[0])
    True
    >>> r = fg.fc_batch(s, 0.3, u)
    >>> bool(np.array_equal(r.force_closure, m < 0.3))     # fc at 0.3 iff mu* < 0.3
    True
    """
    return _core.mu_critical_batch(  # type: ignore[no-any-return]
        _object(shape), _contacts(contacts), int(threads))
