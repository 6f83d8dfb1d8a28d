r"""The transmission: a networkx graph from actuators to joints, the rows of K, the hand's class.

Nodes are the joints of the fingers, the actuators and the intermediate members
(shafts, differential outputs, actuation bars). An edge ``u -> v`` carries the
velocity relation of one transmission element, written from the joint side:
:math:`\dot q_u \mathrel{+}= \rho_{uv}\, \dot q_v`. So

* a gear, a worm drive, a lead screw or a pulley pair is one edge whose ratio
  :math:`\rho` is the input velocity per unit output velocity;
* a differential (eq. 2, :math:`\dot\theta_a + \sum_i \dot\theta^a_i / r^a_i = 0`)
  is a node with several out-edges of ratios :math:`-1/r^a_i`;
* a four-bar or pulley/tendon finger (eq. 31, 32) is a node with one out-edge per
  joint of the finger, whose ratios are the row :math:`c` of
  :func:`symclosure.model.fourbar.actuation_row` (:math:`\dot\theta_a = c\,\dot\theta`);
* a member may instead be given by its position as a function of the joints
  (a cable length, say); its row is then the gradient (e.g. Fig. 3d, eq. 44-45);
* a compliant element (eq. 3) imposes no kinematic constraint: the velocity of
  its input is independent of the joints, and so is every member upstream.

The velocity row of a node is composed along its paths to the joints (the sum
over paths of the product of the ratios), so a unidirectional mechanism placed
at a node (finger input, phalanx, actuator, between fingers) gives the row
:math:`\delta\, \mathrm{row}(\text{node})` of :math:`\mathbf K` (eq. 24, 26-27),
and a free-wheel between two members :math:`\delta(\mathrm{row(out)} -
\mathrm{row(in)})` (eq. 25). A position-controlled (``locked``) actuator is the
equality :math:`\mathrm{row}\,\dot\theta = 0`, written as two opposite rows.

>>> import sympy
>>> from symclosure.model.fingers import Finger, Joint
>>> jaws = (Finger("j1", (Joint("x_1", "prismatic"),), (0,)), Finger("j2", (Joint("x_2", "prismatic"),), (0,)))
>>> t = Transmission(members=(Member("m"),), links=(Link("m", "x_1", 1), Link("m", "x_2", -1)),
...                  unidirectional=(Unidirectional("tendon", "m", 1),))
>>> G = transmission_graph(t, jaws)
>>> velocity_row(G, "m")
Matrix([[1, -1]])
>>> hand_class(G)
HandClass(differential=True, compliant=False, self_locking=True)
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping

import networkx as nx
import sympy

from symclosure.errors import InputError
from symclosure.model.quantities import exact_expr

__all__ = [
    "LINK_KINDS",
    "UNIDIRECTIONAL_KINDS",
    "FingerDrive",
    "HandClass",
    "Link",
    "Member",
    "Transmission",
    "Unidirectional",
    "hand_class",
    "is_unidirectional_kind",
    "lock_rows",
    "transmission_graph",
    "unidirectional_matrix",
    "velocity_row",
]

#: Kinds of single transmission edges (all carry a ratio but "compliant").
LINK_KINDS = ("ratio", "gear", "worm", "lead_screw", "pulley", "tendon", "rack", "differential", "compliant")
#: Kinds of unidirectional mechanism (§III.B.2: anti-return, Fig. 5, or non-backdrivable, Fig. 6); each gives one
#: row of K (eq. 26) whatever its kind, which only names it. Compared ignoring case, ``_`` and repeated spaces.
UNIDIRECTIONAL_KINDS = (
    "unidirectional", "unidirectional actuator", "non-backdrivable", "anti-return", "self-locking",
    # non-backdrivable (Fig. 6)
    "wheel and worm drive", "worm drive", "worm", "rack and worm drive", "lead screw and nut", "lead screw",
    "triangular wedge", "brake", "self-locking gear",
    # anti-return (Fig. 5)
    "ratchet", "pawl and ratchet", "freewheel", "one-way clutch", "one-way bearing", "sprag clutch", "roller clutch",
    "wrap spring", "bracing", "sliding gear", "anti-return valve", "non-return valve", "check valve",
)
_CONTROLS = ("free", "locked")


@dataclass(frozen=True)
class Member:
    """An actuator or an intermediate member of the transmission.

    Parameters
    ----------
    name : str
    kind : {"actuator", "member"}
    control : {"free", "locked"}
        ``"locked"``: position-controlled and infinitely rigid (Fig. 3a): its
        velocity is zero, a bilateral constraint. ``"free"``: no constraint of
        its own (a backdrivable, torque-controlled or differential input).
    position : exact expression, optional
        Its position as a function of the joint coordinates; then it has no
        out-edges and its velocity row is the gradient.
    """

    name: str
    kind: str = "actuator"
    control: str = "free"
    position: object = None

    def __post_init__(self):
        if not isinstance(self.name, str) or not self.name.isidentifier():
            raise InputError(f"transmission member {self.name!r}: the name must be an identifier")
        if self.kind not in ("actuator", "member"):
            raise InputError(f"transmission member {self.name}: kind {self.kind!r}; expected 'actuator' or 'member'")
        if self.control not in _CONTROLS:
            raise InputError(f"transmission member {self.name}: control {self.control!r}; expected 'free' or 'locked'")
        if self.position is not None:
            object.__setattr__(self, "position", exact_expr(self.position, f"transmission member {self.name}: position"))


@dataclass(frozen=True)
class Link:
    r"""One transmission element: :math:`\dot q_{source} \mathrel{+}= \rho\, \dot q_{target}`."""

    source: str
    target: str
    ratio: object = 1
    kind: str = "ratio"

    def __post_init__(self):
        where = f"transmission link {self.source} -> {self.target}"
        if self.kind not in LINK_KINDS:
            raise InputError(f"{where}: kind {self.kind!r}; expected one of {', '.join(LINK_KINDS)}")
        if self.source == self.target:
            raise InputError(f"{where}: a link joins two different members")
        if self.kind == "compliant":
            object.__setattr__(self, "ratio", None)
        else:
            r = exact_expr(self.ratio, f"{where}: ratio")
            if r == 0:
                raise InputError(f"{where}: ratio 0; expected a nonzero ratio (leave the link out instead)")
            object.__setattr__(self, "ratio", r)


@dataclass(frozen=True)
class FingerDrive:
    r"""A four-bar (Fig. 7a, eq. 31) or pulley/tendon (Fig. 7b, eq. 32) drive of a whole finger.

    Its ratios are the row :math:`c` with :math:`\dot\theta_a = c\,\dot\theta_k`,
    derived in :mod:`symclosure.model.fourbar` / :mod:`symclosure.model.tendon`.

    Parameters
    ----------
    source : str
        The input member (the actuation bar :math:`a_{1,k}`).
    finger : str
    kind : {"four_bar", "tendon"}
    model : object
        The finger transmission model of that module (a ``FourBarFinger``...).
    coordinates : mapping
        Names of that model's extra coordinates (e.g. ``{"psi_1": "psi_1_f1"}``)
        in the configuration of the hand.
    assembly : tuple of +-1
        Four-bar drives: the branch of every stage (:func:`symclosure.model.loops.assembly_of`);
        with it the crank angles are solved from the joints (:mod:`symclosure.model.loops`).
    """

    source: str
    finger: str
    kind: str
    model: object
    coordinates: Mapping = field(default_factory=dict)
    assembly: tuple = ()

    def __post_init__(self):
        if self.kind not in ("four_bar", "tendon"):
            raise InputError(f"finger drive of {self.finger}: kind {self.kind!r}; expected 'four_bar' or 'tendon'")
        object.__setattr__(self, "coordinates", dict(self.coordinates))


@dataclass(frozen=True)
class Unidirectional:
    r"""A unidirectional mechanism: :math:`\delta\,\dot q_{at} \ge 0` (eq. 24, 27) or,
    with ``relative_to``, :math:`\delta(\dot q_{at} - \dot q_{relative\_to}) \ge 0` (eq. 25)."""

    name: str
    at: str
    direction: int = 1
    relative_to: str | None = None
    kind: str = "unidirectional"

    def __post_init__(self):
        if isinstance(self.direction, bool) or self.direction not in (1, -1):
            raise InputError(f"unidirectional {self.name}: direction {self.direction!r}; expected 1 or -1")
        if self.relative_to == self.at:
            raise InputError(f"unidirectional {self.name}: relative_to is the member itself ({self.at})")


@dataclass(frozen=True)
class Transmission:
    """All transmission elements of a hand."""

    members: tuple = ()
    links: tuple = ()
    drives: tuple = ()
    unidirectional: tuple = ()

    def __post_init__(self):
        for name in ("members", "links", "drives", "unidirectional"):
            object.__setattr__(self, name, tuple(getattr(self, name)))
        for i, u in enumerate(self.unidirectional):
            if not is_unidirectional_kind(u.kind):
                raise InputError(f"transmission.unidirectional[{i}] ({u.name}): kind {u.kind!r} is not a known "
                                 f"unidirectional mechanism; expected one of {', '.join(UNIDIRECTIONAL_KINDS)}")


def is_unidirectional_kind(kind) -> bool:
    """Whether ``kind`` names a unidirectional mechanism of :data:`UNIDIRECTIONAL_KINDS` (case, ``_`` and spaces aside).

    >>> is_unidirectional_kind("Wheel and worm drive"), is_unidirectional_kind("one_way clutch")
    (True, False)
    >>> is_unidirectional_kind("one-way  clutch"), is_unidirectional_kind("banana")
    (True, False)
    """
    return isinstance(kind, str) and " ".join(kind.replace("_", " ").lower().split()) in UNIDIRECTIONAL_KINDS


@dataclass(frozen=True)
class HandClass:
    """The classes of §II.A.2 that a hand belongs to (possibly several, or none)."""

    differential: bool
    compliant: bool
    self_locking: bool

    def __str__(self) -> str:
        names = [n.replace("_", "-") for n in ("differential", "compliant", "self_locking") if getattr(self, n)]
        return " + ".join(names) if names else "not underactuated (no differential, compliant or self-locking element)"


def _drive_ratios(drive: FingerDrive, finger) -> tuple[list, list]:
    """Ratios of a finger drive on the finger's joints, and its loop-closure equations."""
    names = [j.name for j in finger.joints]
    if drive.kind == "four_bar":
        from symclosure.model import fourbar

        theta, psi = fourbar.joint_symbols(drive.model.n)
        if drive.model.n != finger.n:
            raise InputError(f"four-bar drive of finger {finger.name}: {drive.model.n} phalanges, the finger has {finger.n}")
        rename = {t: sympy.Symbol(nm, real=True) for t, nm in zip(theta, names)}
        for p in psi:
            if str(p) not in drive.coordinates:
                raise InputError(f"four-bar drive of finger {finger.name}: no name for the crank angle {p}")
            rename[p] = sympy.Symbol(drive.coordinates[str(p)], real=True)
        row = fourbar.actuation_row(drive.model)
        closures = [F.xreplace(rename) for F in fourbar.loop_closure(drive.model)]
        return [sympy.sympify(c).xreplace(rename) for c in row], closures
    from symclosure.model import tendon

    if len(drive.model.radii) != 2 * finger.n:
        raise InputError(f"tendon drive of finger {finger.name}: {len(drive.model.radii)} radii, a finger of "
                         f"{finger.n} phalanges needs {2 * finger.n} (eq. 32)")
    row = tendon.actuation_row(drive.model)  # constant ratios: no configuration dependence
    return [sympy.sympify(c) for c in row], []


def transmission_graph(transmission: Transmission, fingers) -> nx.DiGraph:
    """Build and validate the transmission graph of a hand.

    Node attributes: ``role`` ("joint", "actuator", "member"), ``control``,
    ``position``, ``unidirectional`` (list of :class:`Unidirectional` at that node).
    Edge attributes: ``kind``, ``ratio`` (sympy, None for compliant).
    Graph attributes: ``joints`` (names, in the order of :math:`\\theta`),
    ``closures`` (loop-closure expressions that vanish at valid configurations),
    ``coordinates`` (extra configuration symbols of the transmission).
    """
    G = nx.DiGraph()
    joints = [j.name for f in fingers for j in f.joints]
    G.graph["joints"] = tuple(joints)
    G.graph["closures"] = []
    G.graph["coordinates"] = []
    for name in joints:
        G.add_node(name, role="joint", control="free", position=None, unidirectional=[])
    for m in transmission.members:
        if m.name in G:
            raise InputError(f"transmission member {m.name}: the name is already used by a joint or member")
        G.add_node(m.name, role=m.kind, control=m.control, position=m.position, unidirectional=[])

    def edge(u, v, ratio, kind, where):
        for end in (u, v):
            if end not in G:
                raise InputError(f"{where}: {end!r} is not a joint or a declared member")
        if G.nodes[u]["role"] == "joint":
            raise InputError(f"{where}: a joint ({u}) drives nothing; links go from actuators towards joints")
        if G.has_edge(u, v):
            raise InputError(f"{where}: a second link {u} -> {v}; give one link with the total ratio")
        G.add_edge(u, v, ratio=ratio, kind=kind)

    for L in transmission.links:
        edge(L.source, L.target, L.ratio, L.kind, f"transmission link {L.source} -> {L.target}")
    by_name = {f.name: f for f in fingers}
    for d in transmission.drives:
        if d.finger not in by_name:
            raise InputError(f"{d.kind} drive from {d.source}: unknown finger {d.finger!r}")
        ratios, closures = _drive_ratios(d, by_name[d.finger])
        for j, r in zip(by_name[d.finger].joints, ratios):
            if r != 0:
                edge(d.source, j.name, r, d.kind, f"{d.kind} drive {d.source} -> {j.name}")
        G.graph["closures"].extend((f"{d.kind} drive of {d.finger}, loop {i + 1}", F) for i, F in enumerate(closures))
        G.graph["coordinates"].extend(d.coordinates.values())
    for u in transmission.unidirectional:
        for end in (u.at, u.relative_to):
            if end is not None and end not in G:
                raise InputError(f"unidirectional {u.name}: {end!r} is not a joint or a declared member")
        G.nodes[u.at]["unidirectional"].append(u)
    if not nx.is_directed_acyclic_graph(G):
        cycle = nx.find_cycle(G)
        raise InputError(f"transmission: the links form a cycle {' -> '.join(a for a, _ in cycle)}; expected a graph "
                         f"from actuators to joints")
    for n, data in G.nodes(data=True):
        if data["role"] != "joint" and data["position"] is None and G.out_degree(n) == 0:
            raise InputError(f"transmission member {n}: drives nothing (no link and no position)")
        if data["position"] is not None and G.out_degree(n):
            raise InputError(f"transmission member {n}: has both a position and links; give one")
    return G


def _rows(G: nx.DiGraph) -> dict:
    """Velocity rows of every node (None: independent of the joints, through a compliant element).

    Computed once per graph (K, the locks and the hand's class each ask): the memo is keyed by the
    graph's nodes and edges, so a graph changed afterwards is derived again.
    """
    key = (tuple(G.nodes), tuple(G.edges))
    memo = G.graph.get("_velocity_rows")
    if memo is not None and memo[0] == key:
        return memo[1]
    rows = _derive_rows(G)
    G.graph["_velocity_rows"] = (key, rows)
    return rows


def _derive_rows(G: nx.DiGraph) -> dict:
    joints = G.graph["joints"]
    symbols = [sympy.Symbol(j, real=True) for j in joints]
    rows = {}
    for n in reversed(list(nx.topological_sort(G))):
        data = G.nodes[n]
        if data["role"] == "joint":
            r = sympy.zeros(1, len(joints))
            r[0, joints.index(n)] = 1
        elif data["position"] is not None:
            r = sympy.Matrix([[sympy.diff(data["position"], s) for s in symbols]])
        else:
            r = sympy.zeros(1, len(joints))
            for _, v, e in G.out_edges(n, data=True):
                if e["kind"] == "compliant" or rows[v] is None:
                    r = None  # eq. 3: no kinematic constraint through a compliant element
                    break
                r = r + e["ratio"] * rows[v]
        rows[n] = r
    return rows


def velocity_row(G: nx.DiGraph, node: str) -> sympy.Matrix | None:
    r"""The row r with :math:`\dot q_{node} = r\,\dot\theta`, or None if independent of the joints."""
    if node not in G:
        raise InputError(f"transmission: no member {node!r}")
    row = _rows(G)[node]
    return None if row is None else row.copy()  # the memo's rows are shared


def unidirectional_matrix(G: nx.DiGraph) -> tuple[sympy.Matrix, list[str], list[str]]:
    r"""The matrix :math:`\mathbf K` (eq. 26), its row names, and notes on the dropped elements.

    An element whose velocity is independent of the joints (behind a compliant
    element) or identically zero constrains no grasp motion and is dropped.
    """
    rows = _rows(G)
    out, names, notes = [], [], []
    for n in nx.topological_sort(G):
        for u in G.nodes[n]["unidirectional"]:
            r = rows[u.at]
            if r is not None and u.relative_to is not None:
                r = None if rows[u.relative_to] is None else r - rows[u.relative_to]
            if r is None:
                notes.append(f"unidirectional {u.name} dropped: its motion is independent of the joints "
                             f"(behind a compliant element, eq. 3)")
                continue
            r = u.direction * r
            if all(sympy.expand(x) == 0 for x in r):
                notes.append(f"unidirectional {u.name} dropped: it is not connected to any joint")
                continue
            out.append(r)
            names.append(f"unidirectional {u.name}")
    K = sympy.Matrix.vstack(*out) if out else sympy.zeros(0, len(G.graph["joints"]))
    return K, names, notes


def lock_rows(G: nx.DiGraph) -> tuple[sympy.Matrix, list[str], list[str]]:
    """Rows of the locked (position-controlled) members: each equality as two opposite rows."""
    rows = _rows(G)
    out, names, notes = [], [], []
    for n, data in G.nodes(data=True):
        if data["control"] != "locked":
            continue
        r = rows[n]
        if r is None:
            notes.append(f"locked {n}: behind a compliant element, no constraint on the joints")
            continue
        out += [r, -r]
        names += [f"locked {n} (+)", f"locked {n} (-)"]
    M = sympy.Matrix.vstack(*out) if out else sympy.zeros(0, len(G.graph["joints"]))
    return M, names, notes


def hand_class(G: nx.DiGraph) -> HandClass:
    """Read the classes of §II.A.2 off the graph.

    differential: a member drives several outputs through non-compliant elements
    (eq. 1-2); compliant: a compliant element (eq. 3); self-locking: a
    unidirectional mechanism that constrains the joints (eq. 4).
    """
    differential = any(
        sum(1 for _, _, e in G.out_edges(n, data=True) if e["kind"] != "compliant") >= 2
        or (G.nodes[n]["position"] is not None and len(G.nodes[n]["position"].free_symbols & _joint_symbols(G)) >= 2)
        for n in G.nodes
    )
    compliant = any(e["kind"] == "compliant" for _, _, e in G.edges(data=True))
    K, _, _ = unidirectional_matrix(G)
    return HandClass(differential, compliant, K.rows > 0)


def _joint_symbols(G) -> set:
    return {sympy.Symbol(j, real=True) for j in G.graph["joints"]}
