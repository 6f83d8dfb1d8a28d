r"""Model files: a hand and a grasp described in TOML (schema: docs/models.rst).

Every quantity is exact: integers, ``"p/q"`` strings, decimals (TOML floats are
read as :class:`decimal.Decimal`, and strings such as ``"0.1"`` are 1/10), and
sympy expressions (``"sqrt(3)/2"``) through a whitelist of names; angles carry
a unit (``"30 deg"``), are radians (``"pi/6"``) or are given by a rational
half-angle tangent (``"tan_half:1/3"``). Errors name the file, the key and what
was expected.

A ``[parameters]`` table names design constants (lengths, radii, object size:
``name = exact value``) that any expression of the file may use, including
shapes, pads and ``[configuration]``; ``loads(text, path, parameters={...})``
(``--param NAME=VALUE`` on the command line) overrides them, and an unknown
name is refused.

>>> model = loads('''
... [object]
... motions = ["u_x"]
... [[fingers]]
... name = "jaw1"
... joints = [{name = "x_1", kind = "prismatic"}]
... lengths = [0]
... [[contacts]]
... finger = "jaw1"
... phalanx = 1
... location = 0
... normal = [1, 0, 0]
... ''', "jaw.toml")
>>> model.matrix.matrix
Matrix([[1, -1]])
>>> loads('[object]\nmotions = "planer"\n', "bad.toml")
Traceback (most recent call last):
  ...
symclosure.errors.InputError: bad.toml: top level: missing key 'contacts'
>>> text = '[parameters]\nk = "1/2"\n[object]\nmotions = ["u_x"]\n[[fingers]]\nname = "j"\n' \
...        'joints = [{name = "x_1", kind = "prismatic"}]\nlengths = [1]\n' \
...        '[[contacts]]\nfinger = "j"\nphalanx = 1\nlocation = "k"\nnormal = [1, 0, 0]\n'
>>> loads(text, "p.toml").parameters, loads(text, "p.toml", parameters={"k": "3/4"}).parameters
({'k': 1/2}, {'k': 3/4})
>>> loads(text, "p.toml", parameters={"r": "1"})
Traceback (most recent call last):
  ...
symclosure.errors.InputError: p.toml: --param r: unknown parameter; the model's parameters are k
"""

from __future__ import annotations

import decimal
import re
from dataclasses import dataclass, field
from fractions import Fraction
from functools import cached_property
from pathlib import Path

import sympy

from symclosure import limits
from symclosure.errors import InputError, LimitError
from symclosure.exact.parse import clip
from symclosure.files import parse_toml, read_text
from symclosure.model.contacts import Contact
from symclosure.model.fingers import Finger, Joint, rotation
from symclosure.model.hand import Grasp, GraspMatrix, Hand, constraint_matrix
from symclosure.model.objects import PLANAR_MOTIONS, SPATIAL_MOTIONS, GraspedObject, pose_symbols
from symclosure.model.quantities import angle, exact_expr
from symclosure.model.transmission import LINK_KINDS, FingerDrive, Link, Member, Transmission, Unidirectional

__all__ = [
    "Model",
    "load",
    "loads",
    "parse_assignments",
    "parse_parameters",
]

_TOP = {"model", "parameters", "object", "definitions", "fingers", "contacts", "transmission", "configuration"}


@dataclass(frozen=True)
class Model:
    """A model read from a file: the grasp, its default configuration and its metadata."""

    grasp: Grasp
    configuration: dict = field(default_factory=dict)
    name: str = ""
    source: str = ""
    path: str = ""
    #: the ``[parameters]`` in force (name -> exact value), overrides applied
    parameters: dict = field(default_factory=dict)

    @cached_property
    def matrix(self) -> GraspMatrix:
        """M derived symbolically (once) and compiled."""
        return constraint_matrix(self.grasp)

    def configuration_with(self, assignments: dict) -> dict:
        """The default configuration updated by ``assignments`` (name -> text).

        The crank angles of four-bar fingers are solved from the joints
        (:mod:`symclosure.model.loops`): their values in the file only choose the
        assembly, so they are left out unless ``assignments`` gives them.
        """
        solved = {c for d in self.grasp.hand.transmission.drives if d.assembly for c in d.coordinates.values()}
        out = {k: v for k, v in self.configuration.items() if k not in solved}
        out.update(assignments)
        return out

    def solved_cranks(self, assignments: dict | None = None) -> dict:
        """The crank angles solved at a configuration, by name (for ``show``)."""
        vals = self.matrix.values(self.configuration_with(assignments or {}))
        names = {c for d in self.grasp.hand.transmission.drives if d.assembly for c in d.coordinates.values()}
        return {str(k): v for k, v in vals.items() if str(k) in names}


class _Reader:
    def __init__(self, path: str):
        self.path = path
        self.symbols: dict[str, sympy.Symbol] = {}
        self.definitions: dict[sympy.Symbol, sympy.Expr] = {}
        self.sizes: dict[sympy.Symbol, int] = {}  # a definition's nodes with the definitions substituted
        self.parameters: dict[sympy.Symbol, sympy.Expr] = {}

    def err(self, key: str, msg: str) -> InputError:
        return InputError(f"{self.path}: {key}: {msg}")

    def table(self, value, key: str, allowed: set, required: set = frozenset()) -> dict:
        if not isinstance(value, dict):
            raise self.err(key, f"expected a table, got {_kind(value)}")
        unknown = sorted(set(value) - allowed)
        if unknown:
            raise self.err(key, f"unknown key {unknown[0]!r}; expected one of {', '.join(sorted(allowed))}")
        missing = sorted(required - set(value))
        if missing:
            raise self.err(key, f"missing key {missing[0]!r}")
        return value

    def array(self, value, key: str, length: int | None = None) -> list:
        if not isinstance(value, list):
            raise self.err(key, f"expected an array, got {_kind(value)}")
        if length is not None and len(value) != length:
            raise self.err(key, f"expected {length} entries, got {len(value)}")
        return value

    def string(self, value, key: str, choices=None) -> str:
        if not isinstance(value, str):
            raise self.err(key, f"expected a string, got {_kind(value)}")
        if choices is not None and value not in choices:
            raise self.err(key, f"{value!r}; expected one of {', '.join(map(repr, choices))}")
        return value

    def expr(self, value, key: str) -> sympy.Expr:
        return self.sized_expr(value, key)[0]

    def sized_expr(self, value, key: str) -> tuple[sympy.Expr, int]:
        """The expression with the definitions and parameters in it, and its nodes (bounded before substituting)."""
        if isinstance(value, bool) or not isinstance(value, (int, str, decimal.Decimal)):
            raise self.err(key, f"expected an exact number or expression (e.g. 2, \"3/2\", \"sqrt(3)/2\"), "
                                f"got {_kind(value)}")
        names = {**self.symbols, **{str(s): s for s in self.definitions}, **{str(s): s for s in self.parameters}}
        e = exact_expr(value, f"{self.path}: {key}", names)
        n = sum(self.sizes.get(x, 1) for x in sympy.preorder_traversal(e))
        if n > limits.MAX_SUBSTITUTED_NODES:
            raise LimitError(f"{self.path}: {key}: with its definitions substituted it has more than "
                             f"symclosure.limits.MAX_SUBSTITUTED_NODES = {limits.MAX_SUBSTITUTED_NODES:,} expression "
                             f"nodes (definitions used again and again)")
        if self.definitions:
            e = e.xreplace(self.definitions)
        return (e.xreplace(self.parameters) if self.parameters else e), n

    def resolve(self, value, key: str):
        """A string that names a parameter, as the text of its exact value (for readers that parse text)."""
        if self.parameters and isinstance(value, str) and self.mentions(value):
            return sympy.sstr(self.expr(value, key))
        return value

    def mentions(self, text: str) -> bool:
        return any(re.search(rf"\b{re.escape(str(p))}\b", text) for p in self.parameters)

    def angle(self, value, key: str):
        if isinstance(value, bool) or not isinstance(value, (int, str, decimal.Decimal)):
            raise self.err(key, f"expected an angle such as \"30 deg\", \"pi/6\" or \"tan_half:1/3\", got {_kind(value)}")
        if self.parameters and isinstance(value, str) and self.mentions(value):
            return angle(value, f"{self.path}: {key}", {str(p): p for p in self.parameters}).xreplace(self.parameters)
        return angle(value, f"{self.path}: {key}")

    def vector(self, value, key: str) -> tuple:
        return tuple(self.expr(x, f"{key}[{i}]") for i, x in enumerate(self.array(value, key, 3)))


def _kind(value) -> str:
    return {dict: "a table", list: "an array", str: "a string", bool: "a boolean", int: "an integer",
            decimal.Decimal: "a decimal number"}.get(type(value), type(value).__name__)


def _name(r: _Reader, value, key: str) -> str:
    s = r.string(value, key)
    if not s.isidentifier():
        raise r.err(key, f"{s!r} is not a name; expected letters, digits and _ (e.g. 'theta_1_1')")
    return s


def load(path, parameters: dict | None = None) -> Model:
    """Read a model file; ``parameters`` (name -> exact value or text) override its ``[parameters]``.

    Raises
    ------
    InputError
        When the file cannot be read or is not a valid model (the message names
        the file, the key and what was expected), or names an unknown parameter.
    """
    return loads(read_text(path, "a TOML model file"), str(path), parameters)


def _parameters(r: "_Reader", data: dict, overrides: dict | None) -> None:
    """``[parameters]``: design constants, each an exact number (no coordinate, no other parameter)."""
    from symclosure.exact.parse import ALLOWED_NAMES

    table = data.get("parameters", {})
    if not isinstance(table, dict):
        raise r.err("parameters", f"expected a table of name = exact value, got {_kind(table)}")
    given = dict(table)
    for name, value in (overrides or {}).items():
        if name not in table:
            known = ", ".join(table) if table else "(none: the file has no [parameters] table)"
            raise InputError(f"{r.path}: --param {name}: unknown parameter; the model's parameters are {known}")
        given[name] = value
    for name, value in given.items():
        where = f"--param {name}" if overrides and name in overrides else f"parameters.{name}"
        if name in SPATIAL_MOTIONS:
            raise r.err(where, f"{name!r} is an object pose coordinate; a parameter needs another name")
        if not name.isidentifier() or name in ALLOWED_NAMES:
            raise r.err(where, f"{name!r} is not a usable name; expected letters, digits and _ that are not a "
                               "function or constant name (such as sqrt or pi)")
        if isinstance(value, bool) or not isinstance(value, (int, str, decimal.Decimal, Fraction, sympy.Expr)):
            raise r.err(where, f"expected an exact value such as 2, \"3/2\" or \"sqrt(2)\", got {_kind(value)}")
        v = exact_expr(str(value) if isinstance(value, decimal.Decimal) else value, f"{r.path}: {where}")
        if v.free_symbols or not v.is_real:
            raise r.err(where, f"{v}: expected a real number (a parameter is a constant)")
        r.parameters[sympy.Symbol(name, real=True)] = v


def loads(text: str, path: str = "<string>", parameters: dict | None = None) -> Model:
    """Read a model from TOML text (``path`` names it in error messages; ``parameters`` as in :func:`load`)."""
    data = parse_toml(text, path, parse_float=decimal.Decimal)
    r = _Reader(path)
    r.table(data, "top level", _TOP, {"object", "fingers", "contacts"})
    _parameters(r, data, parameters)
    meta = r.table(data.get("model", {}), "model", {"name", "source", "notes"})
    name = r.string(meta.get("name", Path(path).stem), "model.name")
    source = r.string(meta.get("source", ""), "model.source")

    # object
    o = r.table(data["object"], "object", {"motions", "name", "shape"}, {"motions"})
    motions = o["motions"]
    if isinstance(motions, str):
        if motions not in ("planar", "spatial"):
            raise r.err("object.motions", f"{motions!r}; expected \"planar\", \"spatial\" or a list of "
                        + ", ".join(SPATIAL_MOTIONS))
        motions = PLANAR_MOTIONS if motions == "planar" else SPATIAL_MOTIONS
    else:
        motions = tuple(r.string(m, f"object.motions[{i}]", SPATIAL_MOTIONS)
                        for i, m in enumerate(r.array(motions, "object.motions")))
    oname = r.string(o.get("name", "object"), "object.name")
    shape = _shape(r, o["shape"], oname) if "shape" in o else None
    try:
        obj = GraspedObject(tuple(motions), oname, shape)
    except InputError as exc:
        raise InputError(f"{path}: {exc}") from None

    # configuration symbols first: joints, pose, transmission coordinates
    fingers_raw = r.array(data["fingers"], "fingers")
    if not fingers_raw:
        raise r.err("fingers", "empty; expected at least one [[fingers]] table")
    r.symbols.update(pose_symbols())
    joint_specs = []
    for i, f in enumerate(fingers_raw):
        key = f"fingers[{i}]"
        r.table(f, key, {"name", "joints", "lengths", "base", "pads"}, {"name", "joints", "lengths"})
        specs = []
        for j, js in enumerate(r.array(f["joints"], f"{key}.joints")):
            jk = f"{key}.joints[{j}]"
            if isinstance(js, str):
                js = {"name": js}
            r.table(js, jk, {"name", "kind", "axis"}, {"name"})
            jname = _name(r, js["name"], f"{jk}.name")
            if jname in r.symbols or any(str(p) == jname for p in r.parameters):
                raise r.err(f"{jk}.name", f"{jname!r} is already a joint, an object pose coordinate or a parameter")
            r.symbols[jname] = sympy.Symbol(jname, real=True)
            specs.append((jname, r.string(js.get("kind", "revolute"), f"{jk}.kind", ("revolute", "prismatic")),
                          r.string(js.get("axis", ""), f"{jk}.axis")))
        joint_specs.append(specs)
    tr = r.table(data.get("transmission", {}), "transmission",
                 {"actuators", "members", "links", "four_bar", "tendon", "unidirectional"})
    for i, fb in enumerate(r.array(tr.get("four_bar", []), "transmission.four_bar")):
        r.table(fb, f"transmission.four_bar[{i}]", {"from", "finger", "stages", "cranks"},
                {"from", "finger", "stages", "cranks"})
        for j, c in enumerate(r.array(fb["cranks"], f"transmission.four_bar[{i}].cranks")):
            cname = _name(r, c, f"transmission.four_bar[{i}].cranks[{j}]")
            if any(str(p) == cname for p in r.parameters):
                raise r.err(f"transmission.four_bar[{i}].cranks[{j}]", f"{cname!r} is already a parameter")
            r.symbols[cname] = sympy.Symbol(cname, real=True)

    # definitions, in order
    defs = data.get("definitions", {})
    if not isinstance(defs, dict):
        raise r.err("definitions", f"expected a table of name = \"expression\", got {_kind(defs)}")
    for dname, dval in defs.items():
        if not dname.isidentifier() or dname in r.symbols or any(str(p) == dname for p in r.parameters):
            raise r.err(f"definitions.{dname}", "expected a new name (not a joint, pose coordinate or parameter)")
        s = sympy.Symbol(dname, real=True)
        r.definitions[s], r.sizes[s] = r.sized_expr(dval, f"definitions.{dname}")

    # fingers
    fingers = []
    for i, f in enumerate(fingers_raw):
        key = f"fingers[{i}]"
        fname = _name(r, f["name"], f"{key}.name")
        joints = []
        for j, (jname, kind, axis) in enumerate(joint_specs[i]):
            try:
                joints.append(Joint(jname, kind, axis))
            except InputError as exc:
                raise r.err(f"{key}.joints[{j}]", str(exc)) from None
        lengths = tuple(r.expr(v, f"{key}.lengths[{j}]") for j, v in enumerate(r.array(f["lengths"], f"{key}.lengths")))
        base = r.table(f.get("base", {}), f"{key}.base", {"position", "rotation"})
        pos = r.vector(base.get("position", [0, 0, 0]), f"{key}.base.position")
        rot = r.table(base.get("rotation", {}), f"{key}.base.rotation", {"x", "y", "z"})
        R = rotation(**{ax: r.angle(v, f"{key}.base.rotation.{ax}") for ax, v in rot.items()})
        try:
            fingers.append(Finger(fname, tuple(joints), lengths, pos, R))
        except InputError as exc:
            raise r.err(key, str(exc)) from None
    by_name = {f.name: f for f in fingers}
    pads = {}
    for i, f in enumerate(fingers_raw):
        pads[fingers[i].name] = _pads(r, f.get("pads", []), f"fingers[{i}].pads", fingers[i])

    # contacts
    contacts, pairings = [], []
    for i, c in enumerate(r.array(data["contacts"], "contacts")):
        key = f"contacts[{i}]"
        r.table(c, key, {"name", "finger", "phalanx", "location", "offset", "normal", "point", "palm", "pad", "feature"})
        cname = r.string(c.get("name", f"c{i + 1}"), f"{key}.name")
        if "pad" in c or "feature" in c:
            pairings.append(_pairing(r, c, key, cname, by_name, pads, shape))
            continue
        palm = c.get("palm", "finger" not in c)
        if not isinstance(palm, bool):
            raise r.err(f"{key}.palm", f"expected true or false, got {_kind(palm)}")
        kw = {}
        if "normal" in c:
            kw["normal"] = r.vector(c["normal"], f"{key}.normal")
        if "offset" in c:
            kw["offset"] = r.expr(c["offset"], f"{key}.offset")
        if palm:
            if "finger" in c:
                raise r.err(key, "a palm contact has no finger")
            if "point" not in c:
                raise r.err(key, "missing key 'point' (a palm contact is placed by its point in the palm frame)")
            kw["point"] = r.vector(c["point"], f"{key}.point")
        else:
            fname = r.string(c["finger"], f"{key}.finger", tuple(by_name))
            if "phalanx" not in c or isinstance(c["phalanx"], bool) or not isinstance(c["phalanx"], int):
                raise r.err(f"{key}.phalanx", "expected the phalanx number 1, 2, ... of the finger")
            if "location" not in c:
                raise r.err(key, "missing key 'location' (k, the distance along the phalanx)")
            kw.update(finger=fname, phalanx=c["phalanx"], location=r.expr(c["location"], f"{key}.location"))
        try:
            contacts.append(Contact(cname, **kw))
        except InputError as exc:
            raise r.err(key, str(exc)) from None

    # transmission
    members = []
    for group, kind in (("actuators", "actuator"), ("members", "member")):
        for i, m in enumerate(r.array(tr.get(group, []), f"transmission.{group}")):
            key = f"transmission.{group}[{i}]"
            r.table(m, key, {"name", "control", "position"}, {"name"})
            members.append(Member(
                _name(r, m["name"], f"{key}.name"), kind,
                r.string(m.get("control", "free"), f"{key}.control", ("free", "locked")),
                r.expr(m["position"], f"{key}.position") if "position" in m else None,
            ))
    links = []
    for i, L in enumerate(r.array(tr.get("links", []), "transmission.links")):
        key = f"transmission.links[{i}]"
        r.table(L, key, {"from", "to", "ratio", "kind"}, {"from", "to"})
        kind = r.string(L.get("kind", "ratio"), f"{key}.kind", LINK_KINDS)
        if kind != "compliant" and "ratio" not in L:
            raise r.err(key, f"missing key 'ratio' (input velocity per unit output velocity) for a {kind} link")
        try:
            links.append(Link(r.string(L["from"], f"{key}.from"), r.string(L["to"], f"{key}.to"),
                              r.expr(L["ratio"], f"{key}.ratio") if kind != "compliant" else None, kind))
        except InputError as exc:
            raise r.err(key, str(exc)) from None
    drives = []
    for i, fb in enumerate(tr.get("four_bar", [])):
        key = f"transmission.four_bar[{i}]"
        drives.append(_four_bar(r, fb, key, by_name, data.get("configuration", {})))
    for i, td in enumerate(r.array(tr.get("tendon", []), "transmission.tendon")):
        key = f"transmission.tendon[{i}]"
        r.table(td, key, {"from", "finger", "radii"}, {"from", "finger", "radii"})
        from symclosure.model import tendon

        fname = r.string(td["finger"], f"{key}.finger", tuple(by_name))
        radii = tuple(r.expr(x, f"{key}.radii[{j}]") for j, x in enumerate(r.array(td["radii"], f"{key}.radii")))
        try:
            drives.append(FingerDrive(r.string(td["from"], f"{key}.from"), fname, "tendon", tendon.PulleyFinger(radii)))
        except InputError as exc:
            raise r.err(key, str(exc)) from None
    unis = []
    for i, u in enumerate(r.array(tr.get("unidirectional", []), "transmission.unidirectional")):
        key = f"transmission.unidirectional[{i}]"
        r.table(u, key, {"name", "at", "direction", "relative_to", "kind"}, {"at"})
        direction = u.get("direction", 1)
        if isinstance(direction, bool) or direction not in (1, -1):
            raise r.err(f"{key}.direction", f"{direction!r}; expected 1 or -1 (eq. 4: delta = +-1)")
        unis.append(Unidirectional(
            r.string(u.get("name", f"u{i + 1}"), f"{key}.name"), r.string(u["at"], f"{key}.at"), direction,
            r.string(u["relative_to"], f"{key}.relative_to") if "relative_to" in u else None,
            r.string(u.get("kind", "unidirectional"), f"{key}.kind"),
        ))
    try:
        hand = Hand(tuple(fingers), Transmission(tuple(members), tuple(links), tuple(drives), tuple(unis)), name)
        grasp = Grasp(obj, hand, tuple(contacts), name, tuple(pairings))
    except InputError as exc:
        raise InputError(f"{path}: {exc}") from None

    conf = data.get("configuration", {})
    if not isinstance(conf, dict):
        raise r.err("configuration", f"expected a table of coordinate = value, got {_kind(conf)}")
    for k, v in conf.items():
        if k not in r.symbols:
            raise r.err(f"configuration.{k}", f"unknown coordinate; expected one of {', '.join(r.symbols)}")
        if isinstance(v, bool) or not isinstance(v, (int, str, decimal.Decimal)):
            raise r.err(f"configuration.{k}", f"expected an exact value such as 0, \"1/2\" or \"30 deg\", got {_kind(v)}")
    conf = {k: (str(v) if isinstance(v, decimal.Decimal) else v) for k, v in conf.items()}
    conf = {k: r.resolve(v, f"configuration.{k}") for k, v in conf.items()}
    return Model(grasp, conf, name, source, path, {str(p): v for p, v in r.parameters.items()})


def _shape(r: _Reader, value, name: str):
    """[object] shape = { kind = ..., ... } (docs/geometry.rst)."""
    from symclosure.model import shapes

    t = r.table(value, "object.shape", {"kind"} | {k for _, req, opt in shapes.SHAPE_KINDS.values() for k in req | opt},
                {"kind"})
    kind = r.string(t["kind"], "object.shape.kind", tuple(shapes.SHAPE_KINDS))
    cls, req, opt = shapes.SHAPE_KINDS[kind]
    r.table(t, f"object.shape ({kind})", {"kind"} | req | opt, req)
    kw = {k: (str(v) if isinstance(v, decimal.Decimal) else v) for k, v in t.items() if k != "kind"}
    kw = {k: ([str(x) if isinstance(x, decimal.Decimal) else x for x in v] if isinstance(v, list) else v)
          for k, v in kw.items()}
    if "vertices" in kw:
        kw["vertices"] = [[str(x) if isinstance(x, decimal.Decimal) else x for x in v] if isinstance(v, list) else v
                          for v in r.array(kw["vertices"], "object.shape.vertices")]
    kw = {k: _resolved(r, v, f"object.shape.{k}") for k, v in kw.items()}
    try:
        return cls(name=name, **kw)
    except InputError as exc:
        raise InputError(f"{r.path}: {exc}") from None


def _dec(v):
    if isinstance(v, decimal.Decimal):
        return str(v)
    if isinstance(v, list):
        return [_dec(x) for x in v]
    return v


def _resolved(r: _Reader, v, key: str):
    """``v`` (a value or nested lists of values) with every string that names a parameter evaluated."""
    if isinstance(v, list):
        return [_resolved(r, x, f"{key}[{i}]") for i, x in enumerate(v)]
    return r.resolve(v, key)


def _pads(r: _Reader, value, key: str, finger) -> dict:
    """[[fingers]] pads = [{ name, phalanx, kind = "flat" | "rounded" | "point", ... }] (phalanx frame)."""
    from symclosure.model import shapes

    out = {}
    for j, p in enumerate(r.array(value, key)):
        pk = f"{key}[{j}]"
        r.table(p, pk, {"name", "phalanx", "kind", "from", "to", "center", "radius", "point"}, {"name", "phalanx", "kind"})
        pname = _name(r, p["name"], f"{pk}.name")
        if pname in out:
            raise r.err(f"{pk}.name", f"pad {pname!r} is defined twice on finger {finger.name}")
        ph = p["phalanx"]
        if isinstance(ph, bool) or not isinstance(ph, int) or not 1 <= ph <= finger.n:
            raise r.err(f"{pk}.phalanx", f"{ph!r}; expected a phalanx number 1..{finger.n} of finger {finger.name}")
        kind = r.string(p["kind"], f"{pk}.kind", ("flat", "rounded", "point"))
        need = {"flat": {"from", "to"}, "rounded": {"center", "radius"}, "point": {"point"}}[kind]
        r.table(p, f"{pk} ({kind} pad)", {"name", "phalanx", "kind"} | need, need | {"name", "phalanx", "kind"})
        try:
            def val(k):
                return _resolved(r, _dec(p[k]), f"{pk}.{k}")

            if kind == "flat":
                pad = shapes.FlatPad(val("from"), val("to"), pname)
            elif kind == "rounded":
                pad = shapes.RoundedPad(val("center"), val("radius"), pname)
            else:
                pad = shapes.PointTip(val("point"), pname)
            length = finger.lengths[ph - 1]
            if not length.free_symbols:
                pad.check_inside(length, f"pad {pname} of finger {finger.name}, phalanx {ph}")
        except InputError as exc:
            raise r.err(pk, str(exc)) from None
        out[pname] = (ph, pad)
    return out


def _pairing(r: _Reader, c: dict, key: str, cname: str, fingers: dict, pads: dict, shape):
    """A contact given by geometry: a pad and a feature of the object's shape."""
    from symclosure.model.geometry import ContactPairing, PalmPad

    for k in ("location", "offset"):
        if k in c:
            raise r.err(f"{key}.{k}", "a contact given by pad and feature is placed by the geometry; remove it")
    if "feature" not in c:
        raise r.err(key, "missing key 'feature' (e.g. \"edge 1\", \"surface\", \"face +x\")")
    if shape is None:
        raise r.err(key, "names a feature, but [object] has no shape; give shape = { kind = ... }")
    feature = " ".join(r.string(c["feature"], f"{key}.feature").split())
    palm = c.get("palm", False)
    if palm is True:
        if "finger" in c or "pad" in c:
            raise r.err(key, "a palm contact has no finger or pad; give its point and normal in the palm frame")
        for k in ("point", "normal"):
            if k not in c:
                raise r.err(key, f"missing key {k!r} (the palm's surface at the contact)")
        n = r.vector(c["normal"], f"{key}.normal")
        if all(x == 0 for x in n):
            raise r.err(f"{key}.normal", "zero; expected a vector towards the object")
        pad = PalmPad(r.vector(c["point"], f"{key}.point"), n)
        pairing = ContactPairing(cname, None, None, pad, feature)
    else:
        for k in ("point", "normal"):
            if k in c:
                raise r.err(f"{key}.{k}", "a finger contact given by a pad takes its point and normal from the pad")
        fname = r.string(c.get("finger"), f"{key}.finger", tuple(fingers)) if "finger" in c else None
        if fname is None:
            raise r.err(key, "missing key 'finger' (the finger whose pad makes the contact)")
        pname = r.string(c.get("pad"), f"{key}.pad") if "pad" in c else None
        if pname is None:
            raise r.err(key, "missing key 'pad' (a pad of the finger, [[fingers]] pads)")
        if pname not in pads[fname]:
            raise r.err(f"{key}.pad", f"{pname!r} is not a pad of finger {fname}; its pads are "
                        f"{', '.join(pads[fname]) or '(none)'}")
        ph, pad = pads[fname][pname]
        if "phalanx" in c and c["phalanx"] != ph:
            raise r.err(f"{key}.phalanx", f"{c['phalanx']!r}, but pad {pname} is on phalanx {ph}")
        pairing = ContactPairing(cname, fname, ph, pad, feature)
    try:
        shape.feature(feature, f"contact {cname}: feature")
    except InputError as exc:
        raise r.err(key, str(exc)) from None
    return pairing


def _four_bar(r: _Reader, fb: dict, key: str, fingers: dict, configuration: dict) -> FingerDrive:
    from symclosure.model import fourbar

    fname = r.string(fb["finger"], f"{key}.finger", tuple(fingers))
    finger = fingers[fname]
    cranks = [str(c) for c in fb["cranks"]]
    if len(cranks) != finger.n - 1:
        raise r.err(f"{key}.cranks", f"a finger of {finger.n} phalanges has {finger.n - 1} crank angles, got {len(cranks)}")
    stages = r.array(fb["stages"], f"{key}.stages", finger.n - 1)
    raw = []
    for i, st in enumerate(stages):
        sk = f"{key}.stages[{i}]"
        r.table(st, sk, {"crank", "coupler", "rocker", "offset"}, {"crank", "rocker"})
        raw.append((r.expr(st["crank"], f"{sk}.crank"), r.expr(st["coupler"], f"{sk}.coupler") if "coupler" in st else None,
                    r.expr(st["rocker"], f"{sk}.rocker"), r.angle(st.get("offset", 0), f"{sk}.offset")))
    theta, psi = fourbar.joint_symbols(finger.n)

    def b2_angle(v):
        from symclosure.model.quantities import Angle
        return fourbar.HalfTangent(v.tan_half) if isinstance(v, Angle) else v

    try:
        if all(c is None for _, c, _, _ in raw):  # couplers chosen to close the loops at the default configuration
            at = {}
            for t, j in zip(theta, finger.joints):
                if j.name not in configuration:
                    raise r.err(key, f"the couplers are designed at [configuration], which has no {j.name}")
                at[str(t)] = b2_angle(r.angle(configuration[j.name], f"configuration.{j.name}"))
            for p, c in zip(psi, cranks):
                if c not in configuration:
                    raise r.err(key, f"the couplers are designed at [configuration], which has no {c}")
                at[str(p)] = b2_angle(r.angle(configuration[c], f"configuration.{c}"))
            model = fourbar.FourBarFinger.design(finger.lengths, [a for a, _, _, _ in raw], [c for _, _, c, _ in raw],
                                                 [b2_angle(e) for _, _, _, e in raw], at)
        elif any(c is None for _, c, _, _ in raw):
            raise r.err(f"{key}.stages", "give every coupler, or none (then they close the loops at [configuration])")
        else:
            model = fourbar.FourBarFinger(finger.lengths, tuple(fourbar.FourBarStage(a, b, c, b2_angle(e))
                                                                for a, b, c, e in raw))
    except InputError as exc:
        if str(exc).startswith(r.path):
            raise
        raise r.err(key, str(exc)) from None
    assembly = ()
    if all(j.name in configuration for j in finger.joints) and all(c in configuration for c in cranks):
        from symclosure.model.loops import assembly_of
        from symclosure.model.quantities import cos_sin

        def cs(name):
            v = r.angle(configuration[name], f"configuration.{name}")
            return tuple(sympy.sympify(x) for x in cos_sin(v))

        try:
            assembly = assembly_of(model, [cs(j.name) for j in finger.joints], [cs(c) for c in cranks])
        except InputError as exc:
            raise r.err(key, str(exc)) from None
    return FingerDrive(r.string(fb["from"], f"{key}.from"), fname, "four_bar", model,
                       {str(p): c for p, c in zip(psi, cranks)}, assembly)


def parse_parameters(items, path) -> dict[str, str] | None:
    """The ``--param NAME=VALUE`` overrides of a command on model ``path`` (errors name it), None when none.

    >>> parse_parameters(["w=3/2,r=1"], "hand.toml"), parse_parameters([], "hand.toml")
    ({'w': '3/2', 'r': '1'}, None)
    """
    return parse_assignments(items, f"{path}: --param") if items else None


def parse_assignments(items, where: str = "--at") -> dict[str, str]:
    """Read ``name=value`` assignments (e.g. ``theta_1_1=30deg``, ``x_1=-1/2``, ``theta_2=tan_half:1/3``).

    >>> parse_assignments(["theta_1=30deg", "x_1 = -1/2"])
    {'theta_1': '30deg', 'x_1': '-1/2'}
    >>> parse_assignments(["theta_1"])
    Traceback (most recent call last):
      ...
    symclosure.errors.InputError: --at 'theta_1': expected name=value, e.g. theta_1_1=30deg or x_1=1/2

    ``where`` names the option in errors; a command line passes ``"FILE: --at"``, so that
    the one line names the file too. A long item is echoed clipped.
    """
    out = {}
    for item in items or ():
        for part in str(item).split(","):
            part = part.strip()
            if not part:
                continue
            name, eq, value = part.partition("=")
            name, value = name.strip(), value.strip()
            if not eq or not name.isidentifier() or not value:
                raise InputError(f"{where} {clip(part)}: expected name=value, e.g. theta_1_1=30deg or x_1=1/2")
            if name in out:
                raise InputError(f"{where}: {name if len(name) <= 80 else clip(name)} is given twice")
            out[name] = value
    return out
