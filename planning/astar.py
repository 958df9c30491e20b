"""Optimal paths on an 8-connected occupancy grid: A* and jump point search, compiled with numba.

Moves go to the 8 neighbours; orthogonal moves cost 1, diagonal moves √2 (in cells), and a
diagonal move is allowed only when both orthogonal neighbours it passes are passable (no corner
cutting, the convention of the Moving AI grid benchmarks). With a cost map, entering a cell adds
its cost. The heuristic is the octile distance, which is consistent under these rules, so the
returned cost is optimal (up to float rounding, ~1e-12 relative).

Two kernels share the heap and the rules: plain A* (any non-negative entry costs) and, for
uniform costs, jump point search (Harabor & Grastien's no-corner-cutting variant: forced
neighbours arise only after straight moves), which expands only jump points and is the default
without a cost map. The open list is a 4-ary heap of int64 keys made from f's bit pattern, so
that it orders with integer compares: f values equal up to float rounding (2^-44 relative) tie,
and ties go to the larger g (closer to the goal). Results are deterministic. A thread's g, parent
and state arrays are kept between searches and stamped per search rather than cleared, so a
search costs what it visits, not the grid's size.
The kernels are cached by numba on disk (compiled once per installation); :func:`warm_up` loads
them before a timed first call.

Unknown cells are given as a separate ``unknown`` bool mask (a :class:`planning.grid.OccupancyMap`
provides both masks): with ``allow_unknown=True`` they are passable like free cells, with
``allow_unknown=False`` they are obstacles. Without a mask every non-occupied cell is free.
"""

from __future__ import annotations

import logging
import threading
from dataclasses import dataclass

import numba
import numpy as np
from llvmlite import ir
from numba import types
from numba.extending import intrinsic, overload

from stereo.errors import PlanningError

logger = logging.getLogger(__name__)

SQRT2 = float(np.sqrt(2.0))


@dataclass(frozen=True)
class GridPath:
    """A path on the grid.

    cells: (N, 2) int64 (row, col) from start to goal, consecutive cells 8-adjacent.
    cost: path length in cells (moves of 1 and √2) plus the cost map's costs of entered cells.
    expanded: number of nodes A* expanded to find it.
    """

    cells: np.ndarray
    cost: float
    expanded: int

    @property
    def length(self) -> float:
        """Geometric length in cells (equals ``cost`` without a cost map)."""
        return path_length(self.cells)


def path_length(cells: np.ndarray) -> float:
    """Euclidean length, in cells, of the polyline through (N, 2) points (row, col)."""
    cells = np.asarray(cells, np.float64)
    return float(np.hypot(*np.diff(cells, axis=0).T).sum()) if len(cells) > 1 else 0.0


def octile(a: tuple[int, int], b: tuple[int, int]) -> float:
    """Octile distance in cells: the 8-connected path length on an empty grid."""
    dr, dc = abs(a[0] - b[0]), abs(a[1] - b[1])
    return max(dr, dc) + (SQRT2 - 1.0) * min(dr, dc)


TIE_BITS = 8  # low mantissa bits of f that rank ties (f equal to ~2^-44 relative)
_TIE_MASK = (1 << TIE_BITS) - 1


def _float_bits(x: float) -> int:
    """The IEEE-754 bit pattern of a float64 as an int64 (monotone in x for x >= 0)."""
    return int(np.float64(x).view(np.int64))


@intrinsic
def _bitcast_int64(typingctx, x):  # pragma: no cover - compiled
    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], ir.IntType(64))
    return types.int64(types.float64), codegen


@overload(_float_bits)
def _float_bits_compiled(x):  # pragma: no cover - compiled
    return lambda x: _bitcast_int64(x)


@numba.njit(cache=True, inline="always")
def _key(f, g):  # pragma: no cover - compiled
    """Heap key of an entry with f = g + h >= 0: f's bits with the low TIE_BITS replaced by a rank
    that puts the larger g/f first. Keys order as f does, except that f values closer than
    2^-44 relative (equal up to float rounding) tie and are ranked by g, deeper first."""
    rank = 0
    if f > 0.0:
        rank = _TIE_MASK - min(int(g / f * (_TIE_MASK + 1)), _TIE_MASK)
    return (_float_bits(f) & ~_TIE_MASK) | rank


@numba.njit(cache=True, inline="always")
def _push(hk, hn, size, key, node):  # pragma: no cover - compiled
    """Insert into the 4-ary min-heap (hk, hn)[:size] (capacity checked by the caller)."""
    i = size
    while i > 0:
        p = (i - 1) >> 2
        if hk[p] <= key:
            break
        hk[i], hn[i] = hk[p], hn[p]
        i = p
    hk[i], hn[i] = key, node


@numba.njit(cache=True, inline="always")
def _pop(hk, hn, size):  # pragma: no cover - compiled
    """Remove and return the node at the root of the heap (hk, hn)[:size]; size - 1 remain."""
    top = hn[0]
    size -= 1
    key, node = hk[size], hn[size]
    i = 0
    while True:
        c = 4 * i + 1
        if c >= size:
            break
        m, mk = c, hk[c]
        for j in range(c + 1, min(c + 4, size)):
            if hk[j] < mk:
                m, mk = j, hk[j]
        if mk >= key:
            break
        hk[i], hn[i] = mk, hn[m]
        i = m
    hk[i], hn[i] = key, node
    return top


@numba.njit(cache=True)
def _grown(a, size):  # pragma: no cover - compiled
    out = np.empty(2 * a.shape[0], a.dtype)
    out[:size] = a[:size]
    return out


@numba.njit(cache=True, inline="always")
def _octile(u, goal, width):  # pragma: no cover - compiled
    ur = u // width
    gr = goal // width
    dr = abs(ur - gr)
    dc = abs((u - ur * width) - (goal - gr * width))
    return dr + 0.41421356237309515 * dc if dr > dc else dc + 0.41421356237309515 * dr


@numba.njit(cache=True)
def _search(b, extra, start, goal, width, jps, g, parent, mark, stamp):  # pragma: no cover
    """A* (``jps`` False; extra: (n,) entry costs or (0,)) or jump point search (``jps`` True,
    uniform costs) over the padded flat grid. b: (n,) bool blocked (border blocked); start, goal:
    flat indices. g, parent, mark: (n,) workspace reused across searches; a cell's g and parent
    are valid when mark == stamp (open) or stamp + 1 (closed), so no O(n) reset is needed.
    Returns (g at goal or inf, nodes expanded); parent holds the tree.

    The search runs in ``_astar_steps`` / ``_jps_steps``, which get the heap as arguments and hand
    back when it may overflow: a heap array reassigned inside the hot loop would cost numba
    reference counting on every push."""
    hk, hn = np.empty(1 << 8, np.int64), np.empty(1 << 8, np.int64)
    g[start] = 0.0
    parent[start] = start
    mark[start] = stamp
    size = 1
    hk[0], hn[0] = _key(_octile(start, goal, width), 0.0), start
    expanded = 0
    while True:
        if jps:
            size, expanded, g_goal, full = _jps_steps(b, start, goal, width, g, parent, mark,
                                                      stamp, hk, hn, size, expanded)
        else:
            size, expanded, g_goal, full = _astar_steps(b, extra, goal, width, g, parent, mark,
                                                        stamp, hk, hn, size, expanded)
        if not full:
            return g_goal, expanded
        hk, hn = _grown(hk, size), _grown(hn, size)


@numba.njit(cache=True)
def _astar_steps(b, extra, goal, width, g, parent, mark, stamp, hk, hn, size,
                 expanded):  # pragma: no cover - compiled
    """Plain A* from the heap (hk, hn)[:size] until the goal is closed or the open list is
    empty (returns (size, expanded, g at goal or inf, False)), or until the heap has fewer free
    slots than one expansion may push (returns (size, expanded, inf, True))."""
    use_extra = extra.shape[0] > 0
    closed = stamp + 1
    offs = np.array([-width, width, -1, 1, -width - 1, -width + 1, width - 1, width + 1])
    while size > 0:
        if size + 8 > hk.shape[0]:
            return size, expanded, np.inf, True
        u = _pop(hk, hn, size)
        size -= 1
        if mark[u] == closed:
            continue
        mark[u] = closed
        expanded += 1
        g0 = g[u]
        if u == goal:
            return size, expanded, g0, False
        for k in range(8):
            v = u + offs[k]
            if b[v] or mark[v] == closed:
                continue
            if k >= 4:  # diagonal: both orthogonal neighbours must be free
                if b[u + (-width if k < 6 else width)] or b[u + (-1 if k % 2 == 0 else 1)]:
                    continue
                ng = g0 + 1.4142135623730951
            else:
                ng = g0 + 1.0
            if use_extra:
                ng += extra[v]
            if mark[v] != stamp or ng < g[v]:
                mark[v] = stamp
                g[v] = ng
                parent[v] = u
                _push(hk, hn, size, _key(ng + _octile(v, goal, width), ng), v)
                size += 1
    return size, expanded, np.inf, False


@numba.njit(cache=True, inline="always")
def _jump_straight(b, x, step, side, goal):  # pragma: no cover - compiled
    """Jump from x along a straight step; side is a perpendicular offset. Returns the jump
    point (goal, or a cell with a forced neighbour) and the number of steps, or (-1, 0)."""
    y = x
    k = 0
    while True:
        y += step
        k += 1
        if b[y]:
            return -1, 0
        if y == goal:
            return y, k
        # forced neighbour: the cell beside us is free while the one beside our predecessor
        # is blocked (no corner cutting: it cannot be reached diagonally from behind)
        if (b[y - step + side] and not b[y + side]) or (b[y - step - side] and not b[y - side]):
            return y, k


@numba.njit(cache=True, inline="always")
def _jump_diagonal(b, x, vstep, hstep, goal):  # pragma: no cover - compiled
    """Jump from x diagonally (vstep + hstep); stops where a straight jump along either component
    finds a jump point. Returns (jump point, steps) or (-1, 0)."""
    y = x
    k = 0
    while True:
        if b[y + vstep] or b[y + hstep] or b[y + vstep + hstep]:
            return -1, 0
        y += vstep + hstep
        k += 1
        if y == goal:
            return y, k
        if _jump_straight(b, y, vstep, hstep, goal)[0] >= 0:
            return y, k
        if _jump_straight(b, y, hstep, vstep, goal)[0] >= 0:
            return y, k


@numba.njit(cache=True)
def _jps_steps(b, start, goal, width, g, parent, mark, stamp, hk, hn, size,
               expanded):  # pragma: no cover - compiled
    """Jump point search (Harabor & Grastien, no-corner-cutting rules) from the heap, uniform
    costs; parent is set for jump points only. Returns as :func:`_astar_steps`.

    Jump points whose key ties with the heap minimum last popped (level) would be popped next:
    they go on a stack, taken before the heap, instead (a third of the jump points on random
    grids). The stack lives in this call; it is pushed back onto the heap before handing back."""
    dirs = np.empty((8, 2), np.int64)  # (vertical offset, horizontal offset), flat
    closed = stamp + 1
    stack = np.empty(hk.shape[0], np.int64)
    ns = level = 0
    while size > 0 or ns > 0:
        if size + ns + 8 > hk.shape[0]:
            for i in range(ns):
                v = stack[i]
                _push(hk, hn, size, _key(g[v] + _octile(v, goal, width), g[v]), v)
                size += 1
            return size, expanded, np.inf, True
        if ns > 0:
            ns -= 1
            u = stack[ns]
        else:
            level = hk[0] >> TIE_BITS
            u = _pop(hk, hn, size)
            size -= 1
        if mark[u] == closed:
            continue
        mark[u] = closed
        expanded += 1
        g0 = g[u]
        if u == goal:
            return size, expanded, g0, False
        nd = 0
        if u == start:
            for dv in (-width, 0, width):
                for dh in (-1, 0, 1):
                    if dv != 0 or dh != 0:
                        dirs[nd, 0], dirs[nd, 1] = dv, dh
                        nd += 1
        else:
            p = parent[u]
            pr, ur = p // width, u // width
            dv = width * (int(ur > pr) - int(ur < pr))
            dh = int((u - ur * width) > (p - pr * width)) - int((u - ur * width) < (p - pr * width))
            if dv != 0 and dh != 0:  # diagonal arrival: natural successors only
                dirs[0, 0], dirs[0, 1] = dv, dh
                dirs[1, 0], dirs[1, 1] = dv, 0
                dirs[2, 0], dirs[2, 1] = 0, dh
                nd = 3
            else:  # straight arrival: forward, plus forced turns where the side behind is blocked
                step = dv + dh
                side = width if dh != 0 else 1
                dirs[0, 0], dirs[0, 1] = dv, dh
                nd = 1
                for s in (side, -side):
                    if b[u - step + s] and not b[u + s]:
                        sv, sh = (s, 0) if dh != 0 else (0, s)
                        dirs[nd, 0], dirs[nd, 1] = sv, sh
                        dirs[nd + 1, 0], dirs[nd + 1, 1] = sv + dv, sh + dh
                        nd += 2
        for i in range(nd):
            dv, dh = dirs[i, 0], dirs[i, 1]
            if dv != 0 and dh != 0:
                v, k = _jump_diagonal(b, u, dv, dh, goal)
                cost = k * 1.4142135623730951
            else:
                step = dv + dh
                v, k = _jump_straight(b, u, step, width if dh != 0 else 1, goal)
                cost = float(k)
            if v < 0 or mark[v] == closed:
                continue
            ng = g0 + cost
            if mark[v] != stamp or ng < g[v]:
                mark[v] = stamp
                g[v] = ng
                parent[v] = u
                key = _key(ng + _octile(v, goal, width), ng)
                if key >> TIE_BITS <= level:
                    stack[ns] = v
                    ns += 1
                else:
                    _push(hk, hn, size, key, v)
                    size += 1
    return size, expanded, np.inf, False


@numba.njit(cache=True)
def _trace(parent, start, goal, width):  # pragma: no cover - compiled
    """Cells (unpadded (row, col)) from start to goal, filling the straight or diagonal runs
    between consecutive parents."""
    n = 1
    u = goal
    while u != start:
        p = parent[u]
        n += max(abs(u // width - p // width), abs(u % width - p % width))
        u = p
    out = np.empty((n, 2), np.int64)
    u = goal
    i = n - 1
    out[i, 0], out[i, 1] = u // width - 1, u % width - 1
    while u != start:
        p = parent[u]
        ur, uc, pr, pc = u // width, u % width, p // width, p % width
        sr, sc = int(pr > ur) - int(pr < ur), int(pc > uc) - int(pc < uc)
        for _ in range(max(abs(ur - pr), abs(uc - pc))):
            ur += sr
            uc += sc
            i -= 1
            out[i, 0], out[i, 1] = ur - 1, uc - 1
        u = p
    return out


_WORKSPACE = threading.local()


def _workspace(n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, int]:
    """This thread's (g, parent, mark) arrays of at least n cells and a fresh stamp: reused
    across searches, so that a search costs what it visits rather than the grid's size."""
    ws = _WORKSPACE
    if getattr(ws, "mark", None) is None or ws.mark.shape[0] < n or ws.stamp > 2**31 - 4:
        ws.g, ws.parent = np.empty(n), np.empty(n, np.int64)
        ws.mark, ws.stamp = np.zeros(n, np.int32), 0
    ws.stamp += 2
    return ws.g, ws.parent, ws.mark, ws.stamp


def passable_mask(occupied: np.ndarray, *, cost: np.ndarray | None = None,
                  unknown: np.ndarray | None = None, allow_unknown: bool = True) -> np.ndarray:
    """(R, C) bool, True where A* may enter: not occupied, not unknown unless allowed, and a
    finite cost. Shapes are checked."""
    occupied = np.asarray(occupied)
    if occupied.ndim != 2 or occupied.dtype != np.bool_:
        raise TypeError(f"occupied must be a 2-D bool array, got {occupied.dtype} {occupied.shape}")
    blocked = occupied.copy()
    for name, arr in (("unknown", unknown), ("cost", cost)):
        if arr is not None and np.shape(arr) != occupied.shape:
            raise ValueError(f"{name} has shape {np.shape(arr)}, occupied {occupied.shape}")
    if unknown is not None and not allow_unknown:
        blocked |= np.asarray(unknown, bool)
    if cost is not None:
        blocked |= ~np.isfinite(cost)
    return ~blocked


def _check_endpoint(name: str, cell: tuple[int, int], passable: np.ndarray,
                    occupied: np.ndarray, snap: bool) -> tuple[int, int]:
    r, c = (int(v) for v in cell)
    rows, cols = passable.shape
    inside = 0 <= r < rows and 0 <= c < cols
    if inside and passable[r, c]:
        return r, c
    where = (f"outside the {rows}x{cols} grid" if not inside
             else "in an obstacle" if occupied[r, c]
             else "in an unknown cell (allow_unknown=False) or a cell of infinite cost")
    if not snap:
        raise PlanningError(f"{name} cell (row {r}, col {c}) is {where}; "
                            "snap=True would use the nearest free cell")
    free = np.flatnonzero(passable)
    if free.size == 0:
        raise PlanningError(f"{name} cell (row {r}, col {c}): the grid has no free cell")
    fr, fc = np.divmod(free, cols)
    best = int(np.argmin((fr - r) ** 2 + (fc - c) ** 2))  # first in row-major order on ties
    logger.info("%s (%d, %d) %s: snapped to (%d, %d)", name, r, c, where, fr[best], fc[best])
    return int(fr[best]), int(fc[best])


def astar(occupied: np.ndarray, start: tuple[int, int], goal: tuple[int, int], *,
          cost: np.ndarray | None = None, allow_unknown: bool = True,
          unknown: np.ndarray | None = None, snap: bool = False,
          algorithm: str = "auto") -> GridPath | None:
    """Shortest 8-connected path without corner cutting from ``start`` to ``goal``.

    occupied: (R, C) bool, True = obstacle. start, goal: (row, col).
    cost: optional (R, C) float, ≥ 0, added when entering a cell; inf = impassable.
    unknown: optional (R, C) bool mask of unknown cells; ``allow_unknown`` says whether they
        are passable.
    snap: move a start or goal that is outside the grid or not passable to the nearest passable
        cell (Euclidean in cells, first in row-major order on ties) instead of raising.
    algorithm: ``"jps"`` (jump point search; uniform costs only), ``"astar"`` (plain A*), or
        ``"auto"``: JPS without a cost map, A* with one. Both return an optimal path (possibly a
        different one of equal cost); ``expanded`` counts jump points for JPS.

    Returns None when the goal is unreachable. Raises :class:`PlanningError` naming the start or
    goal and its cell when it is outside the grid or not passable (unless ``snap``).
    """
    passable = passable_mask(occupied, cost=cost, unknown=unknown, allow_unknown=allow_unknown)
    if cost is not None and np.any(np.asarray(cost)[passable] < 0):
        raise ValueError("cost must be non-negative")
    start = _check_endpoint("start", start, passable, occupied, snap)
    goal = _check_endpoint("goal", goal, passable, occupied, snap)
    if algorithm not in ("auto", "astar", "jps"):
        raise ValueError(f"algorithm must be 'auto', 'astar' or 'jps', not {algorithm!r}")
    if algorithm == "jps" and cost is not None:
        raise ValueError("jump point search needs uniform costs: pass cost=None")
    blocked = np.pad(~passable, 1, constant_values=True)  # a blocked border: no bounds checks
    width = blocked.shape[1]
    s, t = (start[0] + 1) * width + start[1] + 1, (goal[0] + 1) * width + goal[1] + 1
    jps = cost is None and algorithm != "astar"
    extra = (np.zeros(0) if cost is None else
             np.pad(np.where(passable, np.asarray(cost, np.float64), 0.0), 1).ravel())
    g, parent, mark, stamp = _workspace(blocked.size)
    g_goal, expanded = _search(blocked.ravel(), extra, s, t, width, jps, g, parent, mark, stamp)
    if not np.isfinite(g_goal):
        logger.debug("astar %s -> %s: unreachable after %d expansions", start, goal, expanded)
        return None
    return GridPath(_trace(parent, s, t, width), float(g_goal), int(expanded))


def warm_up() -> None:
    """Compile (or load from numba's cache) the kernels now rather than on the first plan."""
    for algorithm in ("jps", "astar"):
        astar(np.zeros((2, 2), bool), (0, 0), (1, 1), algorithm=algorithm)
