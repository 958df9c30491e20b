# Closed-loop navigation on 55 generated scenes (sim.scenario.generator): cluttered rooms,
# corridors with doors, offices with tables, benches and panels (their v1s: the map's sweep
# check and near memory, as gen-moving-v4 has them), rooms with people and carts
# walking across the route (gen-moving-v7: the stack tracks what walks like a mover and steps out of its way,
# turning first where no held command gets clear, through a 102° pair: a person on a collision course with the robot holds a bearing of up to
# asin(u/v), 53° at the family's 0.4 m/s against the robot's 0.5 m/s, outside a 60° view;
# 32 members, since 8 and then 16 understated how often a person walks into it; remembers
# obstacles too near to measure, and its safety layer sees them). Each scene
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
  - {scenario: "gen-room-v1:0"}
  - {scenario: "gen-room-v1:1"}
  - {scenario: "gen-room-v1:2"}
  - {scenario: "gen-room-v1:3"}
  - {scenario: "gen-room-v1:4"}
  - {scenario: "gen-room-v1:5"}
  - {scenario: "gen-room-v1:6"}
  - {scenario: "gen-room-v1:7"}
  - {scenario: "gen-corridor-v1:0"}
  - {scenario: "gen-corridor-v1:1"}
  - {scenario: "gen-corridor-v1:2"}
  - {scenario: "gen-corridor-v1:3"}
  - {scenario: "gen-corridor-v1:4"}
  - {scenario: "gen-corridor-v1:5"}
  - {scenario: "gen-corridor-v1:6"}
  - {scenario: "gen-office-v1:0"}
  - {scenario: "gen-office-v1:1"}
  - {scenario: "gen-office-v1:2"}
  - {scenario: "gen-office-v1:3"}
  - {scenario: "gen-office-v1:4"}
  - {scenario: "gen-office-v1:5"}
  - {scenario: "gen-office-v1:6"}
  - {scenario: "gen-office-v1:7"}
  - {scenario: "gen-moving-v7:0"}
  - {scenario: "gen-moving-v7:1"}
  - {scenario: "gen-moving-v7:2"}
  - {scenario: "gen-moving-v7:3"}
  - {scenario: "gen-moving-v7:4"}
  - {scenario: "gen-moving-v7:5"}
  - {scenario: "gen-moving-v7:6"}
  - {scenario: "gen-moving-v7:7"}
  - {scenario: "gen-moving-v7:8"}
  - {scenario: "gen-moving-v7:9"}
  - {scenario: "gen-moving-v7:10"}
  - {scenario: "gen-moving-v7:11"}
  - {scenario: "gen-moving-v7:12"}
  - {scenario: "gen-moving-v7:13"}
  - {scenario: "gen-moving-v7:14"}
  - {scenario: "gen-moving-v7:15"}
  - {scenario: "gen-moving-v7:16"}
  - {scenario: "gen-moving-v7:17"}
  - {scenario: "gen-moving-v7:18"}
  - {scenario: "gen-moving-v7:19"}
  - {scenario: "gen-moving-v7:20"}
  - {scenario: "gen-moving-v7:21"}
  - {scenario: "gen-moving-v7:22"}
  - {scenario: "gen-moving-v7:23"}
  - {scenario: "gen-moving-v7:24"}
  - {scenario: "gen-moving-v7:25"}
  - {scenario: "gen-moving-v7:26"}
  - {scenario: "gen-moving-v7:27"}
  - {scenario: "gen-moving-v7:28"}
  - {scenario: "gen-moving-v7:29"}
  - {scenario: "gen-moving-v7:30"}
  - {scenario: "gen-moving-v7:31"}
