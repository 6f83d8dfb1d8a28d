"""The catalogue schema: frozen records of hands and claims, the loader and its validation.

A catalogue (``catalogue/README.md``) is a TOML or JSON file of :class:`Hand`
records, each with its source, plus :class:`Claim` records quoting what a paper
says about the catalogue and naming the check (:data:`CLAIM_CHECKS`) that
tests it.  Only integers enter; what a source does not say is ``None``
("unknown").  Every malformed value is refused with one line naming the file,
the entry and the field.  Files are read through :func:`symclosure.files.read_text`.
"""

from __future__ import annotations

import difflib
import json
import re
import tomllib
from dataclasses import dataclass
from decimal import Decimal
from pathlib import Path
from typing import Any

from symclosure.errors import InputError
from symclosure.files import read_text

__all__ = [
    "CATALOGUE_DIR",
    "CLAIM_CHECKS",
    "Catalogue",
    "Claim",
    "Hand",
    "MECHANISM_TYPES",
    "Mechanism",
    "UNDERACTUATION_CLASSES",
    "load_catalogue",
    "loads_catalogue",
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
    text = read_text(path, "a TOML or JSON catalogue")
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
        raise InputError(f"{path}: not valid {format.upper()}: {_clip(str(exc))}") from None
    except ValueError as exc:  # an integer beyond Python's int/str digit limit (4300 digits)
        why = ("an integer of more than 4,300 digits (Python's int/str limit)" if "integer string" in str(exc)
               else _clip(str(exc)))
        raise InputError(f"{path}: not a readable {format.upper()} catalogue ({why})") from None
    except RecursionError:
        raise InputError(f"{path}: not a readable {format.upper()} catalogue (nested too deeply)") from None
    return _catalogue_from_data(data, path)


def _clip(text: str, limit: int = 120) -> str:
    """``text`` cut to ``limit`` characters, so that an error stays one short line."""
    return text if len(text) <= limit else text[: limit - 3] + "..."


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
        return f"the number {_clip(str(value), 40)}"
    return f"{type(value).__name__} {_clip(repr(value), 80)}"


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
        place = _Place(place.path, f"{place.entry} ({_clip(repr(raw['name']), 60)})")
    for key in raw:
        if key not in _HAND_FIELDS:
            near = difflib.get_close_matches(str(key), sorted(_HAND_FIELDS), n=1)
            hint = f"; did you mean {near[0]!r}?" if near else ""
            raise place.error(key, f"a known field of a hand (catalogue/README.md lists them{hint})")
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
