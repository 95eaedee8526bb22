"""Read YAML (safe) or TOML into a plain dict plus a source map of every value's file, line and column.

``extends: base.yaml`` inherits and overrides a base file (relative to the including file, cycles
rejected); file references (keys named ``file`` or ``cira86_dir``, entries of ``motors``) are made
absolute relative to the file they appear in; ``--set path=value`` overrides are merged before
validation.
"""

from __future__ import annotations

import copy
import functools
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from rocketsim_cli.errors import ConfigError, ConfigIssue

PathKey = tuple  # ("rocket", "stages", 1, "fins", "span")
FILE_KEYS = {"file", "cira86_dir"}


@dataclass
class RawDocument:
    data: dict
    source: dict = field(default_factory=dict)  # PathKey -> (file, line, column)
    path: Path | None = None

    def locate(self, key: PathKey) -> tuple[str, int | None, int | None]:
        """File, line and column of the nearest recorded ancestor of ``key``."""
        key = tuple(key)
        while key:
            if key in self.source:
                return self.source[key]
            key = key[:-1]
        return self.source.get((), (str(self.path) if self.path else "<config>", None, None))


def format_path(key: PathKey) -> str:
    out = ""
    for part in key:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += ("." if out else "") + str(part)
    return out


MAX_FILE_BYTES = 2_000_000  # a config, with tables inline, is far smaller
MAX_VALUES = 200_000  # values in one document after aliases are expanded (an alias bomb grows past it)
MAX_DEPTH = 40  # nesting of mappings and lists
MERGE_TAG = "tag:yaml.org,2002:merge"


def _compose_yaml(text: str, filename: str) -> tuple[object, dict]:
    """YAML (safe) -> plain data and where each value was written. YAML's anchors, aliases and merge keys
    (``<<: *base``) work; tags do not (a config holds plain values); the size, nesting and expanded size of a
    document are bounded, so that a hostile file gives one message, not a hang or an exhausted memory."""
    def issue(mark, key, expected, found):
        return ConfigError([ConfigIssue(filename, mark.line + 1 if mark else None,
                                        mark.column + 1 if mark else None, format_path(key), expected, found)])

    if len(text) > MAX_FILE_BYTES:
        raise issue(None, (), f"a config file of at most {MAX_FILE_BYTES // 1000} kB", f"{len(text) // 1000} kB")
    try:
        node = yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.MarkedYAMLError as exc:
        raise issue(exc.problem_mark, (), "valid YAML", str(exc.problem or exc)) from None
    except yaml.YAMLError as exc:
        raise issue(None, (), "valid YAML", str(exc)) from None
    except RecursionError:
        raise issue(None, (), f"nesting at most {MAX_DEPTH} levels deep", "deeper nesting") from None
    source: dict = {}
    if node is None:
        return {}, source
    constructor = yaml.SafeLoader("")
    count = [0]

    def scalar(n, key):
        if not n.tag.startswith("tag:yaml.org,2002:"):  # a local tag (!foo) means nothing to a config
            raise issue(n.start_mark, key, "a plain value (no YAML tags)", f"the tag {n.tag}")
        try:
            return constructor.construct_object(n, deep=True)
        except (yaml.constructor.ConstructorError, ValueError, TypeError, IndexError) as exc:
            problem = getattr(exc, "problem", None) or str(exc)
            raise issue(n.start_mark, key, "a plain value (no YAML tags)", problem) from None

    def pairs(n, key, depth):
        """The (key node, value node) pairs of a mapping, merge keys expanded (explicit keys win)."""
        own, merged = [], []
        for k_node, v_node in n.value:
            if k_node.tag == MERGE_TAG:
                sources = v_node.value if isinstance(v_node, yaml.SequenceNode) else [v_node]
                for s in sources:
                    if not isinstance(s, yaml.MappingNode):
                        raise issue(v_node.start_mark, key, "a mapping (or list of mappings) to merge",
                                    "something else")
                    merged.extend(pairs(s, key, depth + 1))
            else:
                own.append((k_node, v_node))
        names = {k.value for k, _ in own if isinstance(k, yaml.ScalarNode)}
        return own + [(k, v) for k, v in merged if not (isinstance(k, yaml.ScalarNode) and k.value in names)]

    def build(n, key, depth):
        count[0] += 1
        if count[0] > MAX_VALUES:
            raise issue(n.start_mark, key, f"at most {MAX_VALUES} values (aliases expanded)", "more")
        if depth > MAX_DEPTH:
            raise issue(n.start_mark, key, f"nesting at most {MAX_DEPTH} levels deep", "deeper nesting "
                                                                                       "(or an alias to itself)")
        source[key] = (filename, n.start_mark.line + 1, n.start_mark.column + 1)
        if isinstance(n, yaml.MappingNode):
            out = {}
            seen = set()
            for k_node, v_node in pairs(n, key, depth):
                if not isinstance(k_node, yaml.ScalarNode):
                    raise issue(k_node.start_mark, key, "a text key", "a mapping or list as a key")
                k = scalar(k_node, key)
                if not isinstance(k, (str, int)) or isinstance(k, bool):
                    raise issue(k_node.start_mark, key, "a text key", repr(k))
                k = str(k)
                if k in seen:
                    raise issue(k_node.start_mark, key + (k,), "each key once", "a duplicate key")
                seen.add(k)
                source[key + (k,)] = (filename, k_node.start_mark.line + 1, k_node.start_mark.column + 1)
                out[k] = build(v_node, key + (k,), depth + 1)
            return out
        if isinstance(n, yaml.SequenceNode):
            return [build(v, key + (i,), depth + 1) for i, v in enumerate(n.value)]
        return scalar(n, key)

    return build(node, (), 0), source


def _parse_file(path: Path) -> tuple[dict, dict]:
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ConfigError([ConfigIssue(str(path), None, None, "", "an existing file", "no such file")]) from None
    except IsADirectoryError:
        raise ConfigError([ConfigIssue(str(path), None, None, "", "a config file (`rocketsim check` takes a folder)",
                                       "a folder")]) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError([ConfigIssue(str(path), None, None, "", "a readable UTF-8 text file", str(exc))]) from None
    if path.suffix.lower() == ".toml":
        if len(text) > MAX_FILE_BYTES:
            raise ConfigError([ConfigIssue(str(path), None, None, "", f"a config file of at most "
                                           f"{MAX_FILE_BYTES // 1000} kB", f"{len(text) // 1000} kB")])
        try:
            data = tomllib.loads(text)
        except RecursionError:
            raise ConfigError([ConfigIssue(str(path), None, None, "", f"nesting at most {MAX_DEPTH} levels deep",
                                           "deeper nesting")]) from None
        except tomllib.TOMLDecodeError as exc:
            m = re.search(r"line (\d+), column (\d+)", str(exc))
            raise ConfigError([ConfigIssue(str(path), int(m[1]) if m else None, int(m[2]) if m else None, "",
                                           "valid TOML", str(exc))]) from None
        source = {(): (str(path), None, None)}
        return data, source
    data, source = _compose_yaml(text, str(path))
    if not isinstance(data, dict):
        raise ConfigError([ConfigIssue(str(path), 1, 1, "", "a mapping of sections (rocket:, site:, ...)",
                                       type(data).__name__)])
    source.setdefault((), (str(path), 1, 1))
    return data, source


def _absolute(base: Path, name: str) -> str:
    """``name`` relative to ``base``; a name the file system cannot resolve stays as written (reading the
    file later names the problem)."""
    if Path(name).is_absolute():
        return name
    try:
        return str((base / name).resolve())
    except (OSError, RuntimeError):
        return str(base / name)


def _absolutize(data, base: Path, key=()):
    """Make file references absolute relative to the folder of the file they appear in."""
    if isinstance(data, dict):
        for k, v in data.items():
            if k in FILE_KEYS and isinstance(v, str):
                data[k] = _absolute(base, v)
            elif k == "controller" and isinstance(v, str) and ".py:" in v:  # a controller in a file beside it
                path, _, name = v.rpartition(":")
                data[k] = f"{_absolute(base, path)}:{name}"
            elif k == "motors" and key == () and isinstance(v, list):
                data[k] = [_absolute(base, p) if isinstance(p, str) else p for p in v]
            else:
                _absolutize(v, base, key + (k,))
    elif isinstance(data, list):
        for item in data:
            _absolutize(item, base, key)


DISCRIMINATORS = ("model", "type")


def _same_kind(a: dict, b: dict) -> bool:
    """A child mapping that names another kind (wind model: none over model: abl) replaces, not merges."""
    return all(k not in b or k not in a or a[k] == b[k] for k in DISCRIMINATORS)


def deep_merge(base: dict, override: dict) -> dict:
    out = copy.deepcopy(base)
    for k, v in override.items():
        if isinstance(v, dict) and isinstance(out.get(k), dict) and _same_kind(out[k], v):
            out[k] = deep_merge(out[k], v)
        else:
            out[k] = copy.deepcopy(v)
    return out


def load_document(path: str | Path, _chain: tuple = ()) -> RawDocument:
    path = Path(path).resolve()
    if path in _chain:
        cycle = " -> ".join(str(p) for p in _chain + (path,))
        raise ConfigError([ConfigIssue(str(_chain[-1]), None, None, "extends", "no cycle of extends", cycle)])
    data, source = _parse_file(path)
    _absolutize(data, path.parent)
    parent = data.pop("extends", None)
    if parent is None:
        return RawDocument(data, source, path)
    if not isinstance(parent, str):
        f, line, col = source.get(("extends",), (str(path), None, None))
        raise ConfigError([ConfigIssue(f, line, col, "extends", "a file name", repr(parent))])
    base_path = (path.parent / parent)
    try:
        found = base_path.is_file()
    except OSError:  # a name the file system cannot hold (too long)
        found = False
    if not found:
        f, line, col = source.get(("extends",), (str(path), None, None))
        raise ConfigError([ConfigIssue(f, line, col, "extends", "an existing file", str(base_path))])
    base = load_document(base_path, _chain + (path,))
    base.data.pop("expect", None)  # expectations belong to the file that states them, not to its children
    merged_source = dict(base.source)
    merged_source.update({k: v for k, v in source.items() if k != ()})
    merged_source[()] = source[()]
    return RawDocument(deep_merge(base.data, data), merged_source, path)


_SET_RE = re.compile(r"^([A-Za-z_][\w]*(?:\[\d+\])?(?:\.[A-Za-z_][\w]*(?:\[\d+\])?)*)=(.*)$", re.S)


SECTIONS = ("name", "description", "rocket", "body", "site", "start", "environment", "simulation", "dispersion", "optimize",
            "motors", "expect")
SECTION_KEYS = {"rocket": ("stages", "recovery", "boosters", "drag", "allow_unstable"),
                "site": ("rail", "latitude", "longitude", "altitude"),
                "environment": ("atmosphere", "wind", "gusts", "date", "month"),
                "simulation": ("max_time", "output_rate", "attitude", "rtol", "atol", "step", "max_step")}


@functools.lru_cache(maxsize=4096)  # a dispersion parses the same few paths for every sample
def parse_set_path(text: str) -> PathKey:
    key: list = []
    for part in text.split("."):
        m = re.fullmatch(r"([A-Za-z_]\w*)((?:\[\d+\])*)", part)
        if not m:
            raise ValueError(part)
        key.append(m[1])
        key.extend(int(i) for i in re.findall(r"\[(\d+)\]", m[2]))
    return tuple(key)


# fields that say the same thing two ways: setting one by an override replaces the other where the file has it
# (a dispersion of `roughness` over a config that names its `surface`, `--set ...to_direction=` on a file with
# `from_direction`)
ALTERNATIVES = ({"roughness", "surface"}, {"from_direction", "to_direction"}, {"sweep_angle", "sweep_length"},
                {"radius", "polygon", "polygon_latlon"}, {"finish", "roughness"}, {"intensity", "wind_at_6m"},
                {"length", "rail_length"}, {"points", "file"}, {"cd", "file"}, {"mass", "mass_flow", "file"},
                {"schedule", "target_apogee", "controller"}, {"position", "nozzle_position"})
# a field that stands for several: a fin set's outline for its trapezoid's fields
REPLACES = {"outline": {"root_chord", "tip_chord", "span", "sweep_length", "sweep_angle"},
            **{k: {"outline"} for k in ("root_chord", "tip_chord", "span", "sweep_length", "sweep_angle")}}


class PathError(KeyError):
    """An override's path leads through something that is not there (a missing list entry, a plain value)."""

    def __str__(self):
        return self.args[0]


def set_path(data: dict, key: PathKey, value) -> None:
    node = data
    for i, part in enumerate(key[:-1]):
        nxt = key[i + 1]
        if isinstance(part, int):
            if not isinstance(node, list) or part >= len(node):
                raise PathError(f"no entry {format_path(key[: i + 1])}")
            node = node[part]
            continue
        if not isinstance(node, dict):
            raise PathError(f"{format_path(key[:i])} is a value, not a mapping")
        if part not in node or node[part] is None:
            node[part] = [] if isinstance(nxt, int) else {}
        node = node[part]
    last = key[-1]
    if isinstance(last, int):
        if not isinstance(node, list) or last >= len(node):
            raise PathError(f"no entry {format_path(key)}")
    elif not isinstance(node, dict):
        hint = f": write it as {{name: {node}}}" if key[-2:-1] == ("motor",) and isinstance(node, str) else ""
        raise PathError(f"{format_path(key[:-1])} is a value ({node!r}), not a mapping{hint}")
    elif value is not None:
        for group in ALTERNATIVES:
            if last in group:
                for other in group - {last}:
                    node.pop(other, None)
        for other in REPLACES.get(last, ()):
            node.pop(other, None)
    node[last] = value


def parse_scalar(text: str):
    """A --set value: a plain number directly (dispersion applies thousands), else YAML, else the text itself
    (``name=[test] flight`` is a name, not broken YAML)."""
    try:
        return float(text) if any(c in text for c in ".eE") else int(text)
    except ValueError:
        pass
    if not text.strip():
        return ""
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError:
        return text


def apply_overrides(doc: RawDocument, overrides, origin: str = "--set") -> RawDocument:
    """Apply overrides before validation: ``path=value`` strings (values parsed as YAML scalars, as on the
    command line) or a mapping ``{path: value}`` (values taken as given, as from Python). Problems, and every
    problem of an overridden field later, name ``origin`` (the command line or the API), not the file."""
    items = list(overrides.items()) if isinstance(overrides, dict) else list(overrides)
    data = copy.deepcopy(doc.data)
    issues = []
    keys = []
    for item in items:
        if isinstance(item, str):
            m = _SET_RE.match(item.strip())
            if not m:
                head = item.split("=", 1)[0]
                if "=" in item:  # a value was given: the path is what is wrong
                    hint = " (list entries in brackets: stages[0], not stages.0)" if re.search(r"\.\d", head) \
                        else " (list indices are numbers from 0: stages[0])" if "[" in head else ""
                    issues.append(ConfigIssue(origin, None, None, head, "a config path such as "
                                              "rocket.stages[0].body.length", head + hint))
                else:
                    issues.append(ConfigIssue(origin, None, None, item, "path=value, e.g. site.rail.length=2m", item))
                continue
            path_text, value_text, parse = m[1], m[2], True
        else:
            path_text, value_text, parse = str(item[0]), item[1], False
        try:
            key = parse_set_path(path_text)
        except ValueError:
            hint = " (list entries in brackets: stages[0], not stages.0)" if re.search(r"\.\d", path_text) else ""
            issues.append(ConfigIssue(origin, None, None, path_text,
                                      "a config path such as rocket.stages[0].body.length", path_text + hint))
            continue
        if key and key[0] not in SECTIONS:
            home = next((s for s, keys in SECTION_KEYS.items() if key[0] in keys), None)
            issues.append(ConfigIssue(origin, None, None, path_text, "a path from a section of the config ("
                                      + ", ".join(SECTIONS) + ")", path_text,
                                      f"did you mean '{home}.{path_text}'?" if home else None))
            continue
        try:
            value = parse_scalar(value_text) if parse else value_text
            set_path(data, key, value)
        except yaml.YAMLError:
            issues.append(ConfigIssue(origin, None, None, path_text, "a value (a number, a text, a quantity with "
                                      "units, or YAML like [1, 2] or {a: 1})", repr(value_text)))
            continue
        except PathError as exc:
            issues.append(ConfigIssue(origin, None, None, path_text, "a path into the config's mappings and "
                                                                     "existing list entries", str(exc)))
            continue
        keys.append(key)
    if issues:
        raise ConfigError(issues)
    source = {k: v for k, v in doc.source.items() if not any(k[:len(key)] == key for key in keys)}
    for key in keys:
        source[key] = (origin, None, None)
    return RawDocument(data, source, doc.path)
