"""Shared test configuration: headless rendering, reproducible hypothesis runs, and a results
store of the session's own (every `stereonav run` appends to one: never the user's)."""

import os
import shutil
import tempfile

os.environ.setdefault("MUJOCO_GL", "egl")
os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
# set before any test module copies the environment for the commands it starts
_STORE_DIR = tempfile.mkdtemp(prefix="stereonav-test-store-")
os.environ["STEREONAV_STORE"] = os.path.join(_STORE_DIR, "results.sqlite")

from hypothesis import HealthCheck, settings  # noqa: E402 (after the environment)

# CI is reproducible: the same examples every run, no wall-clock deadline on a shared machine.
settings.register_profile(
    "ci", derandomize=True, deadline=None, max_examples=50,
    suppress_health_check=[HealthCheck.too_slow],
)
settings.register_profile("dev", deadline=None, max_examples=50)
settings.load_profile("ci" if os.environ.get("CI") else os.environ.get("HYPOTHESIS_PROFILE", "dev"))


def pytest_unconfigure(config):
    shutil.rmtree(_STORE_DIR, ignore_errors=True)
