"""Pinned scenario meaning: every released id records what it renders, so that a change of meaning
under the same id is noticed (and gets a new ``-vN`` instead).

``scenarios/pins.json`` holds, per released id, the SHA-256 of its fully merged spec (the
validated :class:`~sim.scenario.schema.ScenarioSpec` as JSON with sorted keys: ``extends``
chains, ``base.yaml``, schema defaults and a family's generated seed-0 room included) and the
texture generators' version (:data:`sim.world.textures.TEXTURE_VERSION`); and once, the version
with a digest of sample textures of every kind, so that changed texture pixels under an unchanged
version are caught too. :func:`problems` lists every difference (the test suite fails on any);
:func:`pin_new` (``stereonav scenarios --pin``) adds ids not pinned yet and refuses to touch a
file where a pinned id changed.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path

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


def spec_hash(scenario_id: str) -> str:
    """SHA-256 (hex) of the fully merged spec of a registered id."""
    doc = load_scenario(scenario_id).model_dump(mode="json")
    return hashlib.sha256(json.dumps(doc, sort_keys=True).encode()).hexdigest()


def texture_digest() -> str:
    """SHA-256 (hex) of a 64-texel sample of every texture kind, seed 0."""
    h = hashlib.sha256()
    for kind in _SAMPLE_KINDS:
        img = make_texture(TextureSpec(kind=kind), (0.6, 0.5, 0.4), 64,
                           np.random.default_rng(0))
        h.update(kind.encode() + np.ascontiguousarray(img).tobytes())
    return h.hexdigest()


def pin(scenario_id: str) -> dict[str, str | int]:
    """What a released id records now."""
    return {"spec": spec_hash(scenario_id), "textures": TEXTURE_VERSION}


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
        changed = [f"{k} {old.get(k)} -> {now[k]}" for k in now if old.get(k) != now[k]]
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
