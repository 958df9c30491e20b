"""The scenario registry, in the Gymnasium manner: ids such as ``box-2m-v0`` name files under
``scenarios/`` (shipped with the package: :data:`scenarios.DIR`); tags (``smoke``,
``regression``, ``slow``) let suites and CI pick scenarios.

:data:`SCENARIOS` is the one table of released scenarios. Importing :mod:`sim.envs` registers
each of them as a Gymnasium id too (``stereonav/box-2m-v0``, the scenario passed as a kwarg).
A released id never changes meaning: a changed scenario gets a new version (``-v1``) and the old
file stays; ``scenarios/pins.json`` (:mod:`sim.world.pins`) records each released id's content
hash, and a test fails when one changes. Add a scenario by adding a file and one line to
:data:`SCENARIOS`, then ``stereonav scenarios --pin``.

Scenario families (tag ``generated``: files with a ``generate:`` section, the seeded room
generator of :mod:`sim.scenario.generator`) are registered the same way; a member is named
``FAMILY:INDEX`` (``gen-room-v0:17``: the family's file with ``seed: 17``), usable wherever a
scenario id is (suites, ``stereonav episode``, ``gymnasium.make(..., scenario=...)``). The family
id alone is its file as written (seed 0). A generator change that alters any member is a new
family version.
"""

from __future__ import annotations

import difflib
import os
import re
from dataclasses import dataclass
from pathlib import Path

from scenarios import DIR as SCENARIOS_DIR
from stereo.errors import ConfigError

_ID = re.compile(r"^[a-z0-9][a-z0-9.]*(-[a-z0-9.]+)*-v\d+$")
#: profile: a real robot's rig, lens, noise and timing, with where each number came from.
TAGS = frozenset({"smoke", "regression", "slow", "calibration", "generated", "profile"})
_MEMBER = re.compile(r"^(?P<family>[^:]+):(?P<index>[^:]*)$")


@dataclass(frozen=True)
class ScenarioEntry:
    """id: registry id; path: the scenario file; tags: CI/suite selectors."""

    id: str
    path: Path
    tags: frozenset[str]


_REGISTRY: dict[str, ScenarioEntry] = {}


def register(scenario_id: str, file: str, tags: tuple[str, ...] = ()) -> None:
    """Register ``scenarios/<file>`` under ``scenario_id`` (``name-vN``)."""
    if not _ID.match(scenario_id):
        raise ValueError(f"scenario id {scenario_id!r} is not of the form name-vN")
    if scenario_id in _REGISTRY:
        raise ValueError(f"scenario id {scenario_id!r} is already registered")
    unknown = set(tags) - TAGS
    if unknown:
        raise ValueError(f"scenario {scenario_id}: unknown tags {sorted(unknown)}")
    _REGISTRY[scenario_id] = ScenarioEntry(scenario_id, SCENARIOS_DIR / file, frozenset(tags))


def entries(tag: str | None = None) -> list[ScenarioEntry]:
    """Registered scenarios (all, or those carrying ``tag``), sorted by id."""
    return sorted((e for e in _REGISTRY.values() if tag is None or tag in e.tags),
                  key=lambda e: e.id)


def family_member(text: str) -> tuple[str, int] | None:
    """(family id, index) of a member id ``FAMILY:INDEX``; None for anything else (a path: it
    holds a separator or ends in .yaml). A registered scenario that is not a family, an unknown
    family or an index that is not a whole number >= 0 is a ConfigError."""
    m = _MEMBER.match(text)
    if m is None or text.endswith((".yaml", ".yml")) or os.sep in text:
        return None
    family, index = m["family"], m["index"]
    entry = _REGISTRY.get(family)
    if entry is None:
        families = [e.id for e in _REGISTRY.values() if "generated" in e.tags]
        close = difflib.get_close_matches(family, families, n=3)
        hint = f"; did you mean {', '.join(close)}?" if close else ""
        raise ConfigError(f"{text!r}: {family!r} is not a registered scenario family{hint} "
                          f"(families: {', '.join(sorted(families))})")
    if "generated" not in entry.tags:
        raise ConfigError(f"{text!r}: {family} is a single scenario, not a family: only "
                          f"generated families take a member index")
    if not index.isdigit() or not index.isascii():
        raise ConfigError(f"{text!r}: the member index after {family}: must be a whole "
                          f"number >= 0, got {index!r}")
    return family, int(index)


def resolve(path_or_id: str | os.PathLike[str]) -> Path:
    """The file of a registry id, or ``path_or_id`` itself when it names a file."""
    text = os.fspath(path_or_id)
    if text in _REGISTRY:
        return _REGISTRY[text].path
    path = Path(text)
    try:
        is_file = path.is_file()
    except (OSError, ValueError):  # a name too long, a NUL: reading it says so
        is_file = True
    if is_file or path.suffix in (".yaml", ".yml") or os.sep in text:
        return path
    close = difflib.get_close_matches(text, list(_REGISTRY), n=3)
    hint = f"; did you mean {', '.join(close)}?" if close else ""
    raise ConfigError(f"{text!r} is neither a scenario file nor a registered scenario id{hint} "
                      f"(stereonav scenarios lists them)")


#: The released scenarios: (id, file under scenarios/, tags).
SCENARIOS: tuple[tuple[str, str, tuple[str, ...]], ...] = (
    ("empty-room-v0", "empty_room.yaml", ("smoke", "regression")),
    ("empty-room-v1", "empty_room_v1.yaml", ("smoke", "regression")),
    ("empty-room-v2", "empty_room_v2.yaml", ("smoke", "regression")),
    ("box-0.5m-v0", "box_0.5m.yaml", ("regression",)),
    ("box-0.5m-v1", "box_0.5m_v1.yaml", ("regression",)),
    ("box-0.5m-v2", "box_0.5m_v2.yaml", ("regression",)),
    ("box-1m-v0", "box_1m.yaml", ("smoke", "regression")),
    ("box-1m-v1", "box_1m_v1.yaml", ("smoke", "regression")),
    ("box-1m-v2", "box_1m_v2.yaml", ("smoke", "regression")),
    ("box-2m-v0", "box_2m.yaml", ("smoke", "regression")),
    ("box-2m-v1", "box_2m_v1.yaml", ("smoke", "regression")),
    ("box-2m-v2", "box_2m_v2.yaml", ("smoke", "regression")),
    ("box-4m-v0", "box_4m.yaml", ("regression",)),
    ("box-4m-v1", "box_4m_v1.yaml", ("regression",)),
    ("box-4m-v2", "box_4m_v2.yaml", ("regression",)),
    ("cluttered-room-v0", "cluttered_room.yaml", ("regression",)),
    ("cluttered-room-v1", "cluttered_room_v1.yaml", ("regression",)),
    ("cluttered-room-v2", "cluttered_room_v2.yaml", ("regression",)),
    ("corridor-gap-v0", "corridor_gap.yaml", ("regression",)),
    ("corridor-gap-v1", "corridor_gap_v1.yaml", ("regression",)),
    ("corridor-gap-v2", "corridor_gap_v2.yaml", ("regression",)),
    ("textureless-wall-v0", "textureless_wall.yaml", ("regression",)),
    ("textureless-wall-v1", "textureless_wall_v1.yaml", ("regression",)),
    ("textureless-wall-v2", "textureless_wall_v2.yaml", ("regression",)),
    ("low-light-v0", "low_light.yaml", ("regression",)),
    ("low-light-v1", "low_light_v1.yaml", ("regression",)),
    ("low-light-v2", "low_light_v2.yaml", ("regression",)),
    ("calib-session-v0", "calib_session.yaml", ("calibration", "regression")),
    ("pi-webcam-v0", "pi_webcam.yaml", ("profile",)),
    # generated families (members FAMILY:INDEX; see sim.scenario.generator)
    ("gen-room-v0", "gen_room.yaml", ("generated",)),
    ("gen-corridor-v0", "gen_corridor.yaml", ("generated",)),
    ("gen-office-v0", "gen_office.yaml", ("generated",)),
    ("gen-room-v1", "gen_room_v1.yaml", ("generated",)),
    ("gen-corridor-v1", "gen_corridor_v1.yaml", ("generated",)),
    ("gen-office-v1", "gen_office_v1.yaml", ("generated",)),
    ("gen-moving-v0", "gen_moving.yaml", ("generated",)),
    ("gen-moving-v1", "gen_moving_v1.yaml", ("generated",)),
    ("gen-moving-v2", "gen_moving_v2.yaml", ("generated",)),
    ("gen-moving-v3", "gen_moving_v3.yaml", ("generated",)),
    ("gen-moving-v4", "gen_moving_v4.yaml", ("generated",)),
    ("gen-moving-v5", "gen_moving_v5.yaml", ("generated",)),
    ("gen-moving-v6", "gen_moving_v6.yaml", ("generated",)),
    ("gen-moving-v7", "gen_moving_v7.yaml", ("generated",)),
)

for _id, _file, _tags in SCENARIOS:
    register(_id, _file, _tags)
