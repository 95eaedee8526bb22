"""Conditions on the flight state, as a file writes them: ``"vertical_speed < 5 m/s and altitude > 1000 m"``.

A small language, parsed here (no Python ``eval``): comparisons of a named flight quantity with a number and
its unit (``<``, ``<=``, ``>``, ``>=``; the quantity on either side), joined by ``and``, ``or``, ``not`` and
parentheses. The result is a tree of tuples with the numbers in SI units:

    ("cmp", quantity, ">" or "<", value)   the quantity above or below the value
    ("and", a, b) | ("or", a, b) | ("not", a)
"""

from __future__ import annotations

import re

from rocketsim_cli.units import UnitError, to_si

# name -> (dimension for its unit, what it is); aliases below
QUANTITIES = {
    "time": ("time", "time since ignition [s], as in the outputs"),
    "altitude": ("length", "height above the ground [m]"),
    "vertical_speed": ("speed", "vertical velocity, up positive [m/s]"),
    "speed": ("speed", "speed relative to the ground [m/s]"),
    "air_speed": ("speed", "speed relative to the air [m/s]"),
    "mach": ("dimensionless", "Mach number"),
    "dynamic_pressure": ("pressure", "dynamic pressure [Pa]"),
    "east": ("length", "distance east of the launch site [m]"),
    "north": ("length", "distance north of the launch site [m]"),
}
ALIASES = {"t": "time", "vz": "vertical_speed", "q": "dynamic_pressure", "z": "altitude", "h": "altitude"}
MAX_TEXT = 500

_TOKEN = re.compile(r"\s*(\(|\)|<=|>=|<|>|\band\b|\bor\b|\bnot\b|[^()<>]+?(?=\s*(?:\(|\)|<|>|\band\b|\bor\b|\bnot\b|$)))",
                    re.IGNORECASE)
_NUMBER = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?")


def quantity_names() -> str:
    return ", ".join(QUANTITIES) + " (or " + ", ".join(f"{a} for {q}" for a, q in ALIASES.items()) + ")"


def _did_you_mean(word: str) -> str:
    import difflib

    w = word.strip().lower()
    close = [q for q in QUANTITIES if len(w) >= 2 and q.startswith(w)] or \
        difflib.get_close_matches(w, list(QUANTITIES) + list(ALIASES), n=1, cutoff=0.6)
    return f" (did you mean {ALIASES.get(close[0], close[0])!r}?)" if close else ""


def _tokens(text: str) -> list[str]:
    out, pos = [], 0
    text = text.strip()
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if not m or not m.group(1).strip():
            raise ValueError(f"expected a condition such as 'vertical_speed < 5 m/s and altitude > 1000 m', could "
                             f"not read {text[pos:]!r}")
        out.append(m.group(1).strip())
        pos = m.end()
    return out


def _name(word: str) -> str | None:
    w = word.strip().lower()
    w = ALIASES.get(w, w)
    return w if w in QUANTITIES else None


def _value(text: str, quantity: str) -> float:
    dim = QUANTITIES[quantity][0]
    text = text.strip()
    if not _NUMBER.match(text):
        raise ValueError(f"expected a number with its unit after {quantity!r}, found {text!r}")
    if dim == "dimensionless":
        try:
            return float(text)
        except ValueError:
            raise ValueError(f"expected a plain number for {quantity}, found {text!r}") from None
    try:
        return to_si(text, dim)
    except UnitError as exc:
        raise ValueError(f"expected {exc} for {quantity}, found {text!r}") from None


class _Parser:
    def __init__(self, tokens: list[str]):
        self.t, self.i = tokens, 0

    def peek(self) -> str | None:
        return self.t[self.i].lower() if self.i < len(self.t) else None

    def take(self) -> str:
        tok = self.t[self.i]
        self.i += 1
        return tok

    def expr(self):
        node = self.term()
        while self.peek() == "or":
            self.take()
            node = ("or", node, self.term())
        return node

    def term(self):
        node = self.factor()
        while self.peek() == "and":
            self.take()
            node = ("and", node, self.factor())
        return node

    def factor(self):
        tok = self.peek()
        if tok is None:
            raise ValueError("expected a comparison at the end of the condition")
        if tok == "not":
            self.take()
            return ("not", self.factor())
        if tok == "(":
            self.take()
            node = self.expr()
            if self.peek() != ")":
                raise ValueError("expected ')' to close a parenthesis")
            self.take()
            return node
        return self.comparison()

    def comparison(self):
        left = self.take()
        if self.peek() not in ("<", "<=", ">", ">="):
            raise ValueError(f"expected a comparison (<, <=, >, >=) after {left!r}, found "
                             f"{self.t[self.i] if self.i < len(self.t) else 'the end'!r}")
        op = self.take()[0]
        if self.i >= len(self.t) or self.peek() in ("and", "or", "not", "(", ")"):
            raise ValueError(f"expected a value after {left!r} {op}")
        right = self.take()
        q = _name(left)
        if q is not None:
            return ("cmp", q, op, _value(right, q))
        q = _name(right)
        if q is not None:  # "1000 m < altitude": the quantity above the value
            return ("cmp", q, ">" if op == "<" else "<", _value(left, q))
        raise ValueError(f"expected a flight quantity ({quantity_names()}) in {left!r} {op} {right!r}"
                         + _did_you_mean(left))


def parse_condition(text: str):
    """The condition's tree; ValueError with what was expected and found."""
    if not isinstance(text, str) or not text.strip():
        raise ValueError("expected a condition such as 'vertical_speed < 5 m/s and altitude > 1000 m'")
    if "==" in text or "!=" in text or re.search(r"(?<![<>!=])=(?!=)", text):
        raise ValueError(f"expected <, <=, > or >= (no equality: a flight state is never exactly equal to a value), "
                         f"found {text!r}")
    if len(text) > MAX_TEXT:
        raise ValueError(f"expected a condition of at most {MAX_TEXT} characters, found {len(text)}")
    p = _Parser(_tokens(text))
    node = p.expr()
    if p.i != len(p.t):
        raise ValueError(f"expected 'and', 'or' or the end of the condition, found {p.t[p.i]!r}")
    return node


def holds(node, values: dict) -> bool:
    """Whether the condition holds for the named quantities' values (strict comparisons)."""
    kind = node[0]
    if kind == "cmp":
        _, q, op, v = node
        return values[q] > v if op == ">" else values[q] < v
    if kind == "not":
        return not holds(node[1], values)
    a, b = holds(node[1], values), holds(node[2], values)
    return (a and b) if kind == "and" else (a or b)
