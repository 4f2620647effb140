"""Branch and bound over boxes in (t, v): a certified infimum (:func:`minimize`) and a certified cover.

:func:`minimize` is a best-first branch and bound for a certified lower bound of an infimum over
[t0, t1] x [v0, v1] (v0, v1 may be infinite); :func:`cover` subdivides boxes until a sound predicate
certifies every piece; :func:`domain_boxes` is the domain [0, T] x R as boxes.

Paper: hyp:A4 (mu_hat), hyp:stiffbody (C_f), hyp:Dfric, hyp:A1 (continuity).
"""

from __future__ import annotations

import heapq
import math
import time
import warnings
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from proofs_check.certified.interval.arithmetic import INF, Flags, Interval
from proofs_check.certified.interval.enclosure import Enclosure

# ---------------------------------------------------------------------- branch and bound

#: boxes between two local descents from the best point (they sharpen the upper bound cheaply)
POLISH_EVERY = 500
#: largest |v| to which tail boxes [a, +inf] are split; beyond it the tail box's enclosure stands
V_CAP = 1e12


@dataclass(frozen=True)
class Box:
    """The box t in [t.lo, t.hi], v in [v.lo, v.hi]."""

    t: Interval
    v: Interval

    def split_t(self) -> tuple[Box, Box]:
        m = self.t.mid
        return Box(Interval(self.t.lo, m), self.v), Box(Interval(m, self.t.hi), self.v)

    def split_v(self) -> tuple[Box, Box]:
        v = self.v
        if math.isinf(v.hi) and math.isfinite(v.lo):
            m = max(2.0 * v.lo, v.lo + 1.0) if v.lo >= 0 else 0.0
        elif math.isinf(v.lo) and math.isfinite(v.hi):
            m = min(2.0 * v.hi, v.hi - 1.0) if v.hi <= 0 else 0.0
        else:
            m = v.mid
        return Box(self.t, Interval(v.lo, m)), Box(self.t, Interval(m, v.hi))

    def as_dict(self) -> dict[str, list[float]]:
        return {"t": [self.t.lo, self.t.hi], "v": [self.v.lo, self.v.hi]}


@dataclass(frozen=True)
class Minimum:
    """Result of :func:`minimize`: lower <= inf f <= upper over the defined part of the domain.

    ``upper`` is a certified upper bound of f at the point ``argmin`` (a point evaluation);
    ``undefined`` lists leaf boxes on which f could not be shown to be defined; ``discontinuous``
    counts leaf boxes on which continuity could not be shown; ``converged`` is False when the box
    budget ran out before upper - lower <= tol.
    """

    lower: float
    upper: float
    argmin: tuple[float, float]
    boxes: int
    converged: bool
    undefined: tuple[Box, ...]
    discontinuous: int


def _can_split_v(b: Box, min_v: float) -> bool:
    v = b.v
    if math.isinf(v.lo) or math.isinf(v.hi):
        return max(abs(v.lo) if math.isfinite(v.lo) else 0.0, abs(v.hi) if math.isfinite(v.hi) else 0.0) < V_CAP
    return v.width > min_v * max(1.0, abs(v.mid))


def minimize(f: Enclosure, boxes: list[Box], *, tol: float, max_boxes: int, min_t: float, min_v: float,
             use_t: bool = True, use_v: bool = True, deadline: float | None = None) -> Minimum:
    """Best-first branch and bound: a certified lower bound of inf f over the union of ``boxes``.

    Each box is split in t or v (whichever raises the children's smaller lower bound more); the box
    with the smallest lower bound is refined first; point values at box centres give the upper
    bound. Stops when upper - lower <= tol, after ``max_boxes`` evaluations, or at ``deadline`` (a
    ``time.monotonic()`` value; the result is then as sound, only less tight, ``converged`` False).
    """
    heap: list[tuple[float, int, Box]] = []
    leaves: list[tuple[float, Box, Flags]] = []
    count = 0
    best_up, best_pt = INF, (boxes[0].t.mid, boxes[0].v.mid)

    def point(b: Box) -> None:
        nonlocal best_up, best_pt
        tm, vm = b.t.mid, b.v.mid
        val, fl = f.at(tm, vm)
        if fl.defined and val.hi < best_up:
            best_up, best_pt = val.hi, (tm, vm)

    def push(b: Box, val: Interval, fl: Flags) -> None:
        nonlocal count
        count += 1
        heapq.heappush(heap, (val.lo, count, b))
        flags_of[count] = fl

    flags_of: dict[int, Flags] = {}
    t_scale = max(max(b.t.width for b in boxes), 1e-300)
    v_scale = max(max((b.v.width for b in boxes if math.isfinite(b.v.width)), default=1.0), 1e-300)
    for b in boxes:
        val, fl = f(b.t, b.v)
        push(b, val, fl)
        point(b)
    def polish() -> None:
        # local descent from the best point (Nelder-Mead on the enclosures' midpoints), then the
        # value at the point found is certified by a point enclosure: it only ever lowers `upper`
        nonlocal best_up, best_pt
        from scipy.optimize import minimize as local_min
        lo_t, hi_t = min(b.t.lo for b in boxes), max(b.t.hi for b in boxes)
        lo_v, hi_v = min(b.v.lo for b in boxes), max(b.v.hi for b in boxes)

        def clip(p):
            return (min(max(p[0], lo_t), hi_t) if use_t else best_pt[0], min(max(p[1], lo_v), hi_v) if use_v else best_pt[1])

        def value(p):
            if not all(math.isfinite(c) for c in p):  # the simplex left the reals (infinite values)
                return INF
            val, fl = f.at(*clip(p))
            return val.mid if fl.defined and math.isfinite(val.mid) else INF

        start = best_pt
        scale = (max(1e-3 * t_scale, 1e-12), max(1e-3 * max(1.0, abs(start[1])), 1e-12))
        simplex = [start, (start[0] + scale[0], start[1]), (start[0], start[1] + scale[1])]
        with warnings.catch_warnings(), np.errstate(all="ignore"):
            warnings.simplefilter("ignore")  # inf - inf in the simplex arithmetic: handled by value()
            res = local_min(value, start, method="Nelder-Mead",
                            options={"maxfev": 200, "initial_simplex": simplex, "xatol": 1e-14, "fatol": 0.0})
        cand = tuple(float(c) for c in clip(res.x))
        if not all(math.isfinite(c) for c in cand):
            return
        val, fl = f.at(*cand)
        if fl.defined and val.hi < best_up:
            best_up, best_pt = val.hi, cand

    converged = False
    next_polish = 0
    while heap:
        lo, key, b = heap[0]
        if best_up - lo <= tol:
            converged = True
            break
        if count >= max_boxes or (deadline is not None and time.monotonic() > deadline):
            break
        if count >= next_polish:
            polish()
            next_polish = count + POLISH_EVERY
            if best_up - lo <= tol:
                converged = True
                break
        heapq.heappop(heap)
        fl = flags_of.pop(key)
        can_t = use_t and b.t.width > min_t
        can_v = use_v and _can_split_v(b, min_v)
        if not (can_t or can_v):
            leaves.append((lo, b, fl))
            continue
        options = []
        if can_t:
            options.append(b.split_t())
        if can_v:
            options.append(b.split_v())
        evaluated = [[(c, *f(c.t, c.v)) for c in pair] for pair in options]
        count += len(options) * 2 - 2
        scores = [min(val.lo for _, val, _ in pair) for pair in evaluated]
        if len(options) == 2 and abs(scores[0] - scores[1]) <= 1e-12 * (1.0 + abs(scores[0])):
            # a tie (e.g. both halves still contain the minimiser): split the relatively wider side,
            # else the search would halve one direction forever
            v_rel = INF if math.isinf(b.v.width) else b.v.width / v_scale
            best = evaluated[1] if v_rel >= b.t.width / t_scale else evaluated[0]
        else:
            best = evaluated[max(range(len(options)), key=lambda j: scores[j])]
        for c, val, cfl in best:
            push(c, val, cfl)
            point(c)
    rest = [(lo, b, flags_of[k]) for lo, k, b in heap]
    allb = leaves + rest
    lower = min((lo for lo, _, _ in allb), default=best_up)
    undefined = tuple(b for _, b, fl in allb if not fl.defined)
    discont = sum(1 for _, _, fl in allb if not fl.continuous)
    converged = converged and best_up - lower <= tol
    return Minimum(lower=lower, upper=best_up, argmin=best_pt, boxes=count, converged=converged,
                   undefined=undefined[:20], discontinuous=discont)


def domain_boxes(period: float, radius: float, *, tails: bool = True) -> list[Box]:
    """[0, T] x [-R, R] in two halves, plus the tails [0, T] x [R, +inf] and [0, T] x [-inf, -R]."""
    t = Interval(0.0, period)
    out = [Box(t, Interval(-radius, 0.0)), Box(t, Interval(0.0, radius))]
    if tails:
        out += [Box(t, Interval(radius, INF)), Box(t, Interval(-INF, -radius))]
    return out


@dataclass(frozen=True)
class Cover:
    """Result of :func:`cover`: the boxes on which the predicate could not be certified."""

    complete: bool
    unresolved: tuple[Box, ...]
    boxes: int


def cover(ok: Callable[[Box], bool], boxes: list[Box], *, max_boxes: int, min_t: float, min_v: float,
          t_scale: float, v_scale: float, use_t: bool = True, use_v: bool = True,
          deadline: float | None = None) -> Cover:
    """Subdivide ``boxes`` until ``ok`` certifies every piece, down to the minimum widths.

    ``ok(box)`` must be sound: True only if the property holds on the whole box. Pieces that reach
    the minimum widths (or that remain when ``max_boxes`` or the ``deadline`` is spent) are returned as
    unresolved.
    """
    stack = list(boxes)
    unresolved: list[Box] = []
    count = 0
    while stack:
        b = stack.pop()
        count += 1
        if ok(b):
            continue
        if count >= max_boxes or (deadline is not None and time.monotonic() > deadline):
            unresolved.append(b)
            unresolved.extend(stack)
            break
        can_t = use_t and b.t.width > min_t
        can_v = use_v and _can_split_v(b, min_v)
        if not (can_t or can_v):
            unresolved.append(b)
            continue
        infinite_v = math.isinf(b.v.lo) or math.isinf(b.v.hi)
        if can_v and (not can_t or infinite_v or b.v.width / v_scale >= b.t.width / t_scale):
            stack.extend(b.split_v())
        else:
            stack.extend(b.split_t())
    return Cover(complete=not unresolved, unresolved=tuple(unresolved[:50]), boxes=count)
