extends: box_2m.yaml
description: >-
  the DE-CV report's robot (shared/seeds/002_...): two USB webcams about 6 cm apart on an AGV,
  320 x 240 px, calibrated with Tsai's method over 20 chessboard views, obstacles avoided from
  0.3 to 4.5 m (the agent's default depth band); here driving to the goal behind a box 2 m ahead
# Where each number comes from ("report": DE-CV, tables 2-1 to 2-4; "assumed": not in the
# report, a typical value for a USB webcam of that class):
rig:
  resolution: [320, 240]   # report: principal points near (160, 120) px
  focal: 373.4             # report: fx, fy 372.9-373.8 px (both cameras)
  baseline: 0.048          # report: right camera translation -47.8 mm (nominal "about 6 cm")
lens:
  left:   # report, table 2-1: kc = [0.195 -1.071 -0.011 -0.001 0]; principal (159.8, 91.2)
    k1: 0.195
    k2: -1.071
    p1: -0.0112
    p2: -0.0009
    principal_offset_px: [0.3, -28.3]
  right:  # report, table 2-2: kc = [0.196 -0.840 -0.014 0.007 0]; principal (167.1, 140.0)
    k1: 0.196
    k2: -0.840
    p1: -0.0143
    p2: 0.0067
    principal_offset_px: [7.6, 20.5]
  # report, table 2-3: rotation vector [-0.0076 0.1651 -0.0093] rad (Rodrigues, right camera);
  # as (yaw, pitch, roll) about the camera's y (down), x and z axes
  misalignment_rad: [0.165, -0.0076, -0.0093]
  noise: {read_sigma_dn: 2.0, electrons_at_white: 3000}  # assumed: a small CMOS webcam sensor
  jpeg_quality: 75          # assumed: the webcams' MJPEG over USB
  capture_skew_s: 0.015     # assumed: two free-running USB cameras, up to half a 30 fps frame
timing:
  fps: 10                   # assumed: what the report's laptop pipeline sustains
  latency_s: 0.1            # assumed: one frame of processing before the command
  drop_rate: 0.02           # assumed: USB frames lost now and then
calibration_session:        # report: 20 views of a chessboard (size assumed: 9 x 6, 40 mm)
  views: 20
  square: 0.04
  distance_m: [0.35, 1.0]
variants: {}
