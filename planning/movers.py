"""Moving obstacles the stack sees: tracked from frame to frame, and the ground they will
cover next, so that the planner keeps clear of where a person or a cart is going and not only
of where it was (:class:`planning.settings.MoversConfig` says how).

The map alone cannot: a cart crossing the robot's route at the edge of the cameras' view is
mapped where it was seen, the planned path runs just in front of it, and the cart drives into
the robot's side. :meth:`MoverTracker.update` takes each frame's hit cells
(:attr:`planning.occupancy.LogOddsMap.hits`, and ``fresh``: those that read free before it),
groups them into blobs, and matches blobs to tracks (Hungarian assignment on the distance
from each track's predicted position, ``scipy.optimize.linear_sum_assignment``); a track's
velocity is fitted over its last ``window`` s of blob centres. :meth:`MoverTracker.predicted`
rasterises, for each moving track, its disc swept over the next ``horizon`` s: the navigator
treats those cells as obstacles (:class:`planning.navigator.Navigator`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy import ndimage
from scipy.optimize import linear_sum_assignment

from planning.grid import GridSpec
from planning.settings import MoversConfig

#: 8-connectivity for blobs of cells.
_EIGHT = np.ones((3, 3), bool)


@dataclass(frozen=True)
class Blob:
    """One frame's connected hit cells: centre (x, y) and radius (m, to the farthest cell's
    far corner), how many cells, and how many of them read free before the frame."""

    xy: np.ndarray
    radius: float
    cells: int
    fresh: int


@dataclass
class Track:
    """A blob followed over the last window: its observations, oldest first."""

    blobs: list[Blob] = field(default_factory=list)
    times: list[float] = field(default_factory=list)

    def add(self, t: float, blob: Blob, config: MoversConfig) -> None:
        """Append an observation and forget those older than the window before the latest
        whole view (partial views do not push whole ones out)."""
        self.times.append(t)
        self.blobs.append(blob)
        latest = self.times[int(np.flatnonzero(self._whole(config))[-1])]
        keep = next(i for i, ti in enumerate(self.times) if ti >= latest - config.window - 1e-9)
        del self.times[:keep], self.blobs[:keep]

    def _whole(self, config: MoversConfig) -> np.ndarray:
        """Which observations show at least ``partial`` times the most cells of any over the
        last window (not of any ever: one large early view, a person merged with what stood
        beside it, would leave every later view partial and the track without a fit)."""
        cells = np.array([b.cells for b in self.blobs])
        recent = np.asarray(self.times) >= self.times[-1] - config.window - 1e-9
        return cells >= config.partial * cells[recent].max()

    @property
    def radius(self) -> float:
        return max(b.radius for b in self.blobs)

    @property
    def last_t(self) -> float:
        return self.times[-1]

    def fit(self, config: MoversConfig) -> tuple[np.ndarray, np.ndarray] | None:
        """(position at the last observation's time, velocity), (2,) each, m and m/s, fitted
        by least squares over the window's whole views; None with too few or too short a
        span."""
        whole = self._whole(config)
        t = np.asarray(self.times)[whole]
        if len(t) < config.min_observations or t[-1] - t[0] < config.window / 2 - 1e-9:
            return None
        xy = np.array([b.xy for b in self.blobs])[whole]
        tc = t - t.mean()
        velocity = tc @ (xy - xy.mean(axis=0)) / (tc @ tc)
        return xy.mean(axis=0) + velocity * (self.last_t - t.mean()), velocity

    def moving(self, config: MoversConfig) -> tuple[np.ndarray, np.ndarray] | None:
        """The fit, when the track moves (speed within bounds, enough fresh cells, and a view
        large enough); the counts first, the fit only when they pass."""
        fresh, cells = sum(b.fresh for b in self.blobs), sum(b.cells for b in self.blobs)
        if (fresh < max(config.min_fresh, config.min_fresh_share * cells)
                or max(b.cells for b in self.blobs) < config.min_cells):
            return None
        fit = self.fit(config)
        if fit is None:
            return None
        speed = float(np.hypot(*fit[1]))
        return fit if config.min_speed <= speed <= config.max_speed else None


def blobs(hits: np.ndarray, fresh: np.ndarray, grid: GridSpec, max_extent: float) -> list[Blob]:
    """The frame's hit cells ((rows, cols) bool) grouped into blobs 8-connected within one cell
    (a gap of one missed cell does not split a person), those no wider than ``max_extent`` m
    (walls are not movers); fresh: (rows, cols) bool, the hits that read free before."""
    rows, cols = np.flatnonzero(hits.any(axis=1)), np.flatnonzero(hits.any(axis=0))
    if not len(rows):
        return []
    lo = np.maximum([rows[0] - 1, cols[0] - 1], 0)  # the frame's view: label only there
    window = (slice(lo[0], rows[-1] + 2), slice(lo[1], cols[-1] + 2))
    sub = hits[window]
    labels, n = ndimage.label(ndimage.binary_dilation(sub, _EIGHT), _EIGHT)
    labels = np.where(sub, labels, 0)
    rc = np.argwhere(labels)
    lab = labels[rc[:, 0], rc[:, 1]] - 1
    fresh = fresh[window]
    xy = grid.cell_to_world(rc + lo)
    count = np.bincount(lab, minlength=n)
    centre = np.column_stack([np.bincount(lab, xy[:, k], n) for k in range(2)]) / np.maximum(
        count, 1)[:, None]
    half = grid.resolution / 2
    lo, hi = np.full((n, 2), np.inf), np.full((n, 2), -np.inf)
    np.minimum.at(lo, lab, xy)
    np.maximum.at(hi, lab, xy)
    reach = np.zeros(n)
    np.maximum.at(reach, lab, np.hypot(*(xy - centre[lab]).T))
    n_fresh = np.bincount(lab, fresh[rc[:, 0], rc[:, 1]].astype(np.int64), n)
    small = (count > 0) & ((hi - lo).max(axis=1) + 2 * half <= max_extent)
    return [Blob(centre[i], float(reach[i] + half * np.sqrt(2)), int(count[i]), int(n_fresh[i]))
            for i in np.flatnonzero(small)]


class MoverTracker:
    """Tracks of the compact blobs the map's frames hit (see the module docstring).

    grid: the map's geometry; config: :class:`MoversConfig`.
    """

    def __init__(self, grid: GridSpec, config: MoversConfig | None = None) -> None:
        self.grid = grid
        self.config = config or MoversConfig()
        self.tracks: list[Track] = []

    def update(self, hits: np.ndarray, fresh: np.ndarray, t: float,
               camera_xy: np.ndarray) -> None:
        """One frame's hit cells and fresh hit cells ((rows, cols) bool) at time t (s), seen
        from the camera at camera_xy (world x, y, m)."""
        cfg = self.config
        self.tracks = [tr for tr in self.tracks if t - tr.last_t <= cfg.memory]
        found = [b for b in blobs(hits, fresh, self.grid, cfg.max_extent)
                 if np.hypot(*(b.xy - np.asarray(camera_xy, float)[:2])) <= cfg.max_range]
        matched: set[int] = set()
        if found and self.tracks:
            ahead = np.array([self._position(tr, t) for tr in self.tracks])
            at = np.array([b.xy for b in found])
            d = np.hypot(*(ahead[:, None, :] - at[None, :, :]).transpose(2, 0, 1))
            rows, cols = linear_sum_assignment(np.where(d <= cfg.gate, d, 1e9))
            for r, c in zip(rows, cols, strict=True):
                if d[r, c] <= cfg.gate:
                    self.tracks[r].add(t, found[c], cfg)
                    matched.add(int(c))
        for i, blob in enumerate(found):
            if i not in matched:
                track = Track()
                track.add(t, blob, cfg)
                self.tracks.append(track)

    def _position(self, track: Track, t: float) -> np.ndarray:
        fit = track.fit(self.config)
        return track.blobs[-1].xy if fit is None else fit[0] + fit[1] * (t - track.last_t)

    def moving(self) -> list[tuple[np.ndarray, np.ndarray, float, float]]:
        """(position, velocity, radius, last seen) of every moving track."""
        out = []
        for tr in self.tracks:
            fit = tr.moving(self.config)
            if fit is not None:
                out.append((fit[0], fit[1], tr.radius, tr.last_t))
        return out

    def discs(self, t: float) -> list[tuple[np.ndarray, np.ndarray, float]]:
        """(position at time t, velocity, radius) of each moving track's disc, m, m/s and m:
        its blob's radius plus ``margin``, grown by ``spread`` per second since it was last
        seen."""
        cfg = self.config
        return [(xy + v * (t - seen), v, radius + cfg.margin + cfg.spread * (t - seen))
                for xy, v, radius, seen in self.moving()]

    def predicted(self, t: float) -> np.ndarray:
        """(rows, cols) bool: the cells each moving track's disc (:meth:`discs`) sweeps from
        where it is at time t (s) over the next ``horizon`` s."""
        cfg, g = self.config, self.grid
        out = np.zeros(g.shape, bool)
        for a, v, r in self.discs(t):
            b = a + v * cfg.horizon  # a: where it is now; b: where it will be
            lo = np.maximum(g.world_to_cell(np.minimum(a, b) - r), 0)
            hi = np.minimum(g.world_to_cell(np.maximum(a, b) + r) + 1, g.shape)
            if (hi <= lo).any():
                continue
            rr, cc = np.mgrid[lo[0]:hi[0], lo[1]:hi[1]]
            cells = g.cell_to_world(np.stack([rr, cc], axis=-1)).reshape(-1, 2)
            ab = b - a
            s = np.clip((cells - a) @ ab / max(float(ab @ ab), 1e-18), 0.0, 1.0)
            near = np.hypot(*(a + s[:, None] * ab - cells).T) <= r
            out[rr.ravel()[near], cc.ravel()[near]] = True
        return out


Disc = tuple[np.ndarray, np.ndarray, float]
#: The gap to every mover (m) beyond which an evasive command is chosen for its progress
#: toward the goal instead of for more room.
EVADE_ROOM = 0.2
#: The evasive commands, as fractions of the top speed and turn rate: forward speeds with
#: turns, turns in place, and backing straight up at half speed.
_EVASIONS = (*((fv, fw) for fv in (0.0, 0.5, 1.0) for fw in (-1.0, -0.5, 0.0, 0.5, 1.0)),
             (-0.5, 0.0))
#: The step (rad) between the headings a turn-then-drive evasion may turn to.
TURN_STEP = np.pi / 8


@dataclass(frozen=True)
class Evasion:
    """An evasive manoeuvre: turn in place by ``turn`` rad (at the top turn rate; 0: no turn),
    then drive at (v, omega) (m/s, rad/s) for the rest of the horizon."""

    turn: float
    v: float
    omega: float

    def command(self, max_omega: float) -> tuple[float, float]:
        """The (v, ω) to drive now."""
        if self.turn:
            return 0.0, float(np.copysign(max_omega, self.turn))
        return self.v, self.omega

    def turned(self, pose: np.ndarray) -> np.ndarray:
        """The pose (x, y, yaw) the turn in place ends at, where the drive starts."""
        return np.asarray(pose, float)[:3] + np.array([0.0, 0.0, self.turn])

    def positions(self, pose: np.ndarray, max_omega: float, times: np.ndarray) -> np.ndarray:
        """(K, 2) world x, y at each of ``times`` (s) from ``pose`` (x, y, yaw)."""
        spin = abs(self.turn) / max_omega
        return arc_positions(self.turned(pose), self.v, self.omega, np.maximum(times - spin, 0.0))


def evasions(max_v: float, max_omega: float, max_turn: float) -> list[Evasion]:
    """The evasions :func:`evasive_command` weighs: forward speeds of 0, half and all of
    ``max_v`` with turns of 0, ±half and ±all of ``max_omega``, backing straight up at half
    ``max_v``, and turning in place to each heading :data:`TURN_STEP` apart up to ``max_turn``
    rad either way before driving straight on at ``max_v``."""
    out = [Evasion(0.0, fv * max_v, fw * max_omega) for fv, fw in _EVASIONS]
    for k in range(1, int(max_turn / TURN_STEP + 1e-9) + 1):
        out += [Evasion(side * k * TURN_STEP, max_v, 0.0) for side in (1.0, -1.0)]
    return out


def time_to_contact(discs: list[Disc], xy: np.ndarray, reach: float, horizon: float) -> float:
    """Seconds until the first disc (position, velocity, radius; :meth:`MoverTracker.discs`),
    moving on, comes within ``reach`` m of the still point ``xy``; inf when none does within
    ``horizon`` s (0 when one is there already)."""
    first = np.inf
    for a, v, r in discs:
        d = np.asarray(a, float) - np.asarray(xy, float)[:2]
        c = float(d @ d) - (r + reach) ** 2
        if c <= 0:
            return 0.0
        aa, b = float(v @ v), 2.0 * float(d @ v)
        root = b * b - 4.0 * aa * c
        if aa < 1e-12 or root < 0 or b >= 0:  # still, never that near, or moving away
            continue
        tau = (-b - np.sqrt(root)) / (2.0 * aa)
        if tau <= horizon:
            first = min(first, tau)
    return first


def arc_positions(pose: np.ndarray, v: float, omega: float, times: np.ndarray) -> np.ndarray:
    """(K, 2) world x, y of a robot at ``pose`` (x, y, yaw) driven at (v, ω) for each of
    ``times`` (s), along the exact arc."""
    x, y, yaw = (float(q) for q in np.asarray(pose, float)[:3])
    turn = omega * times
    if abs(omega) < 1e-9:
        s = v * times
        return np.column_stack([x + s * np.cos(yaw), y + s * np.sin(yaw)])
    r = v / omega
    return np.column_stack([x + r * (np.sin(yaw + turn) - np.sin(yaw)),
                            y - r * (np.cos(yaw + turn) - np.cos(yaw))])


def evasive_command(discs: list[Disc], pose: np.ndarray, goal_xy: np.ndarray, *,
                    reach: float, horizon: float, max_v: float, max_omega: float,
                    blocked, max_turn: float = 0.0) -> tuple[float, float]:
    """The (v, ω) (m/s, rad/s) to drive now so that a robot of radius ``reach`` at ``pose``
    gets out of the way of the discs (:meth:`MoverTracker.discs`) moving on over the next
    ``horizon`` s: the first command of one of the :func:`evasions` (those for which
    ``blocked(evasion)`` is true left out: the map's sweep check, the safety layer, unseen
    floor behind), the one that first keeps :data:`EVADE_ROOM` clear of them all
    over the horizon (or as near to that as any), then ends it out of their way (no disc
    would reach it within another horizon were it to stop there: not fleeing ahead of a
    mover along its path), then nearest the goal; standing still when every one is blocked."""
    times = np.linspace(horizon / 10, horizon, 10)
    goal = np.asarray(goal_xy, float)
    later = [(a + horizon * vel, vel, r) for a, vel, r in discs]
    scored = []
    for ev in evasions(max_v, max_omega, max_turn):
        xy = ev.positions(pose, max_omega, times)
        gap = min(float(np.hypot(*(xy - (a + times[:, None] * vel)).T).min()) - r
                  for a, vel, r in discs) - reach
        clear = time_to_contact(later, xy[-1], reach, horizon) > horizon
        v, omega = ev.command(max_omega)
        scored.append(((min(gap, EVADE_ROOM), clear, -float(np.hypot(*(xy[-1] - goal))),
                        -abs(omega), v >= 0), ev))
    # best first (a stable sort: ties keep the candidates' order); ``blocked`` (the safety
    # layer's check of the frame, the costly part) is asked only until one passes
    ranked = (ev for _, ev in sorted(scored, key=lambda c: c[0], reverse=True))
    best = next(ev for ev in ranked if not (ev.turn or ev.v or ev.omega) or not blocked(ev))
    return best.command(max_omega)
