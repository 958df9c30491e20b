"""Simulation: scenarios, the MuJoCo world with exact truth, the Gymnasium env, episodes, the
regression harness and their commands.

Subpackages by concern, each importing only those before it:
``scenario`` ← ``world`` ← ``envs`` ← ``episodes`` ← ``harness`` ← ``cli``.
"""
