"""Where the stereo rig sits on the robot: one model for the simulator's AGV and the Pi.

Cheap to import (pydantic and numpy only): scenario files and the Pi's configuration use it.
"""

from __future__ import annotations

import math

import numpy as np
from pydantic import Field

from planning.transforms import camera_mount, homogeneous
from stereo.config import Config


class CameraMount(Config):
    """The pose on the robot of the LEFT camera's optical centre, which is also the rectified
    left camera's (rectification turns the camera about its optical centre, by R1): the origin
    of the frame the stereo stack's point clouds are in.

    Robot frame REP-103: origin on the floor below the wheel axle's midpoint, x forward, y left,
    z up. x, y: position of the optical centre, m; height: its height above the floor, m;
    pitch: downward tilt of the optical axis, rad (positive = looking down; 0 = along the
    robot's +x). The right camera sits ``baseline`` m to the left camera's right (its +x in
    OpenCV axes: the robot's -y when level).

    The default is the simulator's AGV: a 6 cm rig centred 8 cm ahead of the axle, so the
    left camera is 3 cm left of the centre line, 25 cm up, level.
    """

    x: float = 0.08
    y: float = 0.03
    height: float = Field(0.25, gt=0)
    pitch: float = Field(0.0, ge=-math.pi / 2, le=math.pi / 2)

    def T_robot_cam(self) -> np.ndarray:
        """(4, 4) float64 pose of the left camera (OpenCV axes: x right, y down, z forward) in
        the robot frame."""
        return camera_mount(self.height, self.pitch, (self.x, self.y))

    def T_robot_rect(self, R1: np.ndarray) -> np.ndarray:
        """(4, 4) float64 pose of the rectified left camera in the robot frame, for the
        calibration's rectifying rotation R1 (3, 3) (points_rect = R1 @ points_cam):
        T_robot_cam @ [R1ᵀ | 0]."""
        return self.T_robot_cam() @ homogeneous(np.asarray(R1, np.float64).T, np.zeros(3))
