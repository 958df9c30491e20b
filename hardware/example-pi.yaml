# stereonav Pi rig: copy this file, edit it, pass it with `stereonav pi ... --config pi.yaml`.
# Pins are BCM GPIO numbers. Every field is checked on load; unknown keys are errors.

role: stereo            # stereo: both cameras on this Pi (Pi 5 / CM4, CSI0 + CSI1)
                        # left / right: this Pi's camera in a two-Pi rig (or pass --role)
left:
  camera: 0             # libcamera number (`rpicam-hello --list-cameras`); CSI0 on a Pi 5
  size: [640, 480]      # width, height px: calibration stills and live frames use the same
  fps: 30
  rotation: 0           # 0 or 180 (= hflip + vflip)
  hflip: false
  vflip: false
  shutter_us: 10000     # fixed exposure, µs (must fit in one frame: <= 1e6 / fps)
  analogue_gain: 2.0    # fixed gain; null + shutter_us null = auto exposure
  colour_gains: [1.8, 1.6]  # fixed white balance (red, blue); null = auto white balance
  tolerance: 0.05       # what the camera reports may differ by 5 % (line / gain quantisation)
right:
  camera: 1
  size: [640, 480]
  fps: 30
  rotation: 0
  shutter_us: 10000
  analogue_gain: 2.0
  colour_gains: [1.8, 1.6]
pair_tolerance_s: null  # null = half a frame period
button_pin: 2           # push button between GPIO2 (header pin 3) and GND
button_bounce_s: 0.05
chessboard: [9, 6]      # INNER corners (a board of 10 x 7 squares is 9 x 6)
motors:
  left: {forward: 4, backward: 14}    # H-bridge inputs of the left motor (IN1, IN2)
  right: {forward: 17, backward: 18}  # add `enable: N` for a driver with an enable input,
                                      # `invert: true` for a motor wired the other way round
  pwm: true
  wheel_base: 0.16      # m between the wheels' contact points
  max_wheel_speed: 0.6  # m/s of a wheel at full duty: measure it
  limits: {max_v: 0.5, max_omega: 1.5, max_accel: 1.0, max_alpha: 3.0}  # as the simulator's
  command_timeout_s: 0.5
live:                   # `stereonav pi live`: where the rig sits, and the map
  camera:               # the LEFT camera's optical centre (as a scenario's agv.camera)
    x: 0.08             # m forward of the wheel axle's midpoint
    y: 0.03             # m to the left (a 6 cm rig centred on the robot)
    height: 0.25        # m above the floor
    pitch: 0.0          # rad, positive = looking down
  map_extent: 8.0             # map x in [-1, 8], y in [-4, 4] m around the start
  map_resolution: 0.05
  # the agent settings, as a scenario's `agent:` section (default: the simulator's agent)
  matcher: {backend: sgbm, confidence: false, min_texture: 0.1}   # --matcher overrides it
  navigator:
    inflation: {inscribed_radius: 0.18, inflation_radius: 0.5}  # robot radius, m
  follower: {lookahead: 0.35, goal_tolerance: 0.08}
