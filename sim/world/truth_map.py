"""The ground-truth obstacle map of a scenario, computed from its geometry (not by rendering).

World frame REP-103, grid convention of :mod:`planning.grid` (rows along +y, columns along +x).
:func:`truth_occupancy` (:mod:`sim.scenario.footprints`, re-exported here): a cell is occupied
when the footprint of a wall or a static obstacle overlaps it with positive area, counting only
what could hit the robot: objects whose bottom lies below ``max_height`` (default: the top of
the AGV, its camera mount). The robot itself, the calibration target and moving obstacles are
not on it.

The robot's clearance is measured on the geometry itself, not on this map
(:func:`sim.scenario.footprints.footprint_clearance`).
"""

from __future__ import annotations

from sim.scenario.footprints import truth_occupancy

__all__ = ["truth_occupancy"]
