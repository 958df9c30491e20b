"""YAML configuration loading with strict validation.

Configuration types are frozen pydantic models deriving from :class:`Config`: unknown keys are
errors (a typo is never silently ignored) and every problem is reported at once, each with the
file, the field path and the offending value::

    class MatcherConfig(Config):
        num_disparities: int = 128

    cfg = load_config(MatcherConfig, "stereo.yaml")

Every YAML file a user writes is read by :func:`read_yaml`, which refuses (ConfigError naming
the file) a file over :data:`MAX_YAML_BYTES`, a document whose aliases expand to more than
:data:`MAX_YAML_NODES` nodes (the "billion laughs") or refer to themselves, and one nested deeper
than :data:`MAX_YAML_DEPTH` levels: no configuration comes near these bounds.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any, TypeVar

import pydantic
import yaml

from stereo.errors import ConfigError, InputFileError

#: Bounds on a YAML file users write: its size (bytes), the nodes of its document once every
#: alias is expanded (scalars, sequences and mappings; keys count) and its nesting depth.
MAX_YAML_BYTES = 1 << 20
MAX_YAML_NODES = 100_000
MAX_YAML_DEPTH = 64


class Config(pydantic.BaseModel):
    """Base of every configuration model: frozen, unknown keys forbidden, no NaN or infinite
    numbers (``.inf`` and ``.nan`` in YAML are errors naming the field, never values that
    reach numpy)."""

    model_config = pydantic.ConfigDict(frozen=True, extra="forbid", validate_default=True,
                                       allow_inf_nan=False)


ConfigT = TypeVar("ConfigT", bound=pydantic.BaseModel)


def read_text(path: str | os.PathLike[str], what: str = "file",
              max_bytes: int | None = None) -> str:
    """A user's UTF-8 text file (newlines as ``\\n``); a missing or unreadable one raises
    InputFileError naming it, one longer than ``max_bytes`` ConfigError (read no further)."""
    p = Path(path)
    try:
        with open(p, "rb") as f:
            data = f.read() if max_bytes is None else f.read(max_bytes + 1)
    except FileNotFoundError:
        raise InputFileError(f"{p}: {what} not found") from None
    except (IsADirectoryError, PermissionError) as exc:
        raise InputFileError(f"{p}: cannot read {what} ({exc.__class__.__name__})") from None
    except (OSError, ValueError) as exc:  # a name too long, a link loop, a NUL in the name...
        why = getattr(exc, "strerror", None) or exc
        raise InputFileError(f"{p}: cannot read {what} ({why})") from None
    if max_bytes is not None and len(data) > max_bytes:
        raise ConfigError(f"{p}: {what} too large (more than {max_bytes} bytes)")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise InputFileError(f"{p}: cannot read {what} ({exc.__class__.__name__})") from None
    return text.replace("\r\n", "\n").replace("\r", "\n")


class _Excessive(yaml.YAMLError):
    """A document beyond the bounds of :func:`read_yaml`, or a value PyYAML cannot build
    (message: what and where)."""


def _where(node: yaml.Node) -> str:
    mark = node.start_mark
    return f"line {mark.line + 1}" if mark is not None else "the document"


def _check_expansion(root: yaml.Node) -> None:
    """Refuse a node graph (aliases are shared nodes) whose expanded tree is too large or
    cyclic: sizes are counted once per node, iteratively, so the check itself is cheap."""
    sizes: dict[int, int] = {}
    open_nodes: set[int] = set()  # the current node's ancestors
    stack: list[tuple[yaml.Node, bool]] = [(root, False)]

    def children(node: yaml.Node) -> list[yaml.Node]:
        if isinstance(node, yaml.SequenceNode):
            return list(node.value)
        if isinstance(node, yaml.MappingNode):
            return [n for pair in node.value for n in pair]
        return []

    while stack:
        node, done = stack.pop()
        key = id(node)
        if done:
            open_nodes.discard(key)
            size = 1 + sum(sizes[id(c)] for c in children(node))
            sizes[key] = size
            if size > MAX_YAML_NODES and len(sizes) > MAX_YAML_NODES:
                raise _Excessive(f"more than {MAX_YAML_NODES} nodes (refused: too large for a "
                                 "configuration)")
            if size > MAX_YAML_NODES:
                raise _Excessive(f"aliases expand the node at {_where(node)} to more than "
                                 f"{MAX_YAML_NODES} nodes (refused: alias expansion is bounded)")
            continue
        if key in sizes:
            continue
        open_nodes.add(key)
        stack.append((node, True))
        for child in children(node):
            if id(child) in open_nodes:
                raise _Excessive(f"recursive alias at {_where(child)} (a node containing "
                                 "itself)")
            if id(child) not in sizes:
                stack.append((child, False))


class _BoundedLoader(yaml.SafeLoader):
    """PyYAML's safe loader within :data:`MAX_YAML_DEPTH` and :data:`MAX_YAML_NODES`."""

    _depth = 0
    _nodes = 0

    def compose_node(self, parent, index):
        self._depth += 1
        self._nodes += 1  # nodes as written (an alias counts one): stop early on a huge file
        try:
            if self._depth > MAX_YAML_DEPTH:
                mark = self.peek_event().start_mark
                raise _Excessive(f"nested deeper than {MAX_YAML_DEPTH} levels at line "
                                 f"{mark.line + 1}")
            if self._nodes > MAX_YAML_NODES:
                raise _Excessive(f"more than {MAX_YAML_NODES} nodes (refused: too large for a "
                                 "configuration)")
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1

    def get_single_data(self):
        node = self.get_single_node()
        if node is None:
            return None
        _check_expansion(node)
        return self.construct_document(node)

    def construct_object(self, node, deep=False):
        try:
            return super().construct_object(node, deep=deep)
        except yaml.YAMLError:
            raise
        except Exception as exc:  # PyYAML fails on a bad value in many ways
            # a value PyYAML cannot build: 2020-13-45 (a date), !!float abc, !!bool x,
            # !!timestamp x (an AttributeError inside PyYAML)
            value = node.value if isinstance(node, yaml.ScalarNode) else node.id
            shown = repr(value) if len(repr(value)) <= 40 else repr(value)[:37] + "..."
            raise _Excessive(f"{_where(node)}: invalid YAML value {shown} for "
                             f"{node.tag.rsplit(':', 1)[-1]} ({exc})") from None


def read_yaml(path: str | os.PathLike[str]) -> Any:
    """Parse a YAML file; missing files, syntax errors and documents beyond the bounds (see the
    module docstring) raise errors naming the file."""
    p = Path(path)
    text = read_text(p, max_bytes=MAX_YAML_BYTES)
    try:
        return yaml.load(text, Loader=_BoundedLoader)  # a SafeLoader subclass
    except _Excessive as exc:
        raise ConfigError(f"{p}: {exc}") from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f":{mark.line + 1}:{mark.column + 1}" if mark else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise ConfigError(f"{p}{where}: invalid YAML: {problem}") from None
    except RecursionError:
        raise ConfigError(f"{p}: invalid YAML: nested too deeply") from None


def _loc_part(part: Any) -> str:
    """A field path component as written, or its repr when it would not read as one (a key
    with spaces, newlines or control characters, an empty key)."""
    text = str(part)
    if isinstance(part, int) or (text and text.isprintable() and text.strip() == text
                                 and " " not in text):
        return text
    return repr(text)


def format_validation_error(exc: pydantic.ValidationError, source: str) -> str:
    """One line per problem: ``source: field.path: message (got value)``, joined by '; '."""
    problems = []
    for err in exc.errors(include_url=False):
        loc = ".".join(_loc_part(part) for part in err["loc"]) or "<root>"
        msg = " ".join(str(err["msg"]).split())  # one line, whatever a validator said
        if err["type"] == "extra_forbidden":
            msg = "unknown field (check the spelling)"
        value = err.get("input")
        if isinstance(value, pydantic.BaseModel):  # a default: show its fields, not its repr
            value = value.model_dump(mode="json")
        shown = "" if err["type"] == "missing" else f" (got {value!r})"
        if len(shown) > 80:
            shown = shown[:77] + "...)"
        problems.append(f"{loc}: {msg}{shown}")
    return f"{source}: " + "; ".join(problems)


def parse_config(model: type[ConfigT], data: Any, source: str = "<config>") -> ConfigT:
    """Validate ``data`` (a mapping) as ``model``; problems raise :class:`ConfigError`."""
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise ConfigError(f"{source}: expected a mapping of fields, got {type(data).__name__}")
    try:
        return model.model_validate(data)
    except pydantic.ValidationError as exc:
        raise ConfigError(format_validation_error(exc, source)) from None


def load_config(model: type[ConfigT], path: str | os.PathLike[str]) -> ConfigT:
    """Read a YAML file and validate it as ``model``."""
    return parse_config(model, read_yaml(path), source=str(path))


def dump_config(cfg: pydantic.BaseModel) -> str:
    """YAML text of a configuration (fields in declaration order), loadable by load_config."""
    return yaml.safe_dump(cfg.model_dump(mode="json"), sort_keys=False)
