extends: box_2m.yaml
description: the box at 2 m in a dim room; analogue gain 4 brings up the image and its noise
lighting:
  ambient: 0.06
  headlight: 0.06
  lights: [{type: directional, dir: [0.3, 0.2, -1.0], diffuse: 0.1}]
lens:
  left: {gain: 4.0}
  right: {gain: 4.0}
  noise: {read_sigma_dn: 1.5, electrons_at_white: 2000.0}
# mean + 3 std of full's stereo checks (the agent's matcher) over 3 seeds and 3 variants (epe
# 1.11 +- 0.07, worst 1.21 px; bad2 19.6 +- 0.9, worst 21.1 %), rounded up
thresholds: {epe_px: 1.35, bad2_pct: 23.0}
variants:
  lighting.ambient: [0.04, 0.08]   # replaces box_2m's range (mappings merge key by key)
