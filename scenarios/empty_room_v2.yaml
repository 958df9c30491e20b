# empty-room-v2: empty-room-v1 with the starter v2s' map settings (starter_v2_map.yaml).
extends: [empty_room_v1.yaml, starter_v2_map.yaml]
description: >-
  empty room; drive 4 m straight ahead; mapped with floor boundaries from cells of 8 points or more, near memory and the map's sweep check
