# Closed-loop navigation on 55 generated scenes (sim.scenario.generator): cluttered rooms,
# corridors with doors, offices with tables, benches and panels, rooms with people and carts
# walking across the route (gen-moving-v2: the stack tracks movers; 32 members, since 8 and then
# 16 understated how often a person walks into the robot from outside its 60° view). Each scene
# is driven by the oracle (the true map: the upper bound) and by the stereo agent. Judged on:
# the stereo agent's successes against the oracle's, no collision with a static obstacle
# (collision_static_rate), SPL against the oracle's.
name: nav
description: >-
  Episodes of the oracle and the stereo agent on 55 generated scenes (8 rooms, 7 corridors with
  doors, 8 offices, 32 rooms with moving obstacles), one member index each.
timeout_s: 1200
tolerance: {rel: 0.05, abs: 1.0e-6}
tolerances:
  "occ_*": {rel: 0.05, abs: 0.05}
  "*_pct*": {rel: 0.05, abs: 1.0}
  "epe_px*": {rel: 0.05, abs: 0.05}
  min_clearance_m: {rel: 0.05, abs: 0.02}
  min_clearance_moving_m: {rel: 0.05, abs: 0.02}
  time_to_goal_s: {rel: 0.05, abs: 1.0}
checks:
  - {kind: episode, agent: oracle, name: episode-oracle}
  - {kind: episode, agent: stereo, name: episode-stereo}
scenarios:
  - {scenario: "gen-room-v0:0"}
  - {scenario: "gen-room-v0:1"}
  - {scenario: "gen-room-v0:2"}
  - {scenario: "gen-room-v0:3"}
  - {scenario: "gen-room-v0:4"}
  - {scenario: "gen-room-v0:5"}
  - {scenario: "gen-room-v0:6"}
  - {scenario: "gen-room-v0:7"}
  - {scenario: "gen-corridor-v0:0"}
  - {scenario: "gen-corridor-v0:1"}
  - {scenario: "gen-corridor-v0:2"}
  - {scenario: "gen-corridor-v0:3"}
  - {scenario: "gen-corridor-v0:4"}
  - {scenario: "gen-corridor-v0:5"}
  - {scenario: "gen-corridor-v0:6"}
  - {scenario: "gen-office-v0:0"}
  - {scenario: "gen-office-v0:1"}
  - {scenario: "gen-office-v0:2"}
  - {scenario: "gen-office-v0:3"}
  - {scenario: "gen-office-v0:4"}
  - {scenario: "gen-office-v0:5"}
  - {scenario: "gen-office-v0:6"}
  - {scenario: "gen-office-v0:7"}
  - {scenario: "gen-moving-v2:0"}
  - {scenario: "gen-moving-v2:1"}
  - {scenario: "gen-moving-v2:2"}
  - {scenario: "gen-moving-v2:3"}
  - {scenario: "gen-moving-v2:4"}
  - {scenario: "gen-moving-v2:5"}
  - {scenario: "gen-moving-v2:6"}
  - {scenario: "gen-moving-v2:7"}
  - {scenario: "gen-moving-v2:8"}
  - {scenario: "gen-moving-v2:9"}
  - {scenario: "gen-moving-v2:10"}
  - {scenario: "gen-moving-v2:11"}
  - {scenario: "gen-moving-v2:12"}
  - {scenario: "gen-moving-v2:13"}
  - {scenario: "gen-moving-v2:14"}
  - {scenario: "gen-moving-v2:15"}
  - {scenario: "gen-moving-v2:16"}
  - {scenario: "gen-moving-v2:17"}
  - {scenario: "gen-moving-v2:18"}
  - {scenario: "gen-moving-v2:19"}
  - {scenario: "gen-moving-v2:20"}
  - {scenario: "gen-moving-v2:21"}
  - {scenario: "gen-moving-v2:22"}
  - {scenario: "gen-moving-v2:23"}
  - {scenario: "gen-moving-v2:24"}
  - {scenario: "gen-moving-v2:25"}
  - {scenario: "gen-moving-v2:26"}
  - {scenario: "gen-moving-v2:27"}
  - {scenario: "gen-moving-v2:28"}
  - {scenario: "gen-moving-v2:29"}
  - {scenario: "gen-moving-v2:30"}
  - {scenario: "gen-moving-v2:31"}
