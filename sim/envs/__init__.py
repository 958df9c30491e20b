"""The Gymnasium environment: env, reward, wrappers and the overhead view.

Importing this package registers the environment ids (:mod:`sim.envs.registration`).
"""

from sim.envs import registration as _registration  # noqa: F401  (registers the ids)
