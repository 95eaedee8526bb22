"""pydantic ValidationError -> ConfigIssue(file, line, column, path, expected, found, suggestion)."""

from __future__ import annotations

import difflib
import re
import functools

from pydantic import BaseModel, ValidationError

from rocketsim_cli.config.loader import RawDocument, format_path
from rocketsim_cli.errors import ConfigError, ConfigIssue

_TYPE_WORDS = {
    "float_parsing": "a number", "float_type": "a number", "int_parsing": "an integer", "int_type": "an integer",
    "int_from_float": "an integer", "bool_parsing": "true or false", "bool_type": "true or false",
    "string_type": "a text", "list_type": "a list", "dict_type": "a mapping", "model_type": "a mapping",
    "model_attributes_type": "a mapping", "tuple_type": "a list", "date_parsing": "a date (YYYY-MM-DD)",
    "date_from_datetime_parsing": "a date (YYYY-MM-DD)", "date_type": "a date (YYYY-MM-DD)",
}


def _found(value) -> str:
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, list):
        return "a list"
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


_MISSING = object()


def _raw_value(data, key):
    node = data
    for part in key:
        try:
            node = node[part]
        except (KeyError, IndexError, TypeError):
            return _MISSING
    return node


def _clean_loc(loc: tuple, data) -> tuple:
    """Drop pydantic's union-member tags from a location, following the real data."""
    out = []
    node = data
    for part in loc:
        if isinstance(node, dict) and isinstance(part, str):
            if part in node:
                out.append(part)
                node = node[part]
            # a tag such as 'abl' or 'Parachute' or 'function-after[...]': skip it
            continue
        if isinstance(node, list) and isinstance(part, int):
            out.append(part)
            node = node[part] if part < len(node) else None
            continue
        if isinstance(part, (str, int)) and not isinstance(node, (dict, list)):
            # location below a scalar (e.g. a missing key under a value given as text)
            if isinstance(part, str) and not part.startswith(("function", "json-or")) and part[:1].islower():
                out.append(part)
            continue
    return tuple(out)


@functools.lru_cache(maxsize=1)
def _angle_fields() -> frozenset:
    """Names of the config's angle fields (converted to radians on reading), to state their limits in degrees."""
    import typing

    from rocketsim_cli.config.models import Config

    names, seen = set(), set()

    def is_angle(tp) -> bool:
        meta = getattr(tp, "__metadata__", ())
        if any(str(getattr(m, "json_schema", {}).get("description", "")).startswith("angle") for m in meta):
            return True
        return any(is_angle(a) for a in typing.get_args(tp))

    def walk(tp):
        for a in typing.get_args(tp):
            walk(a)
        if isinstance(tp, type) and issubclass(tp, BaseModel) and tp not in seen:
            seen.add(tp)
            for name, f in tp.model_fields.items():
                if is_angle(f.annotation) or any(str(getattr(m, "json_schema", {}).get("description", ""))
                                                 .startswith("angle") for m in f.metadata):
                    names.add(name)
                walk(f.annotation)

    walk(Config)
    return frozenset(names)


@functools.lru_cache(maxsize=4)
def _schema(model: type[BaseModel]) -> dict:
    return model.model_json_schema()


def _resolve(schema: dict, node: dict) -> dict:
    if "$ref" in node:
        name = node["$ref"].split("/")[-1]
        return schema["$defs"][name]
    return node


def _candidates(schema: dict, node: dict, data) -> list[dict]:
    node = _resolve(schema, node)
    for key in ("anyOf", "oneOf", "allOf"):
        if key in node:
            out = []
            for sub in node[key]:
                out.extend(_candidates(schema, sub, data))
            return out
    return [node]


def allowed_keys(model: type[BaseModel], key: tuple, data) -> list[str]:
    """Keys the schema allows at the mapping ``key`` (the best-matching union member)."""
    schema = _schema(model)
    nodes = [schema]
    value = data
    for part in key:
        nxt = []
        for n in nodes:
            for c in _candidates(schema, n, value):
                if isinstance(part, int) and "items" in c:
                    nxt.append(c["items"])
                elif isinstance(part, str) and part in c.get("properties", {}):
                    nxt.append(c["properties"][part])
                elif isinstance(part, str) and isinstance(c.get("additionalProperties"), dict):
                    nxt.append(c["additionalProperties"])
        nodes = nxt
        try:
            value = value[part]
        except (KeyError, IndexError, TypeError):
            value = None
    best: list[str] = []
    best_score = -1
    for n in nodes:
        for c in _candidates(schema, n, value):
            props = list(c.get("properties", {}))
            if not props:
                continue
            score = len(set(props) & set(value)) if isinstance(value, dict) else 0
            if isinstance(value, dict):
                for disc in ("model", "type"):
                    const = c.get("properties", {}).get(disc, {}).get("const")
                    if disc in value and const is not None:
                        score += 1000 if const == value[disc] else -1000
            if score > best_score:
                best, best_score = props, score
    return best


def issues_from_validation(exc: ValidationError, doc: RawDocument, model: type[BaseModel]) -> list[ConfigIssue]:
    issues: list[ConfigIssue] = []
    seen = set()
    errors = exc.errors(include_url=False)
    keys = [_clean_loc(tuple(e["loc"]), doc.data) for e in errors]
    for err, key in zip(errors, keys):
        etype = err["type"]
        raw_here = _raw_value(doc.data, key)
        if etype in _TYPE_WORDS and isinstance(raw_here, dict) and sum(k[:len(key)] == key for k in keys) > 1:
            continue  # a union member of another type (e.g. a motor given as a mapping, not a name)
        msg = err.get("msg", "")
        suggestion = None
        if etype == "extra_forbidden":
            allowed = allowed_keys(model, key[:-1], doc.data)
            expected = "one of the keys " + ", ".join(allowed) if allowed else "no such key"
            found = f"unknown key {key[-1]!r}" if key else "an unknown key"
            close = difflib.get_close_matches(str(key[-1]), allowed, n=1, cutoff=0.6) if key else []
            if close and close[0] == key[-1]:
                close = []
            if close:
                suggestion = f"did you mean {close[0]!r}?"
            elif key:
                home = _section_of(model, str(key[-1]))
                if home and home != ".".join(str(k) for k in key):
                    suggestion = f"it belongs at {home}"
            expected = "a known key" if not close and allowed else expected
            if close:
                expected = "a known key"
        elif etype == "missing":
            field = err["loc"][-1] if err["loc"] and isinstance(err["loc"][-1], str) else None
            if field is not None and (not key or key[-1] != field):
                expected, found = f"the required field {field!r}", "none"
            else:
                expected, found = "this required field", "nothing"
        elif etype == "literal_error" or etype == "union_tag_invalid":
            expected = "one of " + msg.split("Input should be ")[-1].replace("Input tag", "")
            found = _found(err.get("input"))
            given = err.get("input")
            if isinstance(given, str):
                options = re.findall(r"'([^']*)'", expected)
                norm = given.lower().replace(" ", "_").replace("-", "_")
                same = [o for o in options if o.lower() == norm] or difflib.get_close_matches(norm, options, 1, 0.75)
                if same and same[0] != given:
                    suggestion = f"did you mean {same[0]!r}?"
            if etype == "union_tag_invalid":
                expected = "one of " + (msg.split("expected tags: ")[-1] if "expected tags" in msg else msg)
                node = _raw_value(doc.data, key)
                disc = next((d for d in ("type", "model") if isinstance(node, dict) and d in node), None)
                if disc is not None:  # point at the key that names the kind, with what it says
                    key, found = key + (disc,), _found(node[disc])
        elif etype == "union_tag_not_found":
            expected = "a 'model:' key naming the kind"
            found = "none"
        elif etype in ("too_short", "too_long"):
            ctx = err.get("ctx", {})
            bound = ctx.get("min_length") if etype == "too_short" else ctx.get("max_length")
            word = "at least" if etype == "too_short" else "at most"
            expected = f"{word} {bound} entr{'y' if bound == 1 else 'ies'}"
            n = ctx.get("actual_length")
            found = f"{n} entr{'y' if n == 1 else 'ies'}" if n is not None else _found(err.get("input"))
        elif etype in ("greater_than", "greater_than_equal", "less_than", "less_than_equal"):
            expected = "a value " + msg.replace("Input should be ", "")
            found = _found(err.get("input"))
            bound = next(iter(err.get("ctx", {}).values()), None)
            if key and key[-1] in _angle_fields() and isinstance(bound, (int, float)):
                # angles are radians inside; the file gives degrees
                import math

                words = msg.replace("Input should be ", "").rsplit(" ", 1)[0]
                expected = f"an angle {words} {math.degrees(bound):.4g} deg"
        elif etype == "value_error":
            text = msg.removeprefix("Value error, ")
            expected = text.removeprefix("expected ")
            found = _found(err.get("input")) if not isinstance(err.get("input"), dict) else ""
        elif etype in _TYPE_WORDS:
            expected = _TYPE_WORDS[etype]
            found = _found(err.get("input"))
        else:
            expected = msg.replace("Input should be ", "")
            found = _found(err.get("input"))
        raw = _raw_value(doc.data, key)
        if raw is not _MISSING and not isinstance(raw, (dict, list)) and etype != "extra_forbidden":
            found = _found(raw)
        ident = (key, expected)
        if ident in seen:
            continue
        seen.add(ident)
        file, line, col = doc.locate(key)
        issues.append(ConfigIssue(file, line, col, format_path(key), expected, found, suggestion))
    return _one_line_per_typo(issues)


def _one_line_per_typo(issues: list[ConfigIssue]) -> list[ConfigIssue]:
    """A misspelt required key is one problem: keep "unknown key 'root_chrod' (did you mean 'root_chord'?)" and
    drop the "required field 'root_chord'" it causes at the same place."""
    meant = {(i.path.rsplit(".", 1)[0] if "." in i.path else "", i.suggestion.split("'")[1])
             for i in issues if i.suggestion and i.suggestion.startswith("did you mean '")}
    return [i for i in issues if not (i.expected.startswith("the required field '")
                                      and (i.path, i.expected.split("'")[1]) in meant)]


MAX_MAGNITUDE = 1e15  # no quantity of a rocket flight comes near it; beyond it arithmetic overflows
MIN_MAGNITUDE = 1e-30  # nor this small (other than 0); below it squares and products underflow to 0


def _number_issues(doc: RawDocument, node=_MISSING, key=()) -> list[ConfigIssue]:
    """Numbers that no field can take: NaN, infinities, magnitudes that overflow the physics."""
    node = doc.data if node is _MISSING else node
    out = []
    if isinstance(node, dict):
        for k, v in node.items():
            out += _number_issues(doc, v, key + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            out += _number_issues(doc, v, key + (i,))
    elif isinstance(node, (int, float)) and not isinstance(node, bool) and not (
            abs(node) <= MAX_MAGNITUDE and (node == 0 or abs(node) >= MIN_MAGNITUDE)):
        file, line, col = doc.locate(key)
        out.append(ConfigIssue(file, line, col, format_path(key), f"a finite number of magnitude between "
                                                                  f"{MIN_MAGNITUDE:g} and {MAX_MAGNITUDE:g}, or 0",
                               repr(node)))
    return out


def validate(doc: RawDocument, model: type[BaseModel] | None = None):
    """Validate a raw document against ``model`` (default: Config); raise ConfigError with every issue."""
    from rocketsim_cli.config.models import Config

    model = model or Config
    bad = _number_issues(doc)
    if bad:
        raise ConfigError(bad)
    try:
        return model.model_validate(doc.data)
    except ValidationError as exc:
        raise ConfigError(issues_from_validation(exc, doc, model)) from None


def load_config(path, overrides: list[str] | None = None):
    """Read, merge, override and validate a config file."""
    from rocketsim_cli.config.loader import apply_overrides, load_document

    doc = load_document(path)
    if overrides:
        doc = apply_overrides(doc, overrides)
    return validate(doc), doc


def _section_of(model, name: str) -> str | None:
    """Where a top-level section's own field of this name lives (`rocket.fin_lift` for 'fin_lift'), if one does:
    the hint for a key written in the wrong section."""
    import typing

    from pydantic import BaseModel

    if name in model.model_fields:
        return None  # a top-level key of its own (name, extends ...): no single home to point at
    homes = set()
    for section, info in model.model_fields.items():
        for sub in (info.annotation, *typing.get_args(info.annotation)):
            if isinstance(sub, type) and issubclass(sub, BaseModel) and name in sub.model_fields:
                homes.add(f"{section}.{name}")
    return homes.pop() if len(homes) == 1 else None  # a name two sections share says nothing
