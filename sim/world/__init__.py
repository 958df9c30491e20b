"""The simulated world: MuJoCo loading and rendering, the scene built from a scenario, the AGV,
the lens and sensor model, the stereo rig with exact truth, the true obstacle map and the
calibration sessions."""
