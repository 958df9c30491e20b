"""The scenario, suite and baseline files that ship with stereonav (package data).

:data:`DIR` is the one definition of where they are, in a source checkout and in an installed
wheel alike.
"""

from pathlib import Path

#: The folder holding ``*.yaml`` scenarios, ``suites/`` and ``baselines/``.
DIR = Path(__file__).resolve().parent
