"""Catalogues of underactuated hands, and their audit against the count rule (eq. 54).

Section IV.B of Krut et al. (2010) turns the necessary condition of eq. 51,
:math:`n_k \\geq g + 1`, into a design rule for underactuated hands:

.. math:: n_u + n_c \\geq n_p + d + 1 \\qquad (54)

with :math:`n_u` unidirectional mechanisms, :math:`n_c` contacts, :math:`n_p` hand dof
and :math:`d` object dof.  With one contact per phalanx plus the palm
(:math:`n_c = n_p + 1`) it reads :math:`n_u \\geq d`.  The rule is *necessary*: a hand
that meets it may still fail to form-close a given object, a hand that fails it can
never produce a 1st-order form-closed grasp.

A catalogue is a TOML or JSON file of frozen :class:`Hand` records, each with its
source, plus optional :class:`Claim` records quoting what a paper says about the
catalogue (schema: ``catalogue/README.md``).  :func:`audit_catalogue` applies eq. 54 to
every hand and checks every claim; :func:`render` writes the result as a terminal table,
Markdown, CSV, LaTeX or JSON.  Only integers enter; what a source does not say is
``None`` ("unknown") and the audit says what it cannot decide and why.

>>> cat = loads_catalogue('''
... [catalogue]
... title = "Example"
... source = "made up for this example"
... [[hand]]
... name = "Gripper 3.c"
... dof = 2
... actuators_closure = 1
... actuators_configuration = 0
... between_fingers = "differential geared"
... between_phalanges = "∅"
... mechanisms = [{ count = 2, type = "worm drive" }]
... source = "Krut et al. 2010, Fig. 3.c"
... ''', format="toml")
>>> audit = audit_catalogue(cat, ds=(1,))
>>> check = audit.hands[0].assumed[0]
>>> check.status, check.margin
('meets', 1)
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import re
import sys
import tomllib
from dataclasses import dataclass
from decimal import Decimal
from pathlib import Path
from typing import Any

from symclosure.errors import InputError

__all__ = [
    "CATALOGUE_DIR",
    "CLAIM_CHECKS",
    "Catalogue",
    "CatalogueAudit",
    "Claim",
    "ClaimCheck",
    "FORMATS",
    "Hand",
    "HandAudit",
    "MECHANISM_TYPES",
    "Mechanism",
    "RuleCheck",
    "UNDERACTUATION_CLASSES",
    "audit_catalogue",
    "audit_command",
    "load_catalogue",
    "loads_catalogue",
    "render",
]

#: The repository's ``catalogue/`` directory (Table I is ``krut2010_table1.toml``).
CATALOGUE_DIR = Path(__file__).resolve().parents[2] / "catalogue"

#: Unidirectional mechanisms of section III.B.2, each with its family:
#: anti-return (Fig. 5) or non-backdrivable (Fig. 6).  Both give a row of K (eq. 26).
MECHANISM_TYPES = {
    "anti-return valve": "anti-return",  # "a non-return valve when fluid energy is used"
    "bracing": "anti-return",  # sliding/bracing, as in the Lopez hand [20]
    "freewheel": "anti-return",
    "ratchet": "anti-return",  # "pawl and ratchet"
    "sliding gear": "anti-return",
    "wrap spring": "anti-return",
    "lead screw": "non-backdrivable",  # "lead screw and nut"
    "rack and worm drive": "non-backdrivable",
    "triangular wedge": "non-backdrivable",
    "worm drive": "non-backdrivable",  # "wheel and worm drive"
}

#: The classes of section II.A.2, named by the first word of an underactuation column;
#: "∅" is the table's "no underactuation".
UNDERACTUATION_CLASSES = ("differential", "compliant", "self-locking")
_NONE = "∅"
_UNKNOWN = "unknown"

#: Report formats of :func:`render`.
FORMATS = ("table", "markdown", "csv", "latex", "json")

# ---------------------------------------------------------------------------------------
# Records


@dataclass(frozen=True)
class Mechanism:
    """``count`` unidirectional mechanisms of one ``type`` (``None``: unknown)."""

    count: int | None
    type: str | None

    @property
    def family(self) -> str | None:
        """``"anti-return"`` or ``"non-backdrivable"`` (section III.B.2)."""
        return None if self.type is None else MECHANISM_TYPES[self.type]

    def describe(self) -> str:
        """Short text, e.g. ``'worm drive (6)'``."""
        kind = _UNKNOWN + " type" if self.type is None else self.type
        return f"{kind} ({_UNKNOWN if self.count is None else self.count})"


@dataclass(frozen=True)
class Hand:
    """One hand of a catalogue; ``None`` in a count means the source does not give it.

    ``dof`` is :math:`n_p`; :attr:`n_u` sums the ``mechanisms`` (an empty tuple is the
    table's ∅, ``None`` is unknown).  ``phalanges`` and ``palm_contacts`` give the real
    :math:`n_c` of eq. 54 when a catalogue has them.
    """

    name: str
    dof: int | None
    actuators_closure: int | None
    actuators_configuration: int | None
    between_fingers: str | None
    between_phalanges: str | None
    mechanisms: tuple[Mechanism, ...] | None
    source: str
    mechanisms_as_printed: str | None = None
    reference: str | None = None
    reference_text: str | None = None
    actuators_total: int | None = None
    fingers: int | None = None
    phalanges: int | None = None
    palm_contacts: int | None = None
    year: int | None = None
    notes: str | None = None
    evidence: tuple[tuple[str, str], ...] = ()
    #: Which of fingers / phalanges / palm_contacts the file has (even as "unknown").
    given_fields: frozenset[str] = frozenset()

    @property
    def n_p(self) -> int | None:
        """Number of hand dof, :math:`n_p` (eq. 53)."""
        return self.dof

    @property
    def actuators(self) -> int | None:
        """All actuators: closure + configuration, or ``actuators_total`` if given."""
        if self.actuators_closure is not None and self.actuators_configuration is not None:
            return self.actuators_closure + self.actuators_configuration
        return self.actuators_total

    @property
    def n_u(self) -> int | None:
        """Number of unidirectional mechanisms, :math:`n_u` (eq. 52), or ``None``."""
        if self.mechanisms is None or any(m.count is None for m in self.mechanisms):
            return None
        return sum(m.count for m in self.mechanisms)

    @property
    def gives_contacts(self) -> bool:
        """Whether the catalogue gives fingers, phalanges or palm contacts at all."""
        return any(
            name in self.given_fields for name in ("fingers", "phalanges", "palm_contacts")
        )

    def classes(self) -> tuple[str, ...] | None:
        """Classes of section II.A.2 read from the two columns, in column order.

        ``()`` means no underactuation in either column, ``None`` unknown.
        """
        found: list[str] = []
        for text in (self.between_fingers, self.between_phalanges):
            if text is None:
                return None
            cls = _class_of(text)
            if cls is not None and cls not in found:
                found.append(cls)
        return tuple(found)

    def mechanism_families(self) -> frozenset[str] | None:
        """Families of the hand's mechanisms, or ``None`` if unknown."""
        if self.mechanisms is None or any(m.type is None for m in self.mechanisms):
            return None
        return frozenset(m.family for m in self.mechanisms)

    def describe_mechanisms(self) -> str:
        """``'worm drive (6)'``, ``'∅'`` or ``'unknown'``."""
        if self.mechanisms is None:
            return _UNKNOWN
        if not self.mechanisms:
            return _NONE
        return ", ".join(m.describe() for m in self.mechanisms)

    def describe_classes(self) -> str:
        """``'self-locking, differential'``, ``'none'``, ``'unknown'`` or, when one
        column is unknown, e.g. ``'differential (between phalanges unknown)'``."""
        cls = self.classes()
        if cls is not None:
            return ", ".join(cls) if cls else "none"
        columns = {"between fingers": self.between_fingers, "between phalanges": self.between_phalanges}
        known = [_class_of(t) or "none" for t in columns.values() if t is not None]
        if not known:
            return _UNKNOWN
        missing = next(name for name, t in columns.items() if t is None)
        return f"{known[0]} ({missing} unknown)"


@dataclass(frozen=True)
class Claim:
    """A sentence of a paper about its catalogue, and how to check it (``check``)."""

    id: str
    section: str
    quote: str
    check: str
    params: tuple[tuple[str, Any], ...] = ()
    note: str | None = None

    def param(self, key: str, default: Any = None) -> Any:
        """The claim's parameter ``key`` (see :data:`CLAIM_CHECKS`)."""
        return dict(self.params).get(key, default)


@dataclass(frozen=True)
class Catalogue:
    """A catalogue file: its metadata, hands and claims."""

    title: str
    source: str
    hands: tuple[Hand, ...]
    claims: tuple[Claim, ...] = ()
    table: str | None = None
    description: str | None = None
    path: str = "<string>"

    def hand(self, name: str) -> Hand:
        """The hand called ``name``."""
        for hand in self.hands:
            if hand.name == name:
                return hand
        raise KeyError(name)


# ---------------------------------------------------------------------------------------
# Loading and validation


def load_catalogue(path: str | Path) -> Catalogue:
    """Read and validate a catalogue file (``.toml`` or ``.json``).

    Raises :class:`~symclosure.errors.InputError` naming the file, the entry and
    the field for anything malformed.
    """
    path = Path(path)
    fmt = {".toml": "toml", ".json": "json"}.get(path.suffix.lower())
    if fmt is None:
        raise InputError(f"{path}: a catalogue must be a .toml or .json file")
    try:
        text = path.read_text(encoding="utf-8")
    except UnicodeDecodeError:
        raise InputError(f"{path}: not a UTF-8 text file; expected a TOML or JSON catalogue") from None
    except OSError as exc:
        raise InputError(f"{path}: cannot read the catalogue ({exc.strerror})") from exc
    return loads_catalogue(text, format=fmt, path=str(path))


def loads_catalogue(text: str, *, format: str, path: str = "<string>") -> Catalogue:
    """Validate a catalogue given as TOML or JSON text (``format``: ``"toml"``/``"json"``).

    >>> loads_catalogue('{"catalogue": {"title": "t", "source": "s"}, "hand": []}',
    ...                 format="json").hands
    ()
    """
    try:
        if format == "toml":
            data = tomllib.loads(text, parse_float=Decimal)
        elif format == "json":
            data = json.loads(text, parse_float=Decimal, parse_constant=_refuse_constant)
        else:
            raise InputError(f"{path}: unknown catalogue format {format!r}; use 'toml' or 'json'")
    except (tomllib.TOMLDecodeError, json.JSONDecodeError) as exc:
        raise InputError(f"{path}: not valid {format.upper()}: {exc}") from exc
    return _catalogue_from_data(data, path)


def _refuse_constant(name: str) -> None:
    raise InputError(f"{name} is not a count; use an integer or null for unknown")


_META_FIELDS = {"title": True, "source": True, "table": False, "description": False}
_COUNT_FIELDS = ("dof", "actuators_closure", "actuators_configuration")
_OPTIONAL_COUNTS = ("actuators_total", "fingers", "phalanges", "palm_contacts", "year")
_TEXT_FIELDS = ("mechanisms_as_printed", "reference", "reference_text", "notes")
_HAND_FIELDS = frozenset(
    ("name", "source", "between_fingers", "between_phalanges", "mechanisms", "evidence")
    + _COUNT_FIELDS
    + _OPTIONAL_COUNTS
    + _TEXT_FIELDS
)


class _Place:
    """Where a value sits in the file, for error messages."""

    def __init__(self, path: str, entry: str) -> None:
        self.path, self.entry = path, entry

    def error(self, field: str | None, expected: str, got: Any = ...) -> InputError:
        where = f"{self.path}: {self.entry}" + (f", field {field!r}" if field else "")
        tail = "" if got is ... else f", got {_show(got)}"
        return InputError(f"{where}: expected {expected}{tail}")


def _show(value: Any) -> str:
    if isinstance(value, Decimal):
        return f"the number {value}"
    return f"{type(value).__name__} {value!r}"


def _catalogue_from_data(data: Any, path: str) -> Catalogue:
    top = _Place(path, "top level")
    if not isinstance(data, dict):
        raise top.error(None, "a table with [catalogue], [[hand]] and [[claim]]", data)
    extra = set(data) - {"catalogue", "hand", "claim"}
    if extra:
        raise top.error(None, "only the keys 'catalogue', 'hand' and 'claim'", sorted(extra)[0])
    meta = data.get("catalogue")
    place = _Place(path, "[catalogue]")
    if not isinstance(meta, dict):
        raise place.error(None, "a [catalogue] table with 'title' and 'source'", meta)
    for key in set(meta) - set(_META_FIELDS):
        raise place.error(key, f"one of the fields {sorted(_META_FIELDS)}", key)
    values = {}
    for key, required in _META_FIELDS.items():
        if key in meta or required:
            values[key] = _text(meta, key, place)
    raw_hands = data.get("hand", [])
    if not isinstance(raw_hands, list):
        raise top.error("hand", "an array of [[hand]] tables", raw_hands)
    hands: list[Hand] = []
    seen: dict[str, int] = {}
    for i, raw in enumerate(raw_hands, start=1):
        hand = _hand_from_data(raw, _Place(path, f"hand #{i}"))
        key = hand.name.casefold()
        if key in seen:
            raise InputError(
                f"{path}: hand #{i} ({hand.name!r}), field 'name': duplicate name, "
                f"already used by hand #{seen[key]}"
            )
        seen[key] = i
        hands.append(hand)
    names = {h.name for h in hands}
    raw_claims = data.get("claim", [])
    if not isinstance(raw_claims, list):
        raise top.error("claim", "an array of [[claim]] tables", raw_claims)
    claims = []
    claim_ids: set[str] = set()
    for i, raw in enumerate(raw_claims, start=1):
        claim = _claim_from_data(raw, _Place(path, f"claim #{i}"), names)
        if claim.id in claim_ids:
            raise InputError(f"{path}: claim #{i} ({claim.id!r}), field 'id': duplicate id")
        claim_ids.add(claim.id)
        claims.append(claim)
    return Catalogue(hands=tuple(hands), claims=tuple(claims), path=path, **values)


def _text(table: dict, key: str, place: _Place, *, unknown: bool = False) -> str | None:
    if key not in table:
        raise place.error(key, "this field (it is required)")
    value = table[key]
    if unknown and (value is None or value == _UNKNOWN):
        return None
    if not isinstance(value, str) or not value.strip():
        raise place.error(key, "a non-empty string" + (' or "unknown"' if unknown else ""), value)
    return value


def _count(table: dict, key: str, place: _Place, *, minimum: int = 0) -> int | None:
    value = table[key]
    if value is None or value == _UNKNOWN:
        return None
    if isinstance(value, bool) or not isinstance(value, int):
        raise place.error(key, f'an integer >= {minimum} or "unknown"', value)
    if value < minimum:
        raise place.error(key, f'an integer >= {minimum} or "unknown"', value)
    return value


def _hand_from_data(raw: Any, place: _Place) -> Hand:
    if not isinstance(raw, dict):
        raise place.error(None, "a table", raw)
    if isinstance(raw.get("name"), str) and raw["name"].strip():
        place = _Place(place.path, f"{place.entry} ({raw['name']!r})")
    for key in raw:
        if key not in _HAND_FIELDS:
            raise place.error(key, f"a known field (one of {sorted(_HAND_FIELDS)})", key)
    name = _text(raw, "name", place)
    source = _text(raw, "source", place)
    fields: dict[str, Any] = {}
    for key in _COUNT_FIELDS:
        _text_or_count_required(raw, key, place)
        fields[key] = _count(raw, key, place)
    for key in _OPTIONAL_COUNTS:
        if key in raw:
            fields[key] = _count(raw, key, place)
    for key in ("between_fingers", "between_phalanges"):
        text = _text(raw, key, place, unknown=True)
        if text is not None:
            _class_of(text, place=place, field=key)
        fields[key] = text
    for key in _TEXT_FIELDS:
        if key in raw:
            fields[key] = _text(raw, key, place)
    fields["mechanisms"] = _mechanisms(raw, place)
    fields["evidence"] = _evidence(raw.get("evidence", {}), place)
    given = frozenset(k for k in ("fingers", "phalanges", "palm_contacts") if k in raw)
    parts = (fields["actuators_closure"], fields["actuators_configuration"])
    total = fields.get("actuators_total")
    if total is not None and None not in parts and sum(parts) != total:
        expected = f"actuators_closure + actuators_configuration = {sum(parts)}"
        raise place.error("actuators_total", expected, total)
    return Hand(name=name, source=source, given_fields=given, **fields)


def _text_or_count_required(raw: dict, key: str, place: _Place) -> None:
    if key not in raw:
        raise place.error(key, 'this field (it is required; write "unknown" if the source does not say)')


def _class_of(text: str, *, place: _Place | None = None, field: str = "") -> str | None:
    """Class of section II.A.2 named by an underactuation column (``None`` for ∅)."""
    if text.strip() == _NONE:
        return None
    first = re.match(r"[\w-]*", text.strip()).group().lower()
    if first in UNDERACTUATION_CLASSES:
        return first
    if place is None:
        raise ValueError(text)
    raise place.error(
        field,
        f'"{_NONE}", "unknown" or a text starting with one of {list(UNDERACTUATION_CLASSES)}',
        text,
    )


def _mechanisms(raw: dict, place: _Place) -> tuple[Mechanism, ...] | None:
    if "mechanisms" not in raw:
        raise place.error(
            "mechanisms", 'this field (it is required; [] for ∅, "unknown" if the source does not say)'
        )
    value = raw["mechanisms"]
    if value is None or value == _UNKNOWN:
        return None
    if not isinstance(value, list):
        raise place.error("mechanisms", 'an array of {count, type} tables, [] or "unknown"', value)
    result = []
    for j, item in enumerate(value, start=1):
        field = f"mechanisms[{j}]"
        if not isinstance(item, dict) or set(item) != {"count", "type"}:
            raise place.error(field, "a table with exactly the keys 'count' and 'type'", item)
        count = _count(item, "count", _Place(place.path, f"{place.entry}, {field}"), minimum=1)
        kind = item["type"]
        if kind is None or kind == _UNKNOWN:
            kind = None
        elif kind not in MECHANISM_TYPES:
            raise place.error(
                f"{field}.type",
                f'a known mechanism type (one of {sorted(MECHANISM_TYPES)}) or "unknown"',
                kind,
            )
        result.append(Mechanism(count=count, type=kind))
    return tuple(result)


def _evidence(value: Any, place: _Place) -> tuple[tuple[str, str], ...]:
    if not isinstance(value, dict):
        raise place.error("evidence", "a table of field = quote", value)
    for key, quote in value.items():
        if key not in _HAND_FIELDS or key == "evidence":
            raise place.error(f"evidence.{key}", "a quote for a known field of the hand", key)
        if not isinstance(quote, str) or not quote.strip():
            raise place.error(f"evidence.{key}", "a non-empty string", quote)
    return tuple(sorted(value.items()))


#: Claim checks and their parameters: name -> {parameter: (kind, required)}.
CLAIM_CHECKS: dict[str, dict[str, tuple[str, bool]]] = {
    "all_underactuated": {},
    "hand_count": {"stated_count": ("count", True)},
    "hand_references": {"stated_references": ("references", True)},
    "hands_meeting_rule": {
        "d": ("d", True),
        "stated_count": ("count", False),
        "stated_hands": ("hands", False),
        "names_as_written": ("texts", False),
    },
    "has_mechanisms": {"hands": ("hands", True)},
    "mechanism_per_dof": {"hand": ("hand", True), "stated_kind": ("family", False)},
    "mechanism_type": {
        "hand": ("hand", True),
        "stated_type": ("mechanism", True),
        "stated_count": ("count", False),
    },
    "others_fail_rule": {"d": ("d", True), "except_hands": ("hands", True)},
    "prefer_non_backdrivable": {},
    "self_locking_has_mechanisms": {},
    "table_reference": {"stated_table": ("text", True)},
    "types_often_differ": {},
    "underactuation_class": {
        "hand": ("hand", True),
        "column": ("column", True),
        "class": ("class", True),
    },
}


def _claim_from_data(raw: Any, place: _Place, names: set[str]) -> Claim:
    if not isinstance(raw, dict):
        raise place.error(None, "a table", raw)
    if isinstance(raw.get("id"), str):
        place = _Place(place.path, f"{place.entry} ({raw['id']!r})")
    base = {key: _text(raw, key, place) for key in ("id", "section", "quote", "check")}
    spec = CLAIM_CHECKS.get(base["check"])
    if spec is None:
        raise place.error("check", f"one of {sorted(CLAIM_CHECKS)}", base["check"])
    note = _text(raw, "note", place) if "note" in raw else None
    params = []
    for key in raw:
        if key not in base and key != "note" and key not in spec:
            known = sorted(spec) or "none"
            raise place.error(key, f"a parameter of check {base['check']!r} (one of {known})", key)
    for key, (kind, required) in spec.items():
        if key not in raw:
            if required:
                raise place.error(key, f"this parameter (check {base['check']!r} needs it)")
            continue
        params.append((key, _claim_param(raw[key], kind, key, place, names)))
    return Claim(params=tuple(params), note=note, **base)


def _claim_param(value: Any, kind: str, key: str, place: _Place, names: set[str]) -> Any:
    def hand_name(v: Any, field: str) -> str:
        if v not in names:
            raise place.error(field, "the name of a hand of this catalogue", v)
        return v

    if kind in ("count", "d"):
        low = 1 if kind == "d" else 0
        if isinstance(value, bool) or not isinstance(value, int) or value < low:
            raise place.error(key, f"an integer >= {low}", value)
        return value
    if kind == "text":
        if not isinstance(value, str) or not value.strip():
            raise place.error(key, "a non-empty string", value)
        return value
    if kind in ("hands", "texts"):
        if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
            raise place.error(key, "an array of strings", value)
        return tuple(hand_name(v, key) for v in value) if kind == "hands" else tuple(value)
    if kind == "hand":
        return hand_name(value, key)
    if kind == "references":
        if not isinstance(value, dict) or not all(isinstance(v, str) for v in value.values()):
            raise place.error(key, "a table of hand name = reference string", value)
        return tuple((hand_name(k, f"{key}.{k}"), v) for k, v in value.items())
    choices = {
        "mechanism": sorted(MECHANISM_TYPES),
        "family": sorted(set(MECHANISM_TYPES.values())),
        "column": ["between_fingers", "between_phalanges"],
        "class": list(UNDERACTUATION_CLASSES),
    }[kind]
    if value not in choices:
        raise place.error(key, f"one of {choices}", value)
    return value


# ---------------------------------------------------------------------------------------
# Audit

MEETS, FAILS, UNDECIDED = "meets", "fails", "cannot decide"
AGREES, DISAGREES = "agrees", "disagrees"


@dataclass(frozen=True)
class RuleCheck:
    """Eq. 54 for one hand and one ``d``: ``status`` is meets / fails / cannot decide.

    ``margin`` is :math:`n_u + n_c - (n_p + d + 1)`; ``reason`` says why.
    """

    d: int
    n_u: int | None
    n_c: int | None
    n_p: int | None
    margin: int | None
    status: str
    reason: str


def _rule_assumed(hand: Hand, d: int) -> RuleCheck:
    """Eq. 54 with the paper's n_c = n_p + 1: it reduces to n_u >= d (section IV.B)."""
    n_u, n_p = hand.n_u, hand.n_p
    n_c = None if n_p is None else n_p + 1
    if n_u is None:
        why = "the number of unidirectional mechanisms n_u is not known"
        reason = f"{why}; with n_c = n_p + 1 eq. 54 needs n_u >= {d}"
        return RuleCheck(d, None, n_c, n_p, None, UNDECIDED, reason)
    margin = n_u - d
    status = MEETS if margin >= 0 else FAILS
    sign = ">=" if margin >= 0 else "<"
    if n_p is None:
        reason = f"n_p unknown, but with n_c = n_p + 1 eq. 54 is n_u >= d: {n_u} {sign} {d}"
    else:
        reason = (f"n_u + n_c = {n_u} + {n_c} = {n_u + n_c} {sign} "
                  f"n_p + d + 1 = {n_p} + {d} + 1 = {n_p + d + 1}")
    return RuleCheck(d, n_u, n_c, n_p, margin, status, reason)


def _rule_given(hand: Hand, d: int) -> RuleCheck:
    """Eq. 54 with the catalogue's own n_c = phalanges + palm contacts."""
    n_c = None
    if hand.phalanges is not None and hand.palm_contacts is not None:
        n_c = hand.phalanges + hand.palm_contacts
    values = {"n_u": hand.n_u, "n_p": hand.n_p,
              "phalanges": hand.phalanges, "palm_contacts": hand.palm_contacts}
    missing = [k for k, v in values.items() if v is None]
    if missing:
        why = f"{', '.join(missing)} not known"
        return RuleCheck(d, hand.n_u, n_c, hand.n_p, None, UNDECIDED, why)
    lhs, rhs = hand.n_u + n_c, hand.n_p + d + 1
    sign = ">=" if lhs >= rhs else "<"
    reason = f"n_u + n_c = {hand.n_u} + {n_c} = {lhs} {sign} n_p + d + 1 = {hand.n_p} + {d} + 1 = {rhs}"
    return RuleCheck(d, hand.n_u, n_c, hand.n_p, lhs - rhs, MEETS if lhs >= rhs else FAILS, reason)


@dataclass(frozen=True)
class HandAudit:
    """Eq. 54 for one hand: with n_c = n_p + 1 (``assumed``), and with the catalogue's
    n_c (``given``, ``None`` when the catalogue gives no contact counts), one check per d."""

    hand: Hand
    assumed: tuple[RuleCheck, ...]
    given: tuple[RuleCheck, ...] | None


@dataclass(frozen=True)
class ClaimCheck:
    """A claim, its status against the catalogue (agrees / disagrees / cannot decide),
    and what the catalogue implies (``finding``)."""

    claim: Claim
    status: str
    finding: str


@dataclass(frozen=True)
class CatalogueAudit:
    """The audit of a whole catalogue for the object dimensions ``ds``."""

    catalogue: Catalogue
    ds: tuple[int, ...]
    hands: tuple[HandAudit, ...]
    claims: tuple[ClaimCheck, ...]

    def names_with(self, d: int, status: str, *, given: bool = False) -> tuple[str, ...]:
        """Names of the hands whose eq. 54 check for ``d`` has ``status``."""
        out = []
        for audit in self.hands:
            checks = audit.given if given else audit.assumed
            if checks is not None and checks[self.ds.index(d)].status == status:
                out.append(audit.hand.name)
        return tuple(out)

    def summary(self) -> list[str]:
        """One sentence per d (and per contact count given), in plain text."""
        total = len(self.hands)
        lines = []
        for d in self.ds:
            for given in (False, True):
                if given and not any(a.given for a in self.hands):
                    continue
                meets = self.names_with(d, MEETS, given=given)
                how = "with the catalogue's n_c" if given else "with n_c = n_p + 1"
                base = sum(1 for a in self.hands if not given or a.given is not None)
                line = f"d = {d}, {how}: {len(meets)} of {base} hands meet eq. 54"
                line += f" ({', '.join(meets)})" if meets else ""
                why: dict[str, list[str]] = {}
                for a in self.hands:
                    checks = a.given if given else a.assumed
                    if checks is not None and checks[self.ds.index(d)].status == UNDECIDED:
                        why.setdefault(checks[self.ds.index(d)].reason, []).append(a.hand.name)
                if why:
                    count = sum(len(v) for v in why.values())
                    line += f"; cannot decide for {count}: "
                    line += "; ".join(f"{', '.join(names)} ({reason})" for reason, names in why.items())
                lines.append(line + ".")
        if total and not any(a.given for a in self.hands):
            lines.append("The catalogue gives no phalanx or palm-contact counts, "
                         "so eq. 54 is applied with n_c = n_p + 1 only.")
        return lines

    def to_json(self) -> dict:
        """Plain-data form of the audit (integers, strings, ``None``)."""
        cat = self.catalogue

        def rule(c: RuleCheck) -> dict:
            return {"d": c.d, "n_u": c.n_u, "n_c": c.n_c, "n_p": c.n_p,
                    "margin": c.margin, "status": c.status, "reason": c.reason}

        hands = []
        for a in self.hands:
            h = a.hand
            hands.append({
                "name": h.name,
                "n_p": h.n_p,
                "n_u": h.n_u,
                "actuators_closure": h.actuators_closure,
                "actuators_configuration": h.actuators_configuration,
                "actuators_total": h.actuators,
                "between_fingers": h.between_fingers,
                "between_phalanges": h.between_phalanges,
                "classes": None if h.classes() is None else list(h.classes()),
                "mechanisms": None if h.mechanisms is None else [
                    {"count": m.count, "type": m.type, "family": m.family} for m in h.mechanisms
                ],
                "mechanisms_as_printed": h.mechanisms_as_printed,
                "fingers": h.fingers,
                "phalanges": h.phalanges,
                "palm_contacts": h.palm_contacts,
                "reference": h.reference,
                "source": h.source,
                "evidence": dict(h.evidence),
                "notes": h.notes,
                "rule_assumed_contacts": [rule(c) for c in a.assumed],
                "rule_given_contacts": None if a.given is None else [rule(c) for c in a.given],
            })
        claims = [
            {"id": c.claim.id, "section": c.claim.section, "quote": c.claim.quote, "check": c.claim.check,
             "status": c.status, "finding": c.finding, "note": c.claim.note}
            for c in self.claims
        ]
        return {
            "catalogue": {"title": cat.title, "source": cat.source, "table": cat.table, "path": cat.path},
            "rule": "n_u + n_c >= n_p + d + 1 (Krut et al. 2010, eq. 54)",
            "d": list(self.ds),
            "hands": hands,
            "summary": self.summary(),
            "claims": claims,
        }


def audit_catalogue(catalogue: Catalogue, ds: tuple[int, ...] = (6, 3)) -> CatalogueAudit:
    """Apply eq. 54 to every hand for each ``d`` in ``ds`` and check every claim.

    >>> audit = audit_catalogue(load_catalogue(CATALOGUE_DIR / "krut2010_table1.toml"))
    >>> audit.names_with(6, "meets")
    ('Barrett Hand', 'Southampton Hand Prosthesis', 'Lopez Hand')
    """
    ds = tuple(ds)
    if not ds or any(isinstance(d, bool) or not isinstance(d, int) or d < 1 for d in ds):
        raise InputError(f"object dimensions d must be integers >= 1, got {ds!r}")
    hands = tuple(
        HandAudit(
            hand=h,
            assumed=tuple(_rule_assumed(h, d) for d in ds),
            given=tuple(_rule_given(h, d) for d in ds) if h.gives_contacts else None,
        )
        for h in catalogue.hands
    )
    claims = tuple(_check_claim(c, catalogue) for c in catalogue.claims)
    return CatalogueAudit(catalogue=catalogue, ds=ds, hands=hands, claims=claims)


# ---------------------------------------------------------------------------------------
# Claim checks: each returns (status, finding).


def _names(names: Any) -> str:
    names = list(names)
    return ", ".join(names) if names else "none"


def _check_claim(claim: Claim, cat: Catalogue) -> ClaimCheck:
    status, finding = _CHECKERS[claim.check](claim, cat)
    return ClaimCheck(claim=claim, status=status, finding=finding)


def _hand_count(claim: Claim, cat: Catalogue) -> tuple[str, str]:
    n, stated = len(cat.hands), claim.param("stated_count")
    return (AGREES if n == stated else DISAGREES), f"the catalogue lists {n} hands; the text says {stated}"


def _table_reference(claim: Claim, cat: Catalogue) -> tuple[str, str]:
    stated = claim.param("stated_table")
    if cat.table is None:
        return UNDECIDED, "the catalogue does not say which table it is"
    if stated == cat.table:
        return AGREES, f"the hands are listed in {cat.table}"
    return DISAGREES, f"the text says {stated}, but the hands are listed in {cat.table}"


def _meeting(cat: Catalogue, d: int) -> tuple[list[str], list[str]]:
    meets, unknown = [], []
    for h in cat.hands:
        check = _rule_assumed(h, d)
        if check.status == MEETS:
            meets.append(h.name)
        elif check.status == UNDECIDED:
            unknown.append(h.name)
    return meets, unknown


def _hands_meeting_rule(claim: Claim, cat: Catalogue) -> tuple[str, str]:
    d = claim.param("d")
    meets, unknown = _meeting(cat, d)
    parts = [f"{len(meets)} hands have n_u >= {d} (eq. 54 with n_c = n_p + 1): {_names(meets)}"]
    if unknown:
        parts.append(f"n_u unknown for {_names(unknown)}")
    wrong = []
    stated_count = claim.param("stated_count")
    if stated_count is not None and stated_count != len(meets):
        wrong.append(f"the text says {stated_count}, the table implies {len(meets)}")
    stated = claim.param("stated_hands")
    if stated is not None:
        if set(stated) != set(meets):
            wrong.append(f"the text names {_names(stated)}")
        else:
            parts.append(f"the {len(stated)} hands the text names are exactly these")
        if stated_count is not None and len(stated) != stated_count:
            wrong.append(f"the text names {len(stated)} hands after announcing {stated_count}")
    if wrong:
        return DISAGREES, "; ".join(parts + wrong)
    return (UNDECIDED if unknown else AGREES), "; ".join(parts)


def _others_fail_rule(claim: Claim, cat: Catalogue) -> tuple[str, str]:
    d, excepted = claim.param("d"), set(claim.param("except_hands"))
    others = [h for h in cat.hands if h.name not in excepted]
    meets = [h.name for h in others if _rule_assumed(h, d).status == MEETS]
    unknown = [h.name for h in others if _rule_assumed(h, d).status == UNDECIDED]
    fails = len(others) - len(meets) - len(unknown)
    finding = f"{fails} of the {len(others)} other hands have n_u < {d}"
    if meets:
        return DISAGREES, finding + f"; these meet eq. 54: {_names(meets)}"
    if unknown:
        return UNDECIDED, finding + f"; n_u unknown for {_names(unknown)}"
    return AGREES, finding


def _mechanism_per_dof(claim: Claim, cat: Catalogue) -> tuple[str, str]:
    h = cat.hand(claim.param("hand"))
    kind = claim.param("stated_kind")
    if h.n_u is None or h.n_p is None:
        return UNDECIDED, f"{h.name}: n_u = {h.n_u}, n_p = {h.n_p} (unknown)"
    finding = f"{h.name}: n_u = {h.n_u} ({h.describe_mechanisms()}), n_p = {h.n_p}"
    wrong = h.n_u != h.n_p
    if kind is not None:
        families = h.mechanism_families()
        if families is None:
            return UNDECIDED, finding + "; mechanism type unknown"
        finding += f"; family: {_names(sorted(families))}"
        wrong = wrong or families != {kind}
    return (DISAGREES if wrong else AGREES), finding


def _mechanism_type(claim: Claim, cat: Catalogue) -> tuple[str, str]:
    h = cat.hand(claim.param("hand"))
    stated, count = claim.param("stated_type"), claim.param("stated_count")
    if h.mechanisms is None:
        return UNDECIDED, f"{h.name}: mechanisms unknown"
    printed = f" (printed: \"{h.mechanisms_as_printed}\")" if h.mechanisms_as_printed else ""
    finding = f"{h.name}: the table gives {h.describe_mechanisms()}{printed}"
    types = {m.type for m in h.mechanisms}
    wrong = []
    if types != {stated}:
        wrong.append(f"the text says {stated}")
    if count is not None and h.n_u != count:
        wrong.append(f"the text says {count} mechanisms, the table {h.n_u}")
    elif count is not None:
        finding += f"; the count {count} agrees"
    return (DISAGREES if wrong else AGREES), "; ".join([finding] + wrong)


def _has_mechanisms(claim: Claim, cat: Catalogue) -> tuple[str, str]:
    hands = [cat.hand(n) for n in claim.param("hands")]
    without = [h.name for h in hands if h.n_u == 0]
    unknown = [h.name for h in hands if h.n_u is None]
    listing = "; ".join(f"{h.name}: {h.describe_mechanisms()}" for h in hands)
    if without:
        return DISAGREES, f"Table entries: {listing}; no unidirectional mechanism (∅) for {_names(without)}"
    if unknown:
        return UNDECIDED, f"{listing}; unknown for {_names(unknown)}"
    return AGREES, f"every hand named has at least one: {listing}"


def _hand_references(claim: Claim, cat: Catalogue) -> tuple[str, str]:
    wrong, right = [], []
    for name, stated in claim.param("stated_references"):
        actual = cat.hand(name).reference
        if actual == stated:
            right.append(f"{name} {stated}")
        else:
            owners = [h.name for h in cat.hands if h.reference == stated]
            owner = f"; {stated} is the reference of {_names(owners)}" if owners else ""
            wrong.append(f"the text cites {name} as {stated}, the table gives {actual}{owner}")
    if wrong:
        return DISAGREES, "; ".join(wrong + ([f"agree: {_names(right)}"] if right else []))
    return AGREES, f"agree: {_names(right)}"


def _families(cat: Catalogue) -> tuple[list[str], list[str], list[str]]:
    nb, ar, unknown = [], [], []
    for h in cat.hands:
        fam = h.mechanism_families()
        if fam is None:
            unknown.append(h.name)
            continue
        if "non-backdrivable" in fam:
            nb.append(h.name)
        if "anti-return" in fam:
            ar.append(h.name)
    return nb, ar, unknown


def _prefer_non_backdrivable(claim: Claim, cat: Catalogue) -> tuple[str, str]:
    nb, ar, unknown = _families(cat)
    finding = (f"{len(nb)} hands use non-backdrivable mechanisms ({_names(nb)}); "
               f"{len(ar)} use anti-return mechanisms ({_names(ar)})")
    if unknown:
        return UNDECIDED, finding + f"; unknown for {_names(unknown)}"
    return (AGREES if len(nb) > len(ar) else DISAGREES), finding


def _underactuation_class(claim: Claim, cat: Catalogue) -> tuple[str, str]:
    h = cat.hand(claim.param("hand"))
    column, cls = claim.param("column"), claim.param("class")
    text = getattr(h, column)
    if text is None:
        return UNDECIDED, f"{h.name}: {column} unknown"
    actual = _class_of(text)
    finding = f"{h.name}, {column.replace('_', ' ')}: \"{text}\""
    return (AGREES if actual == cls else DISAGREES), finding


def _types_often_differ(claim: Claim, cat: Catalogue) -> tuple[str, str]:
    differ, same, unknown = [], [], []
    for h in cat.hands:
        if h.between_fingers is None or h.between_phalanges is None:
            unknown.append(h.name)
        elif _class_of(h.between_fingers) != _class_of(h.between_phalanges):
            differ.append(h.name)
        else:
            same.append(h.name)
    finding = (f"{len(differ)} of {len(cat.hands)} hands have different classes between "
               f"fingers and between phalanges; the same class: {_names(same)}")
    if unknown:
        return UNDECIDED, finding + f"; unknown for {_names(unknown)}"
    return (AGREES if 2 * len(differ) > len(cat.hands) else DISAGREES), finding


def _self_locking_has_mechanisms(claim: Claim, cat: Catalogue) -> tuple[str, str]:
    locking = [h for h in cat.hands if h.classes() is not None and "self-locking" in h.classes()]
    without = [h.name for h in locking if h.n_u == 0]
    unknown = [h.name for h in locking if h.n_u is None]
    described = (f"{h.name} ({h.describe_mechanisms()})" for h in locking)
    finding = "hands classed self-locking: " + _names(described)
    others = [h.name for h in cat.hands if h not in locking and h.classes() is not None and (h.n_u or 0) > 0]
    if others:
        finding += f"; with unidirectional mechanisms but no self-locking column: {_names(others)}"
    if without:
        return DISAGREES, finding + f"; no mechanism (∅) for {_names(without)}"
    if unknown:
        return UNDECIDED, finding + f"; unknown for {_names(unknown)}"
    return AGREES, finding


def _all_underactuated(claim: Claim, cat: Catalogue) -> tuple[str, str]:
    bad, unknown = [], []
    for h in cat.hands:
        if h.dof is None or h.actuators is None:
            unknown.append(h.name)
        elif h.actuators >= h.dof:
            bad.append(f"{h.name} ({h.actuators} actuators, {h.dof} dof)")
    known = len(cat.hands) - len(unknown)
    finding = f"{known - len(bad)} of {known} hands with known counts have fewer actuators than dof"
    if bad:
        return DISAGREES, finding + f"; not underactuated: {_names(bad)}"
    if unknown:
        return UNDECIDED, finding + f"; unknown for {_names(unknown)}"
    return AGREES, finding


_CHECKERS = {
    "all_underactuated": _all_underactuated,
    "hand_count": _hand_count,
    "hand_references": _hand_references,
    "hands_meeting_rule": _hands_meeting_rule,
    "has_mechanisms": _has_mechanisms,
    "mechanism_per_dof": _mechanism_per_dof,
    "mechanism_type": _mechanism_type,
    "others_fail_rule": _others_fail_rule,
    "prefer_non_backdrivable": _prefer_non_backdrivable,
    "self_locking_has_mechanisms": _self_locking_has_mechanisms,
    "table_reference": _table_reference,
    "types_often_differ": _types_often_differ,
    "underactuation_class": _underactuation_class,
}
assert set(_CHECKERS) == set(CLAIM_CHECKS)

# ---------------------------------------------------------------------------------------
# Reports


def _cell(check: RuleCheck) -> str:
    if check.margin is None:
        return UNDECIDED
    return f"{check.status} ({check.margin:+d})"


def _count_text(value: int | None) -> str:
    return _UNKNOWN if value is None else str(value)


def _rows(audit: CatalogueAudit) -> tuple[list[str], list[list[str]]]:
    """Header and rows shared by the table, Markdown and LaTeX reports."""
    given = any(a.given is not None for a in audit.hands)
    header = ["Hand", "n_p", "n_u", "Unidirectional mechanisms", "Class (II.A.2)"]
    header += [f"eq. 54, d = {d}, n_c = n_p + 1" for d in audit.ds]
    if given:
        header += ["n_c given"] + [f"eq. 54, d = {d}, n_c given" for d in audit.ds]
    rows = []
    for a in audit.hands:
        h = a.hand
        row = [h.name, _count_text(h.n_p), _count_text(h.n_u), h.describe_mechanisms(), h.describe_classes()]
        row += [_cell(c) for c in a.assumed]
        if given:
            if a.given is None:
                row += ["not given"] + ["" for _ in audit.ds]
            else:
                row += [_count_text(a.given[0].n_c)] + [_cell(c) for c in a.given]
        rows.append(row)
    return header, rows


def _render_table(audit: CatalogueAudit) -> str:
    from rich.console import Console
    from rich.table import Table

    header, rows = _rows(audit)
    caption = "eq. 54: n_u + n_c >= n_p + d + 1 (necessary for 1st-order form-closure)"
    table = Table(title=audit.catalogue.title, caption=caption)
    for i, name in enumerate(header):
        table.add_column(name, justify="right" if name in ("n_p", "n_u", "n_c given") else "left")
    style = {MEETS: "green", FAILS: "red", UNDECIDED: "yellow"}
    for row in rows:
        verdict = [c.split(" (")[0] for c in row]
        table.add_row(*[f"[{style[v]}]{c}[/]" if v in style else c for v, c in zip(verdict, row)])
    claims = Table(title="The paper's claims, checked against the catalogue", show_lines=True)
    for name in ("Claim", "Status", "Quote", "What the catalogue implies"):
        claims.add_column(name)
    cstyle = {AGREES: "green", DISAGREES: "red", UNDECIDED: "yellow"}
    for c in audit.claims:
        claims.add_row(f"{c.claim.id}\n(§{c.claim.section})", f"[{cstyle[c.status]}]{c.status}[/]",
                       f"\u201c{c.claim.quote}\u201d",
                       c.finding + (f"\nNote: {c.claim.note}" if c.claim.note else ""))
    buffer = io.StringIO()
    console = Console(file=buffer, width=160, force_terminal=False, color_system=None, highlight=False)
    console.print(table)
    for line in audit.summary():
        console.print(line)
    if audit.claims:
        console.print(claims)
    return buffer.getvalue()


def _md(text: str) -> str:
    return text.replace("|", "\\|")


def _render_markdown(audit: CatalogueAudit) -> str:
    cat = audit.catalogue
    header, rows = _rows(audit)
    out = [f"# Audit: {cat.title}", "", f"Source: {cat.source}", "",
           "Rule (Krut et al. 2010, eq. 54): n_u + n_c >= n_p + d + 1, necessary for a "
           "1st-order form-closed grasp; with n_c = n_p + 1 it reads n_u >= d. "
           "Cells give the verdict and the margin n_u + n_c - (n_p + d + 1).", ""]
    out.append("| " + " | ".join(_md(h) for h in header) + " |")
    out.append("|" + "|".join("---:" if h in ("n_p", "n_u", "n_c given") else "---" for h in header) + "|")
    out += ["| " + " | ".join(_md(c) for c in row) + " |" for row in rows]
    out += [""] + [f"- {line}" for line in audit.summary()]
    if audit.claims:
        out += ["", "## Claims of the text, checked against the catalogue", ""]
        for c in audit.claims:
            out.append(f"- **{c.claim.id}** (§{c.claim.section}): **{c.status}**.")
            out.append(f"  > \u201c{c.claim.quote}\u201d")
            out.append("")
            out.append(f"  {c.finding}." + (f" *Note:* {c.claim.note}" if c.claim.note else ""))
            out.append("")
    return "\n".join(out).rstrip() + "\n"


def _render_csv(audit: CatalogueAudit) -> str:
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    header = ["hand", "n_p", "n_u", "mechanisms", "class"]
    for d in audit.ds:
        header += [f"margin_d{d}", f"verdict_d{d}"]
    header += ["n_c_given"] + [x for d in audit.ds for x in (f"margin_given_d{d}", f"verdict_given_d{d}")]
    writer.writerow(header)
    for a in audit.hands:
        h = a.hand
        row = [h.name, _blank(h.n_p), _blank(h.n_u), h.describe_mechanisms(), h.describe_classes()]
        for c in a.assumed:
            row += [_blank(c.margin), c.status]
        if a.given is None:
            row += [""] + ["", "not given"] * len(audit.ds)
        else:
            row += [_blank(a.given[0].n_c)] + [x for c in a.given for x in (_blank(c.margin), c.status)]
        writer.writerow(row)
    return buffer.getvalue()


def _blank(value: int | None) -> str:
    return "" if value is None else str(value)


_LATEX_SPECIAL = {"\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#",
                  "_": r"\_", "{": r"\{", "}": r"\}", "~": r"\textasciitilde{}", "^": r"\textasciicircum{}",
                  "∅": r"$\emptyset$", "≥": r"$\geq$", "§": r"\S{}"}


def _tex(text: str) -> str:
    return "".join(_LATEX_SPECIAL.get(ch, ch) for ch in text)


def _render_latex(audit: CatalogueAudit) -> str:
    header, rows = _rows(audit)
    math = {"n_p": "$n_p$", "n_u": "$n_u$", "n_c given": "$n_c$ given"}
    head = []
    for h in header:
        if h in math:
            head.append(math[h])
        elif h == "Unidirectional mechanisms":
            head.append("Unidir.\\ mechanisms")
        elif h.startswith("eq. 54"):
            d = h.split("d = ")[1].split(",")[0]
            head.append(f"$d={d}$" + (", $n_c$ given" if h.endswith("given") else ""))
        else:
            head.append(_tex(h))
    # Text columns wrap so that the table fits a portrait page.
    width = {"Hand": "2.6cm", "Unidirectional mechanisms": "2cm", "Class (II.A.2)": "2.2cm"}
    align = "".join("r" if h in math else f"p{{{width.get(h, '1.1cm')}}}" for h in header)
    lines = [
        "% Generated by symclosure.catalogue; needs \\usepackage{booktabs}.",
        "\\begin{table}[htbp]",
        "\\centering",
        "\\scriptsize",
        "\\setlength{\\tabcolsep}{3pt}",
        f"\\caption{{{_tex(audit.catalogue.title)}: the count rule $n_u + n_c \\geq n_p + d + 1$ "
        "(eq.~54), with $n_c = n_p + 1$ unless stated; each cell gives the verdict and the "
        "margin $n_u + n_c - (n_p + d + 1)$.}",
        f"\\begin{{tabular}}{{{align}}}",
        "\\toprule",
        " & ".join(head) + " \\\\",
        "\\midrule",
    ]
    for row in rows:
        lines.append(" & ".join(_tex(c).replace("(-", "($-$") for c in row) + " \\\\")
    lines += ["\\bottomrule", "\\end{tabular}", "\\end{table}"]
    return "\n".join(lines) + "\n"


def render(audit: CatalogueAudit, format: str = "table") -> str:
    """The audit as text in one of :data:`FORMATS`.

    >>> audit = audit_catalogue(load_catalogue(CATALOGUE_DIR / "krut2010_table1.toml"), ds=(6,))
    >>> print(render(audit, "csv").splitlines()[4])
    Barrett Hand,7,6,worm drive (6),self-locking,0,meets,,,not given
    """
    if format == "json":
        return json.dumps(audit.to_json(), indent=2, ensure_ascii=False) + "\n"
    renderers = {"table": _render_table, "markdown": _render_markdown,
                 "csv": _render_csv, "latex": _render_latex}
    if format not in renderers:
        raise InputError(f"unknown report format {format!r}; use one of {', '.join(FORMATS)}")
    return renderers[format](audit)


# ---------------------------------------------------------------------------------------
# Command line (wired into ``symclosure audit`` by symclosure.cli)


def audit_command(args: argparse.Namespace) -> int:
    """Run ``symclosure audit``: print the report to stdout, return 0.

    Bad input raises :class:`~symclosure.errors.InputError`.
    """
    ds = tuple(args.d) if args.d else (6, 3)
    if any(d < 1 for d in ds):
        raise InputError(f"--d: expected an object dimension >= 1 (6 spatial, 3 planar), got {min(ds)}")
    audit = audit_catalogue(load_catalogue(args.catalogue), ds=tuple(dict.fromkeys(ds)))
    sys.stdout.write(render(audit, args.format))
    return 0
