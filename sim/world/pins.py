"""Pinned scenario meaning: every released id records what it renders, so that a change of meaning
under the same id is noticed (and gets a new ``-vN`` instead).

``scenarios/pins.json`` holds, per released id, its fully merged spec (the validated
:class:`~sim.scenario.schema.ScenarioSpec` as JSON: ``extends`` chains, ``base.yaml``, schema
defaults and a family's generated seed-0 room included) and the texture generators' version
(:data:`sim.world.textures.TEXTURE_VERSION`); and once, the version with a digest of sample
textures of every kind, so that changed texture pixels under an unchanged version are caught
too. :func:`problems` lists every difference, field by field (the test suite fails on any): a
value that changed or a field that went. A field the schema gained since is not a change: it
did not exist when the id was released, and a new field must default to the old behaviour.
:func:`pin_new` (``stereonav scenarios --pin``) adds ids not pinned yet and refuses to touch a
file where a pinned id changed.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path
from typing import Any

import numpy as np

from scenarios import DIR as SCENARIOS_DIR
from sim.scenario.loading import load_scenario
from sim.scenario.registry import entries
from sim.scenario.schema import TextureSpec
from sim.world.textures import TEXTURE_VERSION, make_texture
from stereo.atomic import write_text_atomic
from stereo.errors import ConfigError, InputFileError

PINS_FILE = SCENARIOS_DIR / "pins.json"
PINS_FORMAT = 1
_SAMPLE_KINDS = ("noise", "bricks", "checker")


#: Fields that say how a scenario is scored or described, not what it is: free to change.
NOT_CONTENT = {"thresholds", "description"}


def merged_spec(scenario_id: str) -> dict:
    """The fully merged spec of a registered id, as JSON data, without :data:`NOT_CONTENT`."""
    return load_scenario(scenario_id).model_dump(mode="json", exclude=NOT_CONTENT)


def _leaves(doc: Any, prefix: str = "") -> dict[str, Any]:
    """{dotted path: value} of every leaf (lists by index; an empty container is a leaf)."""
    if isinstance(doc, dict) and doc:
        items = doc.items()
    elif isinstance(doc, list) and doc:
        items = enumerate(doc)
    else:
        return {prefix: doc}
    return {k: v for key, value in items
            for k, v in _leaves(value, f"{prefix}.{key}" if prefix else str(key)).items()}


def spec_changes(pinned: dict, now: dict) -> list[str]:
    """How ``now`` differs from the ``pinned`` spec: changed values and fields gone (fields
    the schema gained since are not changes)."""
    old, new = (_leaves({k: v for k, v in doc.items() if k not in NOT_CONTENT})
                for doc in (pinned, now))
    out = [f"{path} {old[path]!r} -> {new[path]!r}" for path in old
           if path in new and new[path] != old[path]]
    out += [f"{path} {old[path]!r} gone" for path in old if path not in new
            and not any(p.startswith(path + ".") for p in new)]
    return out


def texture_digest() -> str:
    """SHA-256 (hex) of a 64-texel sample of every texture kind, seed 0."""
    h = hashlib.sha256()
    for kind in _SAMPLE_KINDS:
        img = make_texture(TextureSpec(kind=kind), (0.6, 0.5, 0.4), 64,
                           np.random.default_rng(0))
        h.update(kind.encode() + np.ascontiguousarray(img).tobytes())
    return h.hexdigest()


def pin(scenario_id: str) -> dict[str, Any]:
    """What a released id records now."""
    return {"spec": merged_spec(scenario_id), "textures": TEXTURE_VERSION}


def load_pins(path: str | os.PathLike[str] = PINS_FILE) -> dict:
    """The pins file (an empty one when it does not exist)."""
    p = Path(path)
    if not p.exists():
        return {"format": PINS_FORMAT, "textures": {}, "scenarios": {}}
    try:
        doc = json.loads(p.read_text(encoding="utf-8"))
        if doc["format"] != PINS_FORMAT or not isinstance(doc["scenarios"], dict):
            raise ValueError(f"format {doc['format']!r}, expected {PINS_FORMAT}")
        return doc
    except (OSError, ValueError, KeyError, TypeError) as exc:
        raise InputFileError(f"{p}: not a stereonav pins file ({type(exc).__name__}: {exc})"
                             ) from None


def problems(doc: dict) -> list[str]:
    """One line per pinned id whose meaning changed (or that is no longer registered), and for
    texture pixels that changed under an unchanged TEXTURE_VERSION."""
    out = []
    textures = doc.get("textures", {})
    if textures.get("version") == TEXTURE_VERSION and textures.get("digest") != texture_digest():
        out.append(f"the texture generators' pixels changed but TEXTURE_VERSION is still "
                   f"{TEXTURE_VERSION}: bump it in sim/world/textures.py")
    registered = {e.id for e in entries()}
    for sid, old in sorted(doc["scenarios"].items()):
        if sid not in registered:
            out.append(f"{sid}: released but no longer registered")
            continue
        now = pin(sid)
        spec = old.get("spec")
        changed = (spec_changes(spec, now["spec"]) if isinstance(spec, dict)
                   else [f"spec {spec!r} is not a pinned spec"])
        if old.get("textures") != now["textures"]:
            changed.append(f"textures {old.get('textures')} -> {now['textures']}")
        if changed:
            out.append(f"{sid}: its content changed under a released id ({'; '.join(changed)})"
                       f": give the change a new id (-vN) and keep the old one as it was")
    return out


def unpinned(doc: dict) -> list[str]:
    """Registered ids the pins file does not record yet."""
    return sorted(e.id for e in entries() if e.id not in doc["scenarios"])


def pin_new(path: str | os.PathLike[str] = PINS_FILE) -> list[str]:
    """Record pins for the registered ids not pinned yet; returns them. Refuses (ConfigError,
    naming every changed id; the file untouched) when a pinned id's content changed."""
    doc = load_pins(path)
    found = problems(doc)
    if found:
        raise ConfigError(f"{path}: refusing to pin while released ids changed: "
                          + " | ".join(found))
    new = unpinned(doc)
    doc["textures"] = {"version": TEXTURE_VERSION, "digest": texture_digest()}
    doc["scenarios"] = {**doc["scenarios"], **{sid: pin(sid) for sid in new}}
    doc["scenarios"] = dict(sorted(doc["scenarios"].items()))
    write_text_atomic(Path(path), json.dumps(doc, indent=1) + "\n")
    return new
