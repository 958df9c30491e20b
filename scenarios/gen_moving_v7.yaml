# gen-moving-v6's rooms, movers, tracker, evasions and safety layer, with tracks that must look
# like something walking before they count as movers.
# Why: of the 152 tracks v6 took for movers over the nav suite's 32 members (at the suite's
# seeds), 95 lay a median of more than 0.5 m from every person and cart. 35 of them were runs
# of single free cells that depth noise hit (1-8 cells a view on average; a person's 12-60);
# 26 more were boxes and walls whose blobs slid as the robot saw them from new angles, 2-10 %
# of their cells fresh (read free before) where a person's were 17-60 %. Each drifted on for
# the 10 s memory; discs more than 0.6 m from any mover set off 433 of the 904 evading steps,
# and the detours around them cost SPL.
# Members: gen-moving-v7:INDEX (the same rooms as v0's to v6's).
extends: gen_moving_v6.yaml
description: generated room with moving people and carts, wide-angle pair, turning evasions, movers that look like people
agent:
  navigator:
    movers: {min_cells: 8, min_fresh_share: 0.1}
