r"""URDF hands: a hand model file (docs/models.rst) from a URDF, exactly (docs/urdf.rst).

yourdfpy reads the URDF's structure (links, joints and their types, mimic
joints, collisions, transmissions); every *number* is read again from the XML
text as an exact decimal — ``"0.1"`` is 1/10, ``rpy="0 0 0.5"`` is the angle
1/2 rad exactly — never through a float. The mapping:

* each chain of revolute (or continuous) and prismatic joints from the palm is a
  planar finger (eq. 11-16): its joint axes are parallel (the finger plane's
  normal :math:`z`), the finger is straight at the zero configuration, and the
  joint origins give the base pose and the lengths :math:`l_{i,k}`;
* a ``<mimic>`` joint :math:`q_B = m\,q_A + c` is a locked coupling member with
  links of ratios 1 and :math:`-m`: the equality :math:`\dot q_B - m\,\dot q_A = 0`
  (two opposite rows of M, like a locked actuator);
* a ``<transmission>`` with one actuator drives its joints:
  :math:`\dot q_a = \sum_j r_j\,\dot q_j` (:math:`r_j` the product of the
  transmission's, the actuator's and the joint's ``mechanicalReduction``);
* collision spheres, cylinders (axis along z) and boxes on a phalanx become its
  rounded and flat pads (docs/geometry.rst); meshes are skipped, with a note;
* the grasp (object, contacts, configuration), unidirectional mechanisms and
  other transmission elements come from a side file or ``--mechanism`` flags.

>>> text = '''<robot name="jaw">
...   <link name="palm"/> <link name="jaw1"/>
...   <joint name="x_1" type="prismatic"><parent link="palm"/><child link="jaw1"/>
...     <origin xyz="-0.5 0 0"/><axis xyz="1 0 0"/></joint>
... </robot>'''
>>> side = {"object": {"motions": ["u_x"]},
...         "contacts": [{"finger": "f1", "phalanx": 1, "location": 0, "normal": [1, 0, 0]}]}
>>> data, notes = urdf_to_model(text, "jaw.urdf", side)
>>> data["fingers"][0]["joints"], data["fingers"][0]["base"]["position"]
([{'name': 'x_1', 'kind': 'prismatic', 'axis': 'x'}], ['-1/2', '0', '0'])
>>> urdf_to_model(text.replace('"prismatic"', '"floating"'), "jaw.urdf", side)
Traceback (most recent call last):
  ...
symclosure.errors.InputError: jaw.urdf: joint 'x_1': type 'floating' is not supported; expected revolute, continuous, prismatic or fixed (a floating or planar joint is not a finger joint)
"""

from __future__ import annotations

import decimal
import io
import logging
import re
import warnings
from dataclasses import dataclass, field
from fractions import Fraction

import sympy

from symclosure import limits
from symclosure.errors import InputError, LimitError, SignUndecidable
from symclosure.exact.parse import parse_exact
from symclosure.exact.sign import is_zero, sign

__all__ = [
    "MAX_URDF_JOINTS",
    "SIDE_KEYS",
    "import_urdf",
    "model_toml",
    "parse_mechanism",
    "urdf_to_model",
]

#: Most joints read from one URDF (the symbolic derivation grows with every joint).
MAX_URDF_JOINTS = 200
#: Keys of a side file (TOML): the parts of a model that URDF cannot hold.
SIDE_KEYS = ("model", "object", "definitions", "contacts", "transmission", "configuration", "palm", "fingers", "hold",
             "angles")

_log = logging.getLogger(__name__)
_DECIMAL = re.compile(r"^[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?$")
_JOINT_TYPES = ("revolute", "continuous", "prismatic", "fixed")
_POSE_NAMES = ("u_x", "u_y", "u_z", "psi_x", "psi_y", "psi_z")


# --------------------------------------------------------------------------- exact numbers


def _decimal(text, where: str) -> sympy.Rational:
    """An exact rational from URDF decimal text (``"0.1"`` is 1/10), never through a float."""
    s = str(text).strip()
    if not _DECIMAL.match(s):
        raise InputError(f"{where}: {_shown(repr(text))} is not a decimal number; expected e.g. 0.1, -2 or 1.5e-3")
    m = re.search(r"[eE]([+-]?\d+)$", s)
    if m and (len(m.group(1)) > 12 or abs(int(m.group(1))) > limits.MAX_EXPONENT):
        raise LimitError(f"{where}: the exponent of {_shown(s)} is beyond {limits.MAX_EXPONENT}; write a plain "
                         "decimal (limit symclosure.limits.MAX_EXPONENT)")
    f = parse_exact(s, where)  # THE exact reader: its digit limit (symclosure.limits.MAX_DIGITS) bounds 1e-9999
    return sympy.Rational(f.numerator, f.denominator)


def _shown(e, width: int = 80) -> str:
    """An echoed value in a message, cut to about ``width`` characters (``sin(10**400)`` is not printed in full)."""
    text = e if isinstance(e, str) else sympy.sstr(e)
    return text if len(text) <= width else f"{text[:width - 3]}... ({len(text):,} characters)"


def _triple(element, attr: str, default: str, where: str) -> tuple:
    text = element.get(attr, default) if element is not None else default
    parts = text.split()
    if len(parts) != 3:
        raise InputError(f"{where}: {attr}={text!r}; expected three decimal numbers")
    return tuple(_decimal(p, f"{where}: {attr}") for p in parts)


def _rpy_matrix(rpy) -> sympy.Matrix:
    """URDF's fixed-axis roll, pitch, yaw: :math:`R_z(yaw) R_y(pitch) R_x(roll)`, exactly."""
    from symclosure.model.quantities import cos_sin

    (cr, sr), (cp, sp), (cy, sy) = (cos_sin(a) for a in rpy)
    Rz = sympy.Matrix([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    Ry = sympy.Matrix([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    Rx = sympy.Matrix([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    return Rz * Ry * Rx


def _zero(e, where: str) -> bool:
    try:
        return is_zero(sympy.sympify(e), where)
    except SignUndecidable:
        raise InputError(f"{where}: cannot decide exactly whether {_shown(e)} is zero; give exact decimal origins "
                         "whose rotations are exact (rpy = 0, or axes in the joint frame)") from None


def _sign(e, where: str) -> int:
    try:
        return sign(sympy.sympify(e), where)
    except SignUndecidable:
        raise InputError(f"{where}: cannot decide exactly the sign of {_shown(e)}") from None


def _vzero(v, where: str) -> bool:
    return all(_zero(x, where) for x in v)


def _text(e) -> str:
    """Exact text of an expression, as the model file reads it back."""
    return sympy.sstr(sympy.sympify(e))


# --------------------------------------------------------------------------- reading the URDF


@dataclass(frozen=True)
class _Joint:
    name: str
    type: str
    parent: str
    child: str
    xyz: tuple
    rpy: tuple
    axis: tuple
    mimic: tuple | None  # (joint, multiplier, offset)
    held: tuple | None = None  # a moving joint held rigid by the side file: (cos, sin) or (displacement,)


@dataclass(frozen=True)
class _Collision:
    link: str
    index: int
    name: str | None
    kind: str
    xyz: tuple
    rpy: tuple
    dims: dict = field(default_factory=dict)


def _parse_xml(text: str, path: str):
    from lxml import etree

    parser = etree.XMLParser(resolve_entities=False, no_network=True, load_dtd=False, huge_tree=False,
                             remove_comments=True, remove_pis=True)
    try:
        root = etree.fromstring(text.encode("utf-8"), parser=parser)
    except etree.XMLSyntaxError as exc:
        raise InputError(f"{path}: not valid XML ({' '.join(str(exc).split())}); expected a URDF file") from None
    tree = root.getroottree()
    if tree.docinfo.doctype or tree.docinfo.internalDTD is not None:
        raise InputError(f"{path}: has a DOCTYPE; a URDF file needs none (entities are not expanded)")
    if root.tag != "robot":
        raise InputError(f"{path}: the root element is <{root.tag}>; expected <robot> (a URDF file)")
    return root


def _rpy(element, where: str, angles: dict, used: set) -> tuple:
    """An origin's rpy: exact decimal radians, or the side file's exact angle for that decimal text."""
    text = element.get("rpy", "0 0 0") if element is not None else "0 0 0"
    parts = text.split()
    if len(parts) != 3:
        raise InputError(f"{where}: rpy={text!r}; expected three decimal numbers")
    out = []
    for p in parts:
        value = _decimal(p, f"{where}: rpy")
        if p in angles:
            used.add(p)
            value = angles[p]
        out.append(value)
    return tuple(out)


def _read(text: str, path: str, angles: dict | None = None, used: set | None = None):
    """The joints, links, collisions and transmissions of a URDF, numbers exact."""
    angles = angles or {}
    used = set() if used is None else used
    root = _parse_xml(text, path)
    _log.info("%s: reading links, joints, collisions and transmissions, numbers exact", path)
    links = {}
    for i, el in enumerate(root.findall("link")):
        name = el.get("name")
        if not name:
            raise InputError(f"{path}: link {i + 1}: missing attribute 'name'")
        if name in links:
            raise InputError(f"{path}: link {name!r} is defined twice")
        links[name] = el
    joints = {}
    jels = root.findall("joint")
    if len(jels) > MAX_URDF_JOINTS:
        raise LimitError(f"{path}: {len(jels)} joints exceed symclosure.model.urdf.MAX_URDF_JOINTS = {MAX_URDF_JOINTS}")
    for i, el in enumerate(jels):
        name = el.get("name")
        if not name:
            raise InputError(f"{path}: joint {i + 1}: missing attribute 'name'")
        where = f"{path}: joint {name!r}"
        if name in joints:
            raise InputError(f"{where} is defined twice")
        jtype = el.get("type")
        if jtype is None:
            raise InputError(f"{where}: missing attribute 'type'")
        if jtype not in _JOINT_TYPES:
            raise InputError(f"{where}: type {jtype!r} is not supported; expected revolute, continuous, prismatic "
                             "or fixed (a floating or planar joint is not a finger joint)")
        ends = []
        for tag in ("parent", "child"):
            sub = el.find(tag)
            if sub is None or not sub.get("link"):
                raise InputError(f"{where}: missing <{tag} link=\"...\"/>")
            if sub.get("link") not in links:
                raise InputError(f"{where}: {tag} link {sub.get('link')!r} is not a <link> of the file")
            ends.append(sub.get("link"))
        origin = el.find("origin")
        xyz = _triple(origin, "xyz", "0 0 0", f"{where}: origin")
        rpy = _rpy(origin, f"{where}: origin", angles, used)
        axis = _triple(el.find("axis"), "xyz", "1 0 0", f"{where}: axis")
        mimic = None
        mel = el.find("mimic")
        if mel is not None:
            if not mel.get("joint"):
                raise InputError(f"{where}: <mimic> has no attribute 'joint'")
            mimic = (mel.get("joint"), _decimal(mel.get("multiplier", "1"), f"{where}: mimic multiplier"),
                     _decimal(mel.get("offset", "0"), f"{where}: mimic offset"))
        joints[name] = _Joint(name, jtype, ends[0], ends[1], xyz, rpy, axis, mimic)
    for j in joints.values():
        if j.mimic and j.mimic[0] not in joints:
            raise InputError(f"{path}: joint {j.name!r}: mimics {j.mimic[0]!r}, which is not a <joint> of the file")
        if j.mimic and (joints[j.mimic[0]].type == "fixed" or j.type == "fixed"):
            raise InputError(f"{path}: joint {j.name!r}: a mimic couples two moving joints; "
                             f"{j.name if j.type == 'fixed' else j.mimic[0]!r} is fixed")
    collisions = {}
    for lname, el in links.items():
        out = []
        for k, c in enumerate(el.findall("collision")):
            where = f"{path}: link {lname!r}: collision {k + 1}"
            origin = c.find("origin")
            xyz = _triple(origin, "xyz", "0 0 0", f"{where}: origin")
            rpy = _rpy(origin, f"{where}: origin", angles, used)
            g = c.find("geometry")
            shapes = [s for s in (g if g is not None else []) if isinstance(s.tag, str)]
            if len(shapes) != 1:
                raise InputError(f"{where}: expected one shape in <geometry> (box, cylinder, sphere or mesh)")
            s = shapes[0]
            if s.tag == "box":
                dims = {"size": _triple(s, "size", "", f"{where}: box")}
            elif s.tag == "cylinder":
                dims = {a: _decimal(s.get(a, ""), f"{where}: cylinder {a}") for a in ("radius", "length")}
            elif s.tag == "sphere":
                dims = {"radius": _decimal(s.get("radius", ""), f"{where}: sphere radius")}
            elif s.tag == "mesh":
                dims = {}
            else:
                raise InputError(f"{where}: <{s.tag}>; expected box, cylinder, sphere or mesh")
            for a, v in dims.items():
                for x in (v if isinstance(v, tuple) else (v,)):
                    if x <= 0:
                        raise InputError(f"{where}: {s.tag} {a} {_shown(x)}; expected positive sizes")
            out.append(_Collision(lname, k + 1, c.get("name"), s.tag, xyz, rpy, dims))
        collisions[lname] = out
    transmissions = []
    for i, el in enumerate(root.findall("transmission")):
        tname = el.get("name") or f"transmission {i + 1}"
        where = f"{path}: transmission {tname!r}"
        acts = el.findall("actuator")
        if len(acts) != 1 or not acts[0].get("name"):
            raise InputError(f"{where}: {len(acts)} named actuators; symclosure reads a transmission of exactly one "
                             "<actuator name=...> driving its joints")

        def reduction(e, w):
            r = e.find("mechanicalReduction")
            return sympy.Integer(1) if r is None else _decimal((r.text or "").strip(), f"{w}: mechanicalReduction")

        base = reduction(el, where) * reduction(acts[0], f"{where}: actuator")
        jl = []
        for je in el.findall("joint"):
            jn = je.get("name")
            if jn not in joints or joints[jn].type == "fixed":
                raise InputError(f"{where}: joint {jn!r} is not a moving <joint> of the file")
            jl.append((jn, base * reduction(je, f"{where}: joint {jn!r}")))
        if not jl:
            raise InputError(f"{where}: no <joint name=...>; expected the joints it drives")
        transmissions.append((acts[0].get("name"), tuple(jl), where))
    _cross_check(path, root, joints, links)
    return root.get("name") or "", links, joints, collisions, transmissions


def _cross_check(path: str, root, joints: dict, links: dict) -> None:
    """yourdfpy reads the same file: its structure must agree with the exact reading."""
    from lxml import etree

    _log.info("%s: reading the structure with yourdfpy", path)
    import yourdfpy

    data = etree.tostring(root)
    logger = logging.getLogger("yourdfpy")
    level = logger.level
    logger.setLevel(logging.CRITICAL)
    try:
        with warnings.catch_warnings():  # its float reading of 1e400 (inf) warns on stderr; the exact reading decides
            warnings.simplefilter("ignore", RuntimeWarning)
            robot = yourdfpy.URDF.load(io.BytesIO(data), build_scene_graph=False, build_collision_scene_graph=False,
                                       load_meshes=False, load_collision_meshes=False).robot
    except Exception as exc:  # noqa: BLE001 - a third-party reader: any failure is the file's, named here
        raise InputError(f"{path}: yourdfpy cannot read it ({type(exc).__name__}: {' '.join(str(exc).split())})") from None
    finally:
        logger.setLevel(level)
    theirs = {j.name: (j.type, j.parent, j.child, j.mimic.joint if j.mimic else None) for j in robot.joints}
    ours = {j.name: (j.type, j.parent, j.child, j.mimic[0] if j.mimic else None) for j in joints.values()}
    if theirs != ours or {l.name for l in robot.links} != set(links):
        raise InputError(f"{path}: yourdfpy reads another structure than symclosure (joints or links differ); "
                         "expected a plain URDF without namespaces or xacro")


# --------------------------------------------------------------------------- the mapping


class _Frames:
    """Zero-configuration poses of every link in the palm frame."""

    def __init__(self, path, links, joints, palm):
        self.path = path
        children = {}
        parent_of = {}
        for j in joints.values():
            if j.child in parent_of:
                raise InputError(f"{path}: link {j.child!r} is the child of joints {parent_of[j.child].name!r} and "
                                 f"{j.name!r}: a closed loop, which URDF cannot hold (model a four-bar transmission "
                                 "in the side file, docs/urdf.rst)")
            parent_of[j.child] = j
            children.setdefault(j.parent, []).append(j)
        roots = [n for n in links if n not in parent_of]
        if not roots:
            raise InputError(f"{path}: every link is the child of a joint: the joints form a cycle "
                             f"({' -> '.join(self._cycle(parent_of))}); a URDF is a tree")
        # a cycle away from the root: links never reached from a root
        reached, stack = set(roots), list(roots)
        while stack:
            for j in children.get(stack.pop(), ()):
                if j.child not in reached:
                    reached.add(j.child)
                    stack.append(j.child)
        if len(reached) != len(links):
            left = [n for n in links if n not in reached]
            raise InputError(f"{path}: links {', '.join(map(repr, left))} form a cycle of joints; a URDF is a tree")
        if len(roots) > 1 and palm is None:
            raise InputError(f"{path}: several root links ({', '.join(map(repr, roots))}); expected one tree "
                             "(or name the palm link in the side file: palm = \"...\")")
        if palm is None:
            palm = roots[0]
        if palm not in links:
            raise InputError(f"{path}: the side file's palm {palm!r} is not a <link> of the file")
        self.parent_of, self.children, self.palm = parent_of, children, palm
        self.order = {name: i for i, name in enumerate(joints)}
        # poses from the palm: up through fixed joints is allowed (a world link), moving joints are not
        link = palm
        while link in parent_of:
            j = parent_of[link]
            if j.type != "fixed":
                raise InputError(f"{path}: the palm {palm!r} is moved by joint {j.name!r}; import the hand alone "
                                 "(a fixed joint above the palm is fine)")
            link = j.parent
        self.root = link
        self.pose = {}
        self._walk(link, sympy.eye(3), sympy.zeros(3, 1))
        R0, o0 = self.pose[palm]
        self.pose = {n: (R0.T * R, R0.T * (o - o0)) for n, (R, o) in self.pose.items()}

    @staticmethod
    def _cycle(parent_of):
        start = next(iter(parent_of))
        seen, link = [], start
        while link not in seen:
            seen.append(link)
            link = parent_of[link].parent
        return list(reversed(seen[seen.index(link):] + [link]))  # parent -> child

    def _walk(self, link, R, o):
        self.pose[link] = (R, o)
        for j in self.children.get(link, ()):
            Rj = R * _rpy_matrix(j.rpy)
            oj = o + R * sympy.Matrix(j.xyz)
            if j.held is not None:  # the joint's motion at its held value (Rodrigues about the unit axis)
                a = sympy.Matrix(j.axis) / sympy.sqrt(sympy.Matrix(j.axis).dot(sympy.Matrix(j.axis)))
                if len(j.held) == 2:
                    c, s = j.held
                    K = sympy.Matrix([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
                    Rj = Rj * (sympy.eye(3) + s * K + (1 - c) * K * K)
                else:
                    oj = oj + Rj * (j.held[0] * a)
            self._walk(j.child, Rj, oj)

    def joint_pose(self, j: _Joint):
        """The joint's frame (= its child's frame at q = 0) and its unit axis, in the palm frame."""
        R, o = self.pose[j.child]
        a = sympy.Matrix(j.axis)
        n2 = a.dot(a)
        if n2 == 0:
            raise InputError(f"{self.path}: joint {j.name!r}: axis 0 0 0; expected a nonzero direction")
        a = a / sympy.sqrt(n2)
        return R, o, (R * a).applyfunc(sympy.radsimp)

    def rigid(self, link) -> list:
        """The link and every link fixed to it below (one body)."""
        out, stack = [], [link]
        while stack:
            n = stack.pop()
            out.append(n)
            stack.extend(j.child for j in self.children.get(n, ()) if j.type == "fixed")
        return out

    def moving_below(self, body) -> list:
        """The moving joints whose parent is in ``body``, in the file's order."""
        found = [j for n in body for j in self.children.get(n, ()) if j.type != "fixed"]
        return sorted(found, key=lambda j: self.order[j.name])


def _angle_text(c, s, where: str) -> str:
    """An exact angle with cosine c and sine s, as the model file writes it."""
    c, s = sympy.radsimp(c), sympy.radsimp(s)
    if _zero(s, where):
        return "0" if _sign(c, where) > 0 else "180 deg"
    if _zero(c, where):
        return "90 deg" if _sign(s, where) > 0 else "-90 deg"
    t = sympy.radsimp(sympy.simplify(s / (1 + c)))
    if t.is_Rational:
        return f"tan_half:{t}"
    theta = sympy.simplify(sympy.atan2(s, c))  # e.g. the decimal rpy angle itself, 1/2 rad
    if sympy.simplify(sympy.cos(theta) - c) == 0 and sympy.simplify(sympy.sin(theta) - s) == 0:
        return _text(theta)
    return f"atan2({_text(s)}, {_text(c)})"


def _euler_zyx(R, where: str) -> dict:
    """Angles z, y, x with R = R_z R_y R_x (docs/models.rst), exact."""
    cb2 = sympy.simplify(R[0, 0] ** 2 + R[1, 0] ** 2)
    out = {}
    if _zero(cb2, where):  # gimbal lock: pitch +-90 deg, yaw 0
        sb = -R[2, 0]
        out["y"] = "90 deg" if _sign(sb, where) > 0 else "-90 deg"
        out["x"] = _angle_text(R[1, 1], -R[1, 2], where)
        return {k: out[k] for k in ("y", "x")}
    cb = sympy.sqrt(cb2)
    z = _angle_text(R[0, 0] / cb, R[1, 0] / cb, where)
    y = _angle_text(cb, -R[2, 0], where)
    x = _angle_text(R[2, 2] / cb, R[2, 1] / cb, where)
    for k, v in (("z", z), ("y", y), ("x", x)):
        if v != "0":
            out[k] = v
    return out


def _check_rotation(R, angles: dict, where: str) -> None:
    from symclosure.model.fingers import rotation

    if not _vzero([sympy.simplify(e) for e in rotation(**angles) - R], where):  # pragma: no cover - a bug
        raise InputError(f"{where}: internal: the written angles {angles} do not give the rotation {R.tolist()}")


def _finger(path, frames: _Frames, first: _Joint, name: str, tip, notes: list, collisions: dict) -> dict:
    """One planar finger from the chain that starts at ``first``."""
    from symclosure.exact.parse import ALLOWED_NAMES

    chain, body = [], None
    j = first
    while True:
        body = frames.rigid(j.child)
        chain.append((j, body))
        nxt = frames.moving_below(body)
        if len(nxt) > 1:
            raise InputError(f"{path}: link {j.child!r} carries moving joints {', '.join(repr(x.name) for x in nxt)}: "
                             "a finger is a serial chain (one moving joint per phalanx)")
        if not nxt:
            break
        j = nxt[0]
    poses = [frames.joint_pose(jj) for jj, _ in chain]
    where = f"{path}: finger {name} (joint {first.name!r})"
    # the finger plane's normal z: the first revolute axis
    z = next((a for (jj, _), (_, _, a) in zip(chain, poses) if jj.type != "prismatic"), None)
    origins = [o for _, o, _ in poses]
    segs = [origins[i + 1] - origins[i] for i in range(len(origins) - 1)]
    # a tip frame: the one link fixed to the last phalanx away from its joint (a common URDF fingertip link)
    last_joint = chain[-1][0]
    tips = [lk for lk in chain[-1][1] if lk != last_joint.child
            and not _vzero(frames.pose[lk][1] - origins[-1], where)]
    tip_seg = frames.pose[tips[0]][1] - origins[-1] if len(tips) == 1 else None
    x = next((d / _norm(d) for d in segs + ([tip_seg] if tip_seg is not None else [])
              if not _vzero(d, where)), None)
    if x is None:
        x = next((a for (jj, _), (_, _, a) in zip(chain, poses) if jj.type == "prismatic"), None)
    if z is None:
        palm_axes = (sympy.Matrix([0, 0, 1]), sympy.Matrix([1, 0, 0]), sympy.Matrix([0, 1, 0]))
        z = next((e for e in palm_axes if _zero(e.dot(x), where)), None)
        if z is None:
            raise InputError(f"{where}: a prismatic finger whose axis is perpendicular to no palm axis; "
                             "expected an axis in a palm coordinate plane")
    if x is None:  # one revolute joint, no next joint: the phalanx link's own x axis
        R1 = poses[0][0]
        x = R1 * sympy.Matrix([1, 0, 0])
    if not _zero(x.dot(z), where):
        raise InputError(f"{where}: the finger's direction {_vec(x)} at q = 0 is not perpendicular to its joint "
                         f"axis {_vec(z)}; expected a planar finger (eq. 11-16)")
    y = z.cross(x)
    Rb = sympy.Matrix.hstack(x, y, z).applyfunc(sympy.radsimp)
    joints, lengths = [], []
    for i, ((jj, body), (Rj, oj, a)) in enumerate(zip(chain, poses)):
        jw = f"{path}: joint {jj.name!r}"
        if not jj.name.isidentifier() or jj.name in _POSE_NAMES or jj.name in ALLOWED_NAMES:
            raise InputError(f"{jw}: the name is a coordinate of the model; expected an identifier such as "
                             "theta_1_1 that is neither an object pose coordinate nor a name of exact expressions "
                             "(pi, E, sqrt, sin, ...)")
        if jj.type == "prismatic":
            if _vzero(a - x, jw):
                joints.append({"name": jj.name, "kind": "prismatic", "axis": "x"})
            elif _vzero(a - y, jw):
                joints.append({"name": jj.name, "kind": "prismatic", "axis": "y"})
            else:
                raise InputError(f"{jw}: slides along {_vec(a)}; a prismatic joint of finger {name} slides along its "
                                 f"+x {_vec(x)} or +y {_vec(y)} (reverse the axis, or the finger's direction)")
        else:
            if _vzero(a + z, jw):
                raise InputError(f"{jw}: axis {_vec(a)} is opposite to the finger's first axis {_vec(z)}; "
                                 "expected parallel axes of the same sense (flip the axis and the joint's sign)")
            if not _vzero(a - z, jw):
                raise InputError(f"{jw}: axis {_vec(a)} is not parallel to the finger's first axis {_vec(z)}; "
                                 "expected a planar finger (eq. 11-16)")
            joints.append(jj.name)
        # a straight finger at q = 0: the child frames differ by a rotation about z at most; lengths along x
        if i + 1 < len(chain):
            d = segs[i]
            L = sympy.radsimp(d.dot(x))
            if L.has(sympy.sin, sympy.cos):  # rpy angles: |R d| = |d|, found by trigsimp
                L = sympy.trigsimp(_norm(d))
            if not _vzero(d - L * x, jw) or _sign(L, jw) < 0:
                raise InputError(f"{path}: joint {chain[i + 1][0].name!r}: origin {_vec(origins[i + 1])} is not on "
                                 f"the finger's line from {jj.name!r} (direction {_vec(x)}) at q = 0; expected a "
                                 "straight planar finger at the zero configuration")
            lengths.append(L)
    pads, ends = [], []
    for i, ((jj, body), (Rj, oj, a)) in enumerate(zip(chain, poses)):
        used = set()
        for lk in body:
            for c in collisions.get(lk, ()):
                pad = _pad(path, frames, c, Rb, oj, i + 1, notes)
                if pad is None:
                    continue
                pname = pad["name"]
                if pname in used or any(p["name"] == pname for p in pads):
                    raise InputError(f"{path}: link {c.link!r}: collision {c.index}: pad name {pname!r} repeats "
                                     f"on finger {name}; name the <collision> elements apart")
                used.add(pname)
                pads.append(pad)
                if i + 1 == len(chain):
                    ends.append(pad.pop("_end"))
                else:
                    pad.pop("_end")
    if tip is None and tip_seg is not None:  # the last phalanx ends at its tip link, if that is on its line
        along = sympy.radsimp(tip_seg.dot(x))
        if _vzero(tip_seg - along * x, where) and _sign(along, where) >= 0:
            tip = along
        else:
            notes.append(f"{path}: link {tips[0]!r}, fixed to the last phalanx of finger {name}, is not on its line "
                         f"from {last_joint.name!r} (at {_vec(origins[-1] + tip_seg)}): not taken as the fingertip")
    if tip is None:  # the last phalanx ends where its farthest pad does
        tip = sympy.Integer(0)
        for e in ends:
            if _sign(e - tip, where) > 0:
                tip = e
    lengths.append(tip)
    for p in pads:
        ph = p["phalanx"]
        L = lengths[ph - 1]
        xs = [p["from"][0], p["to"][0]] if p["kind"] == "flat" else [p["center"][0]]
        for xv in xs:
            if _sign(sympy.sympify(xv), where) < 0 or _sign(sympy.sympify(xv) - L, where) > 0:
                raise InputError(f"{path}: collision {p['name']!r} on phalanx {ph} of finger {name}: x = {xv} is "
                                 f"outside the phalanx (0 <= x <= {L}); expected a pad on the phalanx")
    for p in pads:
        for k in ("from", "to", "center"):
            if k in p:
                p[k] = [_text(v) for v in p[k]]
        if "radius" in p:
            p["radius"] = _text(p["radius"])
    angles = _euler_zyx(Rb, where)
    _check_rotation(Rb, angles, where)
    out = {"name": name, "joints": joints, "lengths": [_text(v) for v in lengths],
           "base": {"position": [_text(v) for v in origins[0]], "rotation": angles}}
    if pads:
        out["pads"] = pads
    return out


def _norm(d) -> sympy.Expr:
    """The exact length of a vector; trigsimp finds that a rotation keeps it (rpy angles)."""
    n2 = d.dot(d)
    return sympy.sqrt(sympy.trigsimp(n2) if n2.has(sympy.sin, sympy.cos) else n2)


def _vec(v) -> str:
    """A vector in a message, each component clipped."""
    return "(" + ", ".join(_shown(e, 60) for e in v) + ")"


def _pad(path, frames: _Frames, c: _Collision, Rb, oj, phalanx: int, notes: list):
    """A collision on a phalanx as a pad in the phalanx frame (docs/geometry.rst), or None for a mesh."""
    where = f"{path}: link {c.link!r}: collision {c.index}"
    if c.kind == "mesh":
        notes.append(f"{where}: a mesh, skipped (only boxes, cylinders and spheres become pads)")
        return None
    name = c.name if c.name is not None else f"{c.link}_{c.index}"
    if not name.isidentifier():
        if c.name is not None:
            raise InputError(f"{where}: name {c.name!r} is not a pad name; expected letters, digits and _")
        name = f"pad_{phalanx}_{c.index}"
    RL, oL = frames.pose[c.link]
    Rc = RL * _rpy_matrix(c.rpy)
    pc = Rb.T * (oL + RL * sympy.Matrix(c.xyz) - oj)
    pc = pc.applyfunc(sympy.radsimp)
    local = (Rb.T * Rc).applyfunc(sympy.radsimp)
    if not _zero(pc[2], where):
        raise InputError(f"{where}: its centre is {_shown(pc[2])} off the finger's plane; expected a pad centred in "
                         "the plane (z = 0 in the phalanx frame)")
    pad = {"name": name, "phalanx": phalanx}
    if c.kind == "sphere":
        r = c.dims["radius"]
        pad.update(kind="rounded", center=[pc[0], pc[1]], radius=r, _end=pc[0] + r)
    elif c.kind == "cylinder":
        if not _vzero(local * sympy.Matrix([0, 0, 1]) - sympy.Matrix([0, 0, 1]), where) and not _vzero(
                local * sympy.Matrix([0, 0, 1]) + sympy.Matrix([0, 0, 1]), where):
            raise InputError(f"{where}: a cylinder whose axis is not the finger plane's normal; expected its z axis "
                             "along the joint axis (a disc in the plane: a rounded pad)")
        r = c.dims["radius"]
        pad.update(kind="rounded", center=[pc[0], pc[1]], radius=r, _end=pc[0] + r)
    else:  # box: its edges along the phalanx's axes; its +y face (towards the object, y_{i,k}) is the flat pad
        size = []
        for k in range(3):  # row k: phalanx axis k in the box's axes, a signed unit vector
            hits = [m for m in range(3) if not _zero(local[k, m], where)]
            if len(hits) != 1 or not _zero(local[k, hits[0]] ** 2 - 1, where):
                raise InputError(f"{where}: a box whose edges are not along the phalanx's axes; expected an "
                                 "origin rpy that aligns it (its +y face in the phalanx frame becomes the flat pad)")
            size.append(c.dims["size"][hits[0]])
        sx, sy, _ = size
        top = pc[1] + sy / 2
        pad.update(kind="flat", **{"from": [pc[0] - sx / 2, top], "to": [pc[0] + sx / 2, top]}, _end=pc[0] + sx / 2)
    return pad


# --------------------------------------------------------------------------- side file and flags


def parse_mechanism(text: str) -> dict:
    """``--mechanism NODE=KIND:DIRECTION`` as a unidirectional entry (eq. 4, 24: delta = +-1).

    >>> parse_mechanism("theta_1_1=wheel and worm drive:+1")
    {'name': 'wheel and worm drive at theta_1_1', 'at': 'theta_1_1', 'kind': 'wheel and worm drive', 'direction': 1}
    >>> parse_mechanism("a_1=worm")
    Traceback (most recent call last):
      ...
    symclosure.errors.InputError: --mechanism 'a_1=worm': expected NODE=KIND:DIRECTION, e.g. theta_1_1=worm:+1 (DIRECTION +1 or -1)
    """
    node, eq, rest = str(text).partition("=")
    kind, colon, direction = rest.rpartition(":")
    node, kind, direction = node.strip(), kind.strip(), direction.strip()
    if not eq or not colon or not node.isidentifier() or not kind or direction not in ("1", "+1", "-1"):
        raise InputError(f"--mechanism {text!r}: expected NODE=KIND:DIRECTION, e.g. theta_1_1=worm:+1 "
                         "(DIRECTION +1 or -1)")
    return {"name": f"{kind} at {node}", "at": node, "kind": kind, "direction": int(direction)}


def _side(side, where: str) -> dict:
    if side is None:
        return {}
    if not isinstance(side, dict):
        raise InputError(f"{where}: expected a TOML table")
    unknown = sorted(set(side) - set(SIDE_KEYS))
    if unknown:
        raise InputError(f"{where}: unknown key {unknown[0]!r}; expected one of {', '.join(SIDE_KEYS)} "
                         "(fingers and joints come from the URDF)")
    for k in ("model", "object", "definitions", "transmission", "configuration", "hold", "angles"):
        if k in side and not isinstance(side[k], dict):
            raise InputError(f"{where}: {k}: expected a table")
    for k in ("contacts", "fingers"):
        if k in side and not (isinstance(side[k], list) and all(isinstance(x, dict) for x in side[k])):
            raise InputError(f"{where}: {k}: expected an array of tables ([[{k}]])")
    if "palm" in side and not isinstance(side["palm"], str):
        raise InputError(f"{where}: palm: expected the name of the palm's <link>")
    tr = side.get("transmission", {})
    for k, v in tr.items():
        if not (isinstance(v, list) and all(isinstance(x, dict) for x in v)):
            raise InputError(f"{where}: transmission.{k}: expected an array of tables ([[transmission.{k}]])")
    return side


def urdf_to_model(text: str, path: str, side: dict | None = None, mechanisms=(), side_path: str = "side file"):
    """The model file's data (a dict in the schema of docs/models.rst) and notes, from URDF text.

    ``side`` is the parsed side file (its ``[object]``, ``[[contacts]]``,
    ``[configuration]``, ``[transmission]`` ... are copied; ``palm`` names the
    palm link; ``[[fingers]]`` entries ``{ joint, name, tip }`` name the finger
    that starts at ``joint`` and give its last phalanx's length).
    ``mechanisms`` are ``--mechanism`` texts (:func:`parse_mechanism`).
    """
    side = _side(side, side_path)
    angles = _angles(side.get("angles", {}), side_path)
    used: set = set()
    robot, links, joints, collisions, transmissions = _read(text, path, angles, used)
    notes: list[str] = [f"{path}: rpy {t} read as the exact angle {side['angles'][t]} (the side file's angles)"
                        for t in angles if t in used]
    notes += [f"{side_path}: angles: {t!r} does not occur in an rpy of {path}; unused" for t in angles if t not in used]
    joints = _hold(joints, side.get("hold", {}), transmissions, side_path, path)
    frames = _Frames(path, links, joints, side.get("palm"))
    names, tips = {}, {}
    for i, f in enumerate(side.get("fingers", [])):
        fw = f"{side_path}: fingers[{i}]"
        unknown = sorted(set(f) - {"joint", "name", "tip"})
        if unknown or "joint" not in f:
            raise InputError(f"{fw}: expected {{ joint = FIRST JOINT, name = NAME, tip = LENGTH }}"
                             + (f"; unknown key {unknown[0]!r}" if unknown else "; missing key 'joint'"))
        if f["joint"] not in joints:
            raise InputError(f"{fw}.joint: {f['joint']!r} is not a <joint> of {path}")
        if "name" in f:
            if not isinstance(f["name"], str) or not f["name"].isidentifier():
                raise InputError(f"{fw}.name: {f['name']!r}; expected a finger name such as 'thumb'")
            names[f["joint"]] = f["name"]
        if "tip" in f:
            from symclosure.model.quantities import exact_expr

            v = f["tip"]
            if isinstance(v, bool) or not isinstance(v, (int, str, decimal.Decimal)):
                raise InputError(f"{fw}.tip: expected an exact length such as 2 or \"3/2\"")
            tips[f["joint"]] = exact_expr(str(v) if isinstance(v, decimal.Decimal) else v, f"{fw}.tip")
    firsts = frames.moving_below(frames.rigid(frames.palm))
    if not firsts:
        raise InputError(f"{path}: no moving joint on the palm {frames.palm!r}; expected fingers (revolute or "
                         "prismatic joints)")
    obj_link = side.get("object", {}).get("link")
    for lk in frames.rigid(frames.palm):
        if collisions.get(lk) and lk != obj_link:
            notes.append(f"{path}: link {lk!r}: {len(collisions[lk])} collision(s) on the palm, not used (a palm "
                         "contact is given in the side file by its point and normal)")
    fingers = []
    for i, j in enumerate(firsts):
        _log.info("%s: finger %s from joint %s", path, names.get(j.name, f"f{i + 1}"), j.name)
        fingers.append(_finger(path, frames, j, names.get(j.name, f"f{i + 1}"), tips.get(j.name), notes, collisions))
    unused = set(names) | set(tips)
    unused -= {j.name for j in firsts}
    if unused:
        raise InputError(f"{side_path}: fingers: joint {sorted(unused)[0]!r} does not start a finger; the fingers "
                         f"start at {', '.join(repr(j.name) for j in firsts)}")
    in_fingers = {(j if isinstance(j, str) else j["name"]) for f in fingers for j in f["joints"]}
    for j in joints.values():
        if j.type != "fixed" and j.name not in in_fingers:
            raise InputError(f"{path}: joint {j.name!r} is not on a finger of the palm {frames.palm!r}; import the "
                             "hand alone, or hold the joint in the side file (hold = {{ NAME = VALUE }})")

    # transmission: mimic couplings, URDF transmissions, then the side file's elements and the flags
    tr_side = side.get("transmission", {})
    members, actuators, links_out = [], [], []
    for j in joints.values():
        if j.mimic:
            a, m, c = j.mimic
            mname = f"mimic_{j.name}"
            members.append({"name": mname, "control": "locked"})
            links_out.append({"from": mname, "to": j.name, "kind": "ratio", "ratio": "1"})
            links_out.append({"from": mname, "to": a, "kind": "ratio", "ratio": _text(-m)})
            if c != 0:
                notes.append(f"{path}: joint {j.name!r}: mimic offset {c} (a position; the velocity coupling "
                             f"q_{j.name}' = {m} q_{a}' does not depend on it)")
    seen = {}
    for act, jl, where in transmissions:
        if not act.isidentifier():
            raise InputError(f"{where}: actuator {act!r}: expected a name of letters, digits and _")
        if act not in seen:
            seen[act] = True
            actuators.append({"name": act})
        for jn, r in jl:
            links_out.append({"from": act, "to": jn, "kind": "ratio", "ratio": _text(r)})
    side_names = {m.get("name") for k in ("actuators", "members") for m in tr_side.get(k, [])}
    actuators = [a for a in actuators if a["name"] not in side_names]
    members = [m for m in members if m["name"] not in side_names]
    tr = {}
    for k, derived in (("actuators", actuators), ("members", members), ("links", links_out)):
        v = list(tr_side.get(k, [])) + derived
        if v:
            tr[k] = v
    for k, v in tr_side.items():
        if k not in tr and v:
            tr[k] = list(v)
    uni = list(tr_side.get("unidirectional", [])) + [parse_mechanism(m) for m in mechanisms]
    if uni:
        tr["unidirectional"] = uni

    data = {}
    meta = dict(side.get("model", {}))
    meta.setdefault("name", robot or "URDF hand")
    meta.setdefault("source", f"imported from {path} by symclosure import-urdf")
    data["model"] = meta
    if "object" not in side or "contacts" not in side:
        raise InputError(f"{path}: a model needs the grasp's [object] and [[contacts]], which a URDF does not hold; "
                         "give them in a side file (--side FILE.toml, docs/urdf.rst)")
    data["object"] = _object(side["object"], frames, collisions, path, side_path)
    if "definitions" in side:
        data["definitions"] = side["definitions"]
    data["fingers"] = fingers
    data["contacts"] = side["contacts"]
    if tr:
        data["transmission"] = tr
    if "configuration" in side:
        data["configuration"] = side["configuration"]
        _check_mimic_positions(joints, side["configuration"], side_path)
    return data, notes


def _object(table: dict, frames: _Frames, collisions: dict, path: str, where: str) -> dict:
    """The side file's ``[object]``; with ``link = "NAME"``, its shape is that link's collision (palm frame)."""
    if "link" not in table:
        return table
    out = {k: v for k, v in table.items() if k != "link"}
    name = table["link"]
    ow = f"{where}: object.link"
    if "shape" in table:
        raise InputError(f"{ow}: give the object's shape or its link, not both")
    if not isinstance(name, str) or name not in frames.pose:
        raise InputError(f"{ow}: {name!r} is not a <link> of {path} in the palm's tree")
    if name not in frames.rigid(frames.palm):
        raise InputError(f"{ow}: link {name!r} is not fixed to the palm {frames.palm!r}; the object's shape is "
                         "given at its zero pose, rigidly placed in the palm frame")
    cs = collisions.get(name, [])
    if len(cs) != 1 or cs[0].kind == "mesh":
        raise InputError(f"{ow}: link {name!r} has {len(cs)} collision(s); expected one box, cylinder or sphere")
    c = cs[0]
    cw = f"{path}: link {name!r}: collision 1"
    RL, oL = frames.pose[name]
    Rc = (RL * _rpy_matrix(c.rpy)).applyfunc(sympy.radsimp)
    center = [_text(sympy.radsimp(v)) for v in oL + RL * sympy.Matrix(c.xyz)]
    if c.kind == "sphere":
        out["shape"] = {"kind": "sphere", "radius": _text(c.dims["radius"]), "center": center}
    elif c.kind == "cylinder":
        if not _vzero(Rc * sympy.Matrix([0, 0, 1]) - sympy.Matrix([0, 0, 1]), cw) and not _vzero(
                Rc * sympy.Matrix([0, 0, 1]) + sympy.Matrix([0, 0, 1]), cw):
            raise InputError(f"{cw}: the object's cylinder has its axis along the palm's z in symclosure; "
                             "expected a collision origin that aligns it")
        out["shape"] = {"kind": "cylinder", "radius": _text(c.dims["radius"]), "height": _text(c.dims["length"]),
                        "center": center}
    else:
        size = []
        for k in range(3):  # palm axis k in the box's axes: a signed unit vector
            hits = [m for m in range(3) if not _zero(Rc[k, m], cw)]
            if len(hits) != 1:
                raise InputError(f"{cw}: the object's box is axis-aligned in symclosure; expected its edges along "
                                 "the palm's axes")
            size.append(_text(c.dims["size"][hits[0]]))
        out["shape"] = {"kind": "box", "size": size, "center": center}
    return out


def _angles(table: dict, where: str) -> dict:
    """The side file's ``angles = { "1.5708" = "90 deg" }``: decimal rpy texts declared to mean exact angles."""
    from symclosure.model.quantities import angle

    out = {}
    for text, value in table.items():
        aw = f"{where}: angles.{_key(text)}"
        if not _DECIMAL.match(text):
            raise InputError(f"{aw}: the key is the decimal text of an rpy angle as the URDF writes it, e.g. "
                             "\"1.5708\"")
        if isinstance(value, bool) or not isinstance(value, str):
            raise InputError(f"{aw}: expected an exact angle such as \"90 deg\", \"pi/2\" or \"tan_half:1/2\"")
        out[text] = angle(value, aw)
    return out


def _hold(joints: dict, hold: dict, transmissions, where: str, path: str) -> dict:
    """The side file's ``hold = { JOINT = VALUE }``: moving joints made rigid at an exact value (a spread joint)."""
    from dataclasses import replace

    from symclosure.model.quantities import angle, cos_sin, exact_expr

    if not hold:
        return joints
    out, values = dict(joints), {}
    for name, value in hold.items():
        hw = f"{where}: hold.{name}"
        if name not in joints or joints[name].type == "fixed":
            raise InputError(f"{hw}: not a moving <joint> of {path}")
        value = str(value) if isinstance(value, decimal.Decimal) else value
        if isinstance(value, bool) or not isinstance(value, (int, str)):
            raise InputError(f"{hw}: expected an exact value such as \"0\", \"30 deg\" or \"1/2\"")
        j = joints[name]
        if j.type == "prismatic":
            q = exact_expr(value, hw)
            held = (q,)
        else:
            a = angle(value, hw)
            q = a.expr if hasattr(a, "tan_half") else a
            held = tuple(sympy.sympify(v) for v in cos_sin(a))
        out[name] = replace(j, type="fixed", held=held)
        values[name] = q
    for j in list(out.values()):
        if j.mimic and (j.name in hold) != (j.mimic[0] in hold):
            raise InputError(f"{where}: hold: joint {j.name!r} mimics {j.mimic[0]!r}; hold both or neither "
                             "(a held joint is not a coordinate of M)")
        if j.mimic and j.name in hold:  # both held: the values must satisfy the mimic, and no coupling is left
            a, m, c = j.mimic
            if not _zero(values[j.name] - m * values[a] - c, f"{where}: hold"):
                raise InputError(f"{where}: hold: {j.name} = {_shown(str(hold[j.name]))} but the URDF's mimic needs "
                                 f"{j.name} = {_shown(m, 40)}*{a} + {_shown(c, 40)} = {_shown(m * values[a] + c)}")
            out[j.name] = replace(j, mimic=None)
    for act, jl, tw in transmissions:
        for jn, _ in jl:
            if jn in hold:
                raise InputError(f"{tw}: joint {jn!r} is held by {where}; a transmission drives moving joints")
    return out


def _check_mimic_positions(joints: dict, conf: dict, where: str) -> None:
    """A configuration that gives both joints of a mimic must satisfy :math:`q_B = m q_A + c`, exactly."""
    from symclosure.model.quantities import angle

    for j in joints.values():
        if j.mimic and j.name in conf and j.mimic[0] in conf:
            a, m, c = j.mimic

            def value(n):
                v = conf[n]
                v = str(v) if isinstance(v, decimal.Decimal) else v
                if isinstance(v, bool) or not isinstance(v, (int, str)):
                    raise InputError(f"{where}: configuration.{n}: expected an exact value")
                q = angle(v, f"{where}: configuration.{n}")
                return q.expr if hasattr(q, "tan_half") else q

            gap = value(j.name) - m * value(a) - c
            if not _zero(gap, f"{where}: configuration"):
                raise InputError(f"{where}: configuration: {j.name} = {_shown(str(conf[j.name]))} but the URDF's "
                                 f"mimic needs {j.name} = {_shown(m, 40)}*{a} + {_shown(c, 40)} = "
                                 f"{_shown(m * value(a) + c)}")


# --------------------------------------------------------------------------- TOML text


def _key(k: str) -> str:
    return k if re.fullmatch(r"[A-Za-z0-9_-]+", k) else _string(k)


def _string(s: str) -> str:
    out = ['"']
    for ch in s:
        if ch in '"\\':
            out.append("\\" + ch)
        elif ord(ch) < 0x20 or ord(ch) == 0x7F:
            out.append(f"\\u{ord(ch):04x}")
        else:
            out.append(ch)
    return "".join(out) + '"'


def _value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, str):
        return _string(v)
    if isinstance(v, decimal.Decimal):  # the side file's decimal text, read exactly (and bounded) by the model reader
        return _string(str(v))
    if isinstance(v, (Fraction, sympy.Basic)):
        return _string(_text(v))
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{_key(k)} = {_value(x)}" for k, x in v.items()) + " }" if v else "{}"
    raise TypeError(f"cannot write {type(v).__name__} to TOML")  # pragma: no cover - the mapping writes none


def model_toml(data: dict, header: str = "", notes=()) -> str:
    """The model file's text for ``data`` (top-level tables and arrays of tables, values inline).

    >>> print(model_toml({"model": {"name": "h"}, "fingers": [{"name": "f1", "joints": ["a"]}]}))
    [model]
    name = "h"
    <BLANKLINE>
    [[fingers]]
    name = "f1"
    joints = ["a"]
    <BLANKLINE>
    """
    def comment(text: str) -> str:  # a file name with a newline or a control character stays in its comment
        return "".join(ch if ch.isprintable() else " " for ch in text)

    lines = [f"# {comment(h)}" for h in header.splitlines()] + [f"# note: {comment(n)}" for n in notes]
    if lines:
        lines.append("")

    def table(head: str, t: dict):
        lines.append(head)
        lines.extend(f"{_key(k)} = {_value(v)}" for k, v in t.items())
        lines.append("")

    for k, v in data.items():
        if k == "transmission":
            for sub, items in v.items():
                for item in items:
                    table(f"[[transmission.{_key(sub)}]]", item)
        elif isinstance(v, list):
            for item in v:
                table(f"[[{_key(k)}]]", item)
        else:
            table(f"[{_key(k)}]", v)
    return "\n".join(lines)


def import_urdf(urdf_path, side_path=None, mechanisms=(), output: str | None = None):
    """Read a URDF (and a side file) and return ``(toml_text, model, notes)``; the text is proved to load.

    The model is loaded back with :func:`symclosure.model.modelfile.loads`, so
    every check of a model file holds for the imported one; its errors name
    the URDF and the side file.
    """
    from symclosure.files import parse_toml, read_text
    from symclosure.model.modelfile import loads

    text = read_text(urdf_path, "a URDF file (.urdf)")
    side = None
    if side_path is not None:
        stext = read_text(side_path, "a TOML side file")
        side = parse_toml(stext, side_path, parse_float=decimal.Decimal)
    data, notes = urdf_to_model(text, str(urdf_path), side, mechanisms, str(side_path or "side file"))
    sources = f"{urdf_path}" + (f" and {side_path}" if side_path else "")
    header = (f"Generated by symclosure import-urdf from {sources} (docs/urdf.rst).\n"
              "Every number is exact: the URDF's decimal text (and its rpy angles, in radians) read as fractions.")
    toml_text = model_toml(data, header, notes)
    label = f"{sources} (imported)"
    _log.info("%s: loading the written model back (the model file's checks)", label)
    try:
        model = loads(toml_text, output or label)
    except InputError as exc:
        msg = str(exc)
        prefix = f"{output or label}: "
        raise InputError(f"{label}: {msg[len(prefix):] if msg.startswith(prefix) else msg}") from None
    return toml_text, model, notes
