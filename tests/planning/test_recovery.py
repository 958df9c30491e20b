"""Recovery behaviours: the order, what each does to the drive and the map, giving up, and the
stack running them when the goal cannot be reached."""

import math

import numpy as np
import pytest

from planning.drive import DriveLimits
from planning.grid import GridSpec
from planning.navigator import Navigator
from planning.recovery import Recoveries
from planning.settings import MoversConfig, NavigatorConfig, RecoveryConfig
from planning.stack import build_stack
from planning.transforms import arc_step

GRID = GridSpec(0.05, (-2.0, -2.0), (80, 80))  # x, y in -2..2 m
CFG = RecoveryConfig(spin_angle=math.pi, spin_omega=1.0, wait_time=0.5, rounds=2)


def navigator(occupied=None):
    nav = Navigator(GRID, NavigatorConfig())
    nav.map.log_odds[:] = -1.0
    if occupied is not None:
        nav.map.log_odds[occupied] = 2.0
    nav.invalidate()
    return nav


def drive(rec, pose, t, dt=0.1, steps=400):
    """Integrate the active behaviour's commands until it ends; (pose, t, commands)."""
    pose = np.asarray(pose, float).copy()
    out = []
    for _ in range(steps):
        vw = rec.command(pose, t)
        if vw is None:
            return pose, t, out
        out.append(vw)
        v, w = vw
        pose = pose + dt * np.array([v * math.cos(pose[2]), v * math.sin(pose[2]), w])
        t += dt
    pytest.fail("behaviour never ended")


def test_behaviours_run_in_order_each_once_per_round_then_the_robot_gives_up():
    cfg = CFG.model_copy(update={"behaviours": ("wait", "spin", "back_up", "clear"),
                                 "spin_angle": 2 * math.pi})  # "clear" forgets what is ahead
    rec = Recoveries(cfg, navigator(), radius=0.18, view=(math.radians(30), 0.3))
    pose, t, names = np.zeros(3), 0.0, []
    while rec.begin("no path", pose, t):
        names.append(rec.active)
        pose, t, _ = drive(rec, pose, t)
    assert names == list(cfg.behaviours) * cfg.rounds
    assert rec.gave_up == "no path" and rec.counts() == dict.fromkeys(cfg.behaviours, 2)
    assert [a.round for a in rec.attempts] == [0] * 4 + [1] * 4


def test_spin_turns_the_angle_back_up_reverses_and_wait_stands_still():
    rec = Recoveries(CFG, navigator(), radius=0.18)
    assert rec.begin("safety stop", np.zeros(3), 0.0) and rec.active == "spin"
    pose, t, cmds = drive(rec, np.zeros(3), 0.0)
    assert all(v == 0.0 and w > 0 for v, w in cmds)
    assert math.pi <= pose[2] < math.pi + 0.11
    rec.begin("safety stop", pose, t)
    assert rec.active == "back_up"
    start = pose.copy()
    pose, t, cmds = drive(rec, pose, t)
    assert all(v < 0 and w == 0.0 for v, w in cmds)
    assert np.hypot(*(pose[:2] - start[:2])) == pytest.approx(CFG.back_up_distance, abs=0.011)
    rec.begin("safety stop", pose, t)
    rec.begin("safety stop", pose, t + 0.1)  # "clear" ends at once; then "wait"
    assert rec.active == "wait"
    _, t2, cmds = drive(rec, pose, t + 0.1)
    assert all(vw == (0.0, 0.0) for vw in cmds) and t2 - (t + 0.1) >= CFG.wait_time - 1e-9


def test_back_up_is_skipped_with_an_obstacle_behind():
    occupied = np.zeros(GRID.shape, bool)
    occupied[:, 30:34] = True  # a wall 0.3..0.5 m behind the robot at the origin facing +x
    rec = Recoveries(RecoveryConfig(behaviours=("back_up", "wait"), rounds=1),
                     navigator(occupied), radius=0.18)
    assert rec.begin("no progress", np.zeros(3), 0.0) and rec.active == "wait"
    assert rec.counts() == {"back_up": 0, "wait": 1}


def test_clear_forgets_only_what_the_cameras_see_again():
    nav = navigator(np.ones(GRID.shape, bool))
    rec = Recoveries(RecoveryConfig(behaviours=("clear",), clear_radius=1.0), nav, radius=0.18,
                     view=(math.radians(30), 0.3))
    assert rec.begin("goal blocked", np.zeros(3), 0.0)
    xy = GRID.cell_to_world(np.stack(np.indices(GRID.shape), axis=-1))
    r = np.hypot(xy[..., 0], xy[..., 1])
    bearing = np.abs(np.arctan2(xy[..., 1], xy[..., 0]))
    forgotten = nav.map.log_odds == 0.0
    np.testing.assert_array_equal(forgotten, (r <= 1.0) & (r >= 0.3)
                                  & (bearing <= math.radians(30)))


def test_progress_resets_the_sequence():
    nav = navigator()
    rec = Recoveries(CFG, nav, radius=0.18)
    ok = nav.plan(np.zeros(3), np.array([1.0, 0.0]))
    assert rec.watch(ok, 3.0, 0.0, safety_stop=False) == ""
    assert rec.watch(ok, 3.0, CFG.progress_timeout, safety_stop=False) == "no progress"
    rec.begin("no progress", np.zeros(3), CFG.progress_timeout)
    drive(rec, np.zeros(3), CFG.progress_timeout)
    assert rec.watch(ok, 2.0, 9.0, safety_stop=False) == ""  # 1 m closer: progress
    assert rec.begin("no progress", np.zeros(3), 9.0) and rec.active == CFG.behaviours[0]


def test_a_stack_walled_in_tries_its_recoveries_then_stays_stopped_and_says_why():
    occupied = _pen()
    nav = NavigatorConfig(recovery=CFG)
    stack = build_stack(GRID, (1.0, 0.0), limits=DriveLimits(), frame_period=0.1,
                        navigator=nav, known_occupied=occupied)
    pose, steps = np.zeros(3), []
    for k in range(300):
        steps.append(stack.step(None, pose, t=0.1 * k))
        v, w = steps[-1].command.v, steps[-1].command.omega
        pose = pose + 0.1 * np.array([v * math.cos(pose[2]), v * math.sin(pose[2]), w])
    assert steps[0].plan.status == "no_path" and steps[0].recovery == "spin"
    assert steps[-1].gave_up == "no path" and steps[-1].command.status == "gave up"
    assert steps[-1].recoveries == {"spin": 2, "back_up": 2, "wait": 2}  # no "clear"
    assert (stack.navigator.map.occupied == occupied).all()  # a true map is never cleared
    assert np.hypot(*pose[:2]) < 0.3  # it never drove off towards the pen


def test_back_up_is_skipped_into_unknown_space():
    nav = navigator()
    nav.map.log_odds[:, :38] = 0.0  # never seen behind the robot (x < -0.1 m)
    nav.invalidate()
    rec = Recoveries(RecoveryConfig(behaviours=("back_up", "wait"), rounds=1), nav, radius=0.18)
    assert rec.begin("no progress", np.zeros(3), 0.0) and rec.active == "wait"


def test_spin_is_skipped_with_an_obstacle_within_the_turning_radius():
    occupied = np.zeros(GRID.shape, bool)
    occupied[:, 44] = True  # a wall 0.2..0.25 m ahead of the robot at the origin facing +x
    nav = navigator(occupied)
    rec = Recoveries(RecoveryConfig(behaviours=("spin", "wait"), rounds=1), nav, radius=0.23)
    assert rec.begin("no path", np.zeros(3), 0.0) and rec.active == "wait"
    roomy = Recoveries(RecoveryConfig(behaviours=("spin", "wait"), rounds=1), nav, radius=0.18)
    assert roomy.begin("no path", np.zeros(3), 0.0) and roomy.active == "spin"


def _pen():
    """A pen round the goal at (1.0, 0.0): no path to it, a recovery at once."""
    occupied = np.zeros(GRID.shape, bool)
    occupied[20:60, 55] = occupied[20:60, 65] = True
    occupied[20, 55:66] = occupied[59, 55:66] = True
    return occupied


def _disc(centre, radius=0.2):
    rc = np.stack(np.mgrid[0:GRID.shape[0], 0:GRID.shape[1]], axis=-1)
    return np.hypot(*(GRID.cell_to_world(rc) - centre).transpose(2, 0, 1)) <= radius


def test_a_tracked_mover_walking_at_a_spinning_robot_makes_it_drop_the_spin_and_evade():
    """The robot, walled in, spins for a recovery; a person it tracks walks at it from 1.4 m
    at 0.4 m/s. With ``movers.evade`` it drops the spin and drives out of the way (status
    "evading", counted), and the person's path (the true one) never reaches it; without, it
    keeps spinning where the person walks through."""
    occupied = _pen()
    walk = np.array([0.0, -0.4])
    outcomes = {}
    for evade in (0.0, 1.5):
        movers = MoversConfig(enabled=True, evade=evade)
        nav = NavigatorConfig(recovery=CFG, movers=movers)
        stack = build_stack(GRID, (1.0, 0.0), limits=DriveLimits(), frame_period=0.1,
                            navigator=nav, known_occupied=occupied)
        tracker = stack.navigator.movers
        pose, gaps, statuses = np.zeros(3), [], []
        for k in range(40):
            t = 0.1 * k
            person = np.array([0.0, 1.4]) + walk * t
            hits = _disc(person)
            tracker.update(hits, hits, t, pose[:2])
            step = stack.step(None, pose, t=t)
            statuses.append(step.command.status)
            v, w = step.command.v, step.command.omega
            pose = arc_step(pose, v * 0.1, w * 0.1)
            gaps.append(float(np.hypot(*(pose[:2] - person - walk * 0.1))) - 0.2 - 0.18)
        outcomes[evade] = (statuses, min(gaps), step.evasions)
    statuses, gap, evasions = outcomes[0.0]
    assert "recovery: spin" in statuses and "evading" not in statuses and gap < 0
    statuses, gap, evasions = outcomes[1.5]
    assert statuses[0] == "recovery: spin" and "evading" in statuses
    assert evasions == statuses.count("evading") and gap > 0


def test_a_recovery_that_would_strike_a_mapped_obstacle_is_dropped_with_the_sweep_check():
    """The robot backs up for a recovery; then something is mapped just behind it. With the
    map's sweep check the reverse is dropped for the next behaviour; without, it goes on."""
    for horizon, reversed_on in ((0.0, True), (0.5, False)):
        nav = NavigatorConfig(sweep_horizon=horizon, recovery=CFG.model_copy(
            update={"behaviours": ("back_up", "wait"), "back_up_distance": 0.4}))
        stack = build_stack(GRID, (1.0, 0.0), limits=DriveLimits(), frame_period=0.1,
                            navigator=nav, known_occupied=_pen())
        pose, statuses = np.zeros(3), []
        for k in range(8):
            step = stack.step(None, pose, t=0.1 * k)
            statuses.append(step.command.status)
            if k == 1:
                stack.navigator.mark_occupied(np.array([[pose[0] - 0.23, 0.0]]))
            pose = arc_step(pose, step.command.v * 0.1, step.command.omega * 0.1)
        assert statuses[:2] == ["recovery: back_up"] * 2
        assert (statuses[-1] == "recovery: back_up") == reversed_on
        assert ("recovery: wait" in statuses) == (not reversed_on)
