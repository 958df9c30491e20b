# Closed-loop navigation on 39 generated scenes (sim.scenario.generator): cluttered rooms,
# corridors with doors, offices with tables, benches and panels, rooms with people and carts
# walking across the route (gen-moving-v1: the stack tracks movers). Each scene is driven by the oracle (the true map: the upper bound)
# and by the stereo agent. Judged on: the stereo agent's successes against the oracle's, no
# collision with a static obstacle (collision_static_rate), SPL against the oracle's.
name: nav
description: >-
  Episodes of the oracle and the stereo agent on 39 generated scenes (8 rooms, 7 corridors with
  doors, 8 offices, 16 rooms with moving obstacles), one member index each.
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
  - {scenario: "gen-moving-v1:0"}
  - {scenario: "gen-moving-v1:1"}
  - {scenario: "gen-moving-v1:2"}
  - {scenario: "gen-moving-v1:3"}
  - {scenario: "gen-moving-v1:4"}
  - {scenario: "gen-moving-v1:5"}
  - {scenario: "gen-moving-v1:6"}
  - {scenario: "gen-moving-v1:7"}
  - {scenario: "gen-moving-v1:8"}
  - {scenario: "gen-moving-v1:9"}
  - {scenario: "gen-moving-v1:10"}
  - {scenario: "gen-moving-v1:11"}
  - {scenario: "gen-moving-v1:12"}
  - {scenario: "gen-moving-v1:13"}
  - {scenario: "gen-moving-v1:14"}
  - {scenario: "gen-moving-v1:15"}
