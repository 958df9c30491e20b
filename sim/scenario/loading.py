"""Loading scenario files into :class:`~sim.scenario.schema.ScenarioSpec`: ``extends`` chains,
registry ids and seeded variants.

Two file-level keys are handled here:

- ``extends: base.yaml`` (path relative to the file, chains allowed; a cycle is an error): the
  base file is read first and this file is deep-merged onto it (:func:`deep_merge`: mappings
  merge key by key; lists and scalars are replaced as a whole), then the result is validated.
  ``extends: [a.yaml, b.yaml]`` merges the bases in order (b over a), then the file over them:
  one section shared by several scenarios lives in one file.
  ``name`` is never inherited: it defaults to the file's stem.

  Where a base may be (:func:`extends_target`): the path is taken relative to the extending
  file's folder (symlinks resolved) and must end up, symlinks resolved, inside the *scenario's
  tree* — the folder of the scenario file that was loaded, or below it — or inside the packaged
  scenarios (:data:`scenarios.DIR`). A base not found beside the extending file is looked up in
  the packaged scenarios, so any scenario can ``extends: base.yaml`` or ``extends:
  box_2m.yaml``. Anything else — an absolute path or ``..`` leading out of both, a symlink
  pointing out of them — is a ConfigError naming the file and the ``extends`` value, whether or
  not the target exists (a scenario cannot probe or echo files elsewhere).
- ``generate:`` (a :class:`sim.scenario.generator.RoomConfig`) makes the file a scenario family:
  the room generator draws the world, walls, floor, obstacles, start and goal from the file's
  ``seed`` and merges them over the file (and its base): the generator owns those sections,
  the file everything else (:func:`generated`). A member
  id ``FAMILY:INDEX`` (``gen-room-v0:17``) is the family's file with ``seed: INDEX``, named by
  its id.
- ``variants:`` maps a field path (``obstacles.0.pose.x``, ``lighting.ambient``) to ``[low,
  high]`` (uniform; integers when both bounds are integers) or ``{choices: [a, b, ...]}``; the
  schema checks the paths and bounds when the file loads, and :func:`sample_variant` draws one
  concrete scenario from a seed.

:func:`load_scenario` takes a registry id (``box-2m-v0``, ``gen-room-v0:17``;
:mod:`sim.scenario.registry`) or a path, :func:`load_scenario_file` a path;
:func:`list_scenarios` lists the registered ids. Like the schema, this module loads pydantic,
numpy and YAML only.
"""

from __future__ import annotations

import copy
import os
from pathlib import Path
from typing import Any

import numpy as np
import pydantic

from scenarios import DIR as SCENARIOS_DIR
from sim.scenario.footprints import robot_radius
from sim.scenario.generator import RoomConfig, generate_room
from sim.scenario.registry import ScenarioEntry, entries, family_member, resolve
from sim.scenario.schema import AgvSpec, ScenarioSpec, VariantChoices, assign_path
from stereo.config import Config, parse_config, read_yaml
from stereo.errors import ConfigError


def sample_variant(spec: ScenarioSpec, seed: int) -> ScenarioSpec:
    """One concrete scenario drawn from ``spec.variants`` with ``numpy.random.default_rng(seed)``.

    Paths are drawn in the order the file lists them. The result has ``seed = seed`` (so the
    textures and the sensor noise follow it too) and no variants.
    """
    rng = np.random.default_rng(seed)
    data = spec.model_dump(mode="json", exclude={"variants"})
    for path, variant in spec.variants.items():
        if isinstance(variant, VariantChoices):
            value = variant.choices[int(rng.integers(len(variant.choices)))]
        else:
            low, high = variant
            if isinstance(low, int) and isinstance(high, int):
                value = int(rng.integers(low, high + 1))
            else:
                value = float(rng.uniform(low, high))
        assign_path(data, path, value)
    data["seed"] = int(seed)
    return parse_config(ScenarioSpec, data, source=f"{spec.name or 'scenario'} (variant {seed})")


# ---------------------------------------------------------------------------- loading


def deep_merge(base: Any, override: Any) -> Any:
    """``override`` onto ``base``: mappings merge recursively, anything else is replaced."""
    if isinstance(base, dict) and isinstance(override, dict):
        out = copy.deepcopy(base)
        for key, value in override.items():
            out[key] = deep_merge(base[key], value) if key in base else copy.deepcopy(value)
        return out
    return copy.deepcopy(override)


def _inside(path: Path, roots: tuple[Path, ...]) -> bool:
    return any(path == root or path.is_relative_to(root) for root in roots)


def extends_target(path: Path, name: str, tree: Path) -> Path:
    """The file that ``extends: name`` in the (resolved) file ``path`` names, confined to the
    scenario's ``tree`` (a resolved folder) and the packaged scenarios (see the module
    docstring); anything else raises ConfigError naming ``path`` and ``name``."""
    roots = (tree, SCENARIOS_DIR)
    where = f"{path}: extends: {name!r}"
    try:
        candidate = (path.parent / name).resolve()
    except (OSError, RuntimeError, ValueError) as exc:  # a link loop, a NUL in the name
        raise ConfigError(f"{where}: not a usable file name ({exc})") from None
    if not _inside(candidate, roots):
        kind = "an absolute path" if Path(name).is_absolute() else "a path"
        raise ConfigError(f"{where} is {kind} outside the scenario's folder {tree} and the "
                          "packaged scenarios")
    try:
        if candidate.is_file():
            return candidate
        packaged = (SCENARIOS_DIR / name).resolve()
        if not Path(name).is_absolute() and _inside(packaged, (SCENARIOS_DIR,)) \
                and packaged.is_file():
            return packaged
    except OSError as exc:  # a name too long
        raise ConfigError(f"{where}: not a usable file name ({exc.strerror or exc})") from None
    raise ConfigError(f"{path}: extends: file not found: {path.parent / name} (nor among the "
                      f"packaged scenarios)")


def _read_merged(path: Path, chain: tuple[Path, ...] = (), tree: Path | None = None,
                 ) -> tuple[dict[str, Any], str]:
    """The file's mapping with its ``extends`` chain merged in, and a source label for errors.

    tree: the resolved folder of the scenario file that was loaded (default: this file's)."""
    path = path.resolve()
    tree = tree or path.parent
    if path in chain:
        cycle = " -> ".join(str(p) for p in (*chain, path))
        raise ConfigError(f"{path}: extends: cycle {cycle}")
    data = read_yaml(path)
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise ConfigError(f"{path}: expected a mapping of fields, got {type(data).__name__}")
    names = data.pop("extends", None)
    if names is None:
        return data, str(path)
    if isinstance(names, str) or not isinstance(names, list) or not names:
        names = [names]
    merged: dict[str, Any] = {}
    sources = []
    for name in names:
        if not isinstance(name, str) or not name.strip():
            raise ConfigError(f"{path}: extends: expected a file name or a list of them, got "
                              f"{name!r}")
        base, source = _read_merged(extends_target(path, name, tree), (*chain, path), tree)
        base.pop("name", None)  # a scenario is named by its own file, never by its base
        merged = deep_merge(merged, base)
        sources.append(source)
    return deep_merge(merged, data), f"{path} (extends {', '.join(sources)})"


class _Generate(Config):
    generate: RoomConfig


def generated(data: dict[str, Any], source: str) -> dict[str, Any]:
    """A scenario mapping with its ``generate:`` section (if any) replaced by the generated
    room (:func:`sim.scenario.generator.generate_room` of the mapping's ``seed``, for its
    ``agv``'s radius), deep-merged over the mapping."""
    if "generate" not in data:
        return data
    data = dict(data)
    config = parse_config(_Generate, {"generate": data.pop("generate")}, source=source).generate
    try:
        agv = AgvSpec.model_validate(data.get("agv") or {})
    except pydantic.ValidationError:
        agv = AgvSpec()  # the scenario's own validation names the field
    seed = data.get("seed", 0)
    seed = seed if isinstance(seed, int) and seed >= 0 else 0
    room = generate_room(config, seed, robot_radius(agv), source=source)
    return deep_merge(data, room)


def load_scenario_file(path: str | os.PathLike[str], *, seed: int | None = None,
                       name: str | None = None) -> ScenarioSpec:
    """Load and validate one scenario file (its ``extends`` chain and ``generate:`` section
    included); seed, name: replace the file's (a family's member)."""
    data, source = _read_merged(Path(path))
    if seed is not None:
        data["seed"] = int(seed)
        source = f"{name or source} ({source}, seed {seed})"
    if name is not None:
        data["name"] = name
    data.setdefault("name", Path(path).stem)
    return parse_config(ScenarioSpec, generated(data, source), source=source)


def load_scenario(path_or_id: str | os.PathLike[str]) -> ScenarioSpec:
    """A scenario by registry id (``box-2m-v0``), family member id (``gen-room-v0:17``) or
    path to a YAML file."""
    member = family_member(os.fspath(path_or_id))
    if member is not None:
        family, index = member
        return load_scenario_file(resolve(family), seed=index, name=os.fspath(path_or_id))
    return load_scenario_file(resolve(path_or_id))


def list_scenarios(tag: str | None = None) -> list[ScenarioEntry]:
    """Registered scenarios (all, or those with ``tag``), sorted by id."""
    return entries(tag)
