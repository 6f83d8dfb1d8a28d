r"""The hand, the grasp, and the matrix M of all unilateral constraints (eq. 33-35).

.. math::

   M = \begin{bmatrix} \mathbf S \mathbf P & -\mathbf S \mathbf J \\
                       \mathbf 0 & \mathbf K \\
                       \mathbf 0 & \mathbf L \\
                       \hat{\mathbf n}_p^T & \mathbf 0 \end{bmatrix},
   \qquad \dot w = [\dot u; \dot\theta]

* :math:`\mathbf P = N^T G^T` (eq. 17-20): one row :math:`\hat n^T` per phalanx;
* :math:`\mathbf J = \mathrm{diag}(J_k)` (eq. 11-16) from the forward kinematics;
* :math:`\mathbf S` (eq. 23) keeps the phalanges in contact;
* :math:`\mathbf K` (eq. 26-32): the unidirectional mechanisms, composed along
  the transmission graph (:mod:`symclosure.model.transmission`);
* :math:`\mathbf L`: the position-controlled (locked) actuators. Each is an
  *equality* :math:`r\,\dot\theta = 0`, entered as the two opposite rows
  :math:`r` and :math:`-r`. This keeps the coordinates :math:`\dot w` and the
  columns of the paper (eliminating a coordinate would change :math:`g` and the
  names of the certificate's motion); the pair is exactly equivalent to the
  equality, and the core reports both rows as equalities on the free cone.
  Fig. 3a and 3b are modelled so.
* :math:`\hat n_p` (eq. 35): contacts with the palm.

The matrix is derived once, symbolically in the configuration, and compiled
(:mod:`symclosure.model.evaluate`) to be evaluated exactly at configurations.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from fractions import Fraction
from functools import cached_property
from typing import Mapping

import sympy

from symclosure.errors import FloatInputError, InputError
from symclosure.exact.parse import clip
from symclosure.exact.sign import tidy
from symclosure.model.contacts import Contact
from symclosure.model.evaluate import CompiledMatrix
from symclosure.model.fingers import Finger, distinct_items, finger_jacobian, phalanx_frames, phalanx_point
from symclosure.model.objects import GraspedObject, contact_row, pose_symbols
from symclosure.model.quantities import Angle, angle, exact_expr
from symclosure.model.transmission import (
    HandClass,
    Transmission,
    hand_class,
    lock_rows,
    transmission_graph,
    unidirectional_matrix,
)

__all__ = [
    "Grasp",
    "GraspMatrix",
    "Hand",
    "constraint_matrix",
    "hand_jacobian",
    "palm_rows",
    "projection_matrix",
    "selection_matrix",
]


@dataclass(frozen=True)
class Hand:
    """Fingers and their transmission."""

    fingers: tuple
    transmission: Transmission = field(default_factory=Transmission)
    name: str = "hand"

    def __post_init__(self):
        fingers = tuple(self.fingers)
        distinct_items(fingers, Finger, f"hand {self.name}", "fingers")
        joints = [j.name for f in fingers for j in f.joints]
        dup = sorted({j for j in joints if joints.count(j) > 1})
        if dup:
            raise InputError(f"hand {self.name}: joint names {', '.join(dup)} are used by several fingers")
        clash = sorted(set(joints) & set(pose_symbols()))
        if clash:
            raise InputError(f"hand {self.name}: joint names {clash} are object pose coordinates; rename them")
        object.__setattr__(self, "fingers", fingers)
        self.graph  # validate the transmission now

    @property
    def graph(self):
        """The transmission graph (:func:`symclosure.model.transmission.transmission_graph`)."""
        return transmission_graph(self.transmission, self.fingers)

    @property
    def joints(self) -> tuple[str, ...]:
        """Joint coordinates, the order of :math:`\\theta` (eq. 29)."""
        return tuple(j.name for f in self.fingers for j in f.joints)

    @property
    def n_p(self) -> int:
        return len(self.joints)

    @property
    def hand_class(self) -> HandClass:
        """§II.A.2: differential, compliant, self-locking, or a combination."""
        return hand_class(self.graph)


@dataclass(frozen=True)
class Grasp:
    """An object held by a hand through contacts.

    Parameters
    ----------
    object : GraspedObject
    hand : Hand
    contacts : tuple of Contact
        Contacts placed by hand (a location k on a phalanx, or a palm point).
    name : str
    pairings : tuple of ContactPairing
        Contacts given by geometry (a pad and a feature of the object's shape,
        :mod:`symclosure.model.geometry`); the object then needs a shape.
    """

    object: GraspedObject
    hand: Hand
    contacts: tuple
    name: str = "grasp"
    pairings: tuple = ()

    def __post_init__(self):
        from symclosure.model.geometry import ContactPairing

        contacts = tuple(self.contacts)
        pairings = tuple(self.pairings)
        fingers = {f.name: f for f in self.hand.fingers}
        seen = {}
        names = set()
        for c in contacts + pairings:
            if not isinstance(c, (Contact, ContactPairing)):
                raise InputError(f"grasp {self.name}: contact {c!r} is not a Contact")
            if c.name in names:
                raise InputError(f"grasp {self.name}: two contacts are named {c.name!r}")
            names.add(c.name)
            if c.on_palm:
                continue
            if c.finger not in fingers:
                raise InputError(f"contact {c.name}: unknown finger {c.finger!r}; the fingers are {', '.join(fingers)}")
            f = fingers[c.finger]
            if c.phalanx > f.n:
                raise InputError(f"contact {c.name}: finger {c.finger} has {f.n} phalanges, not {c.phalanx}")
            key = (c.finger, c.phalanx)
            if key in seen:
                raise InputError(f"contact {c.name}: phalanx {c.phalanx} of finger {c.finger} already makes contact "
                                 f"{seen[key]}; a phalanx makes at most one contact (§III.B.1)")
            seen[key] = c.name
            length = f.lengths[c.phalanx - 1]
            if isinstance(c, ContactPairing):
                if not length.free_symbols:
                    c.pad.check_inside(length, f"contact {c.name}: pad {c.pad.name} of {c.finger}, phalanx {c.phalanx}")
            else:
                _check_location(c, f, length)
        if not contacts and not pairings:
            raise InputError(f"grasp {self.name}: no contacts")
        if pairings and self.object.shape is None:
            raise InputError(f"grasp {self.name}: contact {pairings[0].name} names a pad and a feature, but the "
                             f"object has no shape; give [object] shape = {{ kind = ... }}")
        object.__setattr__(self, "contacts", contacts)
        object.__setattr__(self, "pairings", pairings)

    def phalanx_contact(self, finger: str, phalanx: int) -> Contact | None:
        """The contact placed by hand on a phalanx (None if it has none, or a geometric one)."""
        for c in self.contacts:
            if c.finger == finger and c.phalanx == phalanx:
                return c
        return None

    def phalanx_pairing(self, finger: str, phalanx: int):
        """The geometric contact on a phalanx, or None."""
        for c in self.pairings:
            if c.finger == finger and c.phalanx == phalanx:
                return c
        return None

    @cached_property
    def contact_functions(self) -> dict:
        """The exact gap functions of the geometric contacts, by name (:func:`~symclosure.model.geometry.contact_functions`)."""
        from symclosure.model.geometry import contact_functions

        fingers = {f.name: f for f in self.hand.fingers}
        out = {}
        for c in self.pairings:
            frame = None
            if not c.on_palm:
                frame = phalanx_frames(fingers[c.finger])[c.phalanx - 1]
            out[c.name] = contact_functions(self.object.shape, c, self.object.motions, frame)
        return out

    def contact_gradient(self, name: str):
        """(object part, joint part) of the gradient of a geometric contact's gap at zero displacement."""
        from symclosure.model.geometry import displacement_symbols

        phi = self.contact_functions[name].phi
        disp = displacement_symbols(self.object.motions)
        zero = {d: 0 for d in disp.values()}
        obj = [sympy.diff(phi, disp[m]).xreplace(zero) for m in self.object.motions]
        joints = [sympy.diff(phi, sympy.Symbol(j, real=True)).xreplace(zero) for j in self.hand.joints]
        return obj, joints


def _check_location(c: Contact, f: Finger, length) -> None:
    """0 <= k <= l for a contact placed by hand (issue 11: k = 5 on a phalanx of 3, k = -2)."""
    from symclosure.exact.sign import sign

    k = c.location
    if k.free_symbols or length.free_symbols:
        return
    where = f"contact {c.name}"
    if sign(k, where) < 0:
        raise InputError(f"{where}: location k = {k} on phalanx {c.phalanx} of finger {f.name}; expected "
                         f"0 <= k <= l = {length} (k is measured from the joint along the phalanx)")
    if sign(k - length, where) > 0:
        raise InputError(f"{where}: location k = {k} is beyond the end of phalanx {c.phalanx} of finger {f.name} "
                         f"(length {length}); expected 0 <= k <= {length}")


def _phalanges(grasp: Grasp):
    for f in grasp.hand.fingers:
        for i in range(1, f.n + 1):
            yield f, i, grasp.phalanx_contact(f.name, i) or grasp.phalanx_pairing(f.name, i)


def projection_matrix(grasp: Grasp) -> sympy.Matrix:
    r"""The matrix :math:`\mathbf P = N^T G^T` (eq. 17-20), one row per phalanx of the hand.

    Phalanges without a contact get the symbolic location ``k_{i}_{finger}``;
    :math:`\mathbf S` removes their rows.
    """
    rows = []
    for f, i, c in _phalanges(grasp):
        if c is not None and not isinstance(c, Contact):  # geometric: the gradient of the gap (eq. 6)
            rows.append(sympy.Matrix([grasp.contact_gradient(c.name)[0]]))
            continue
        if c is None:
            p, n = phalanx_point(f, i, sympy.Symbol(f"k_{i}_{f.name}", real=True))
        else:
            p, n = phalanx_point(f, i, c.location, c.offset, c.normal)
        rows.append(contact_row(grasp.object, p, n).applyfunc(sympy.expand))
    return sympy.Matrix.vstack(*rows)


def hand_jacobian(grasp: Grasp) -> sympy.Matrix:
    r"""The hand Jacobian :math:`\mathbf J = \mathrm{diag}(J_1, \dots, J_m)` (eq. 15-16)."""
    blocks = []
    joints = grasp.hand.joints
    for f in grasp.hand.fingers:
        cs = [grasp.phalanx_contact(f.name, i) for i in range(1, f.n + 1)]
        J = finger_jacobian(
            f,
            locations=[None if c is None else c.location for c in cs],
            normals=[None if c is None else c.normal for c in cs],
            offsets=[0 if c is None else c.offset for c in cs],
        )
        cols = [joints.index(j.name) for j in f.joints]
        for i in range(1, f.n + 1):
            g = grasp.phalanx_pairing(f.name, i)
            if g is not None:  # geometric: J row = -(d phi / d theta) (eq. 11, 34)
                grad = grasp.contact_gradient(g.name)[1]
                for a, col in enumerate(cols):
                    J[i - 1, a] = -grad[col]
        blocks.append(J)
    return sympy.diag(*blocks)


def selection_matrix(grasp: Grasp) -> sympy.Matrix:
    """The selection :math:`\\mathbf S` (eq. 23): the identity without the rows of phalanges not in contact."""
    keep = [j for j, (_, _, c) in enumerate(_phalanges(grasp)) if c is not None]
    total = sum(f.n for f in grasp.hand.fingers)
    S = sympy.zeros(len(keep), total)
    for r, j in enumerate(keep):
        S[r, j] = 1
    return S


def palm_rows(grasp: Grasp) -> sympy.Matrix:
    r"""The palm rows :math:`\hat n_p^T` (eq. 35), one per palm contact."""
    rows = [contact_row(grasp.object, c.point, c.normal) for c in grasp.contacts if c.on_palm]
    rows += [sympy.Matrix([grasp.contact_gradient(c.name)[0]]) for c in grasp.pairings if c.on_palm]
    return sympy.Matrix.vstack(*rows) if rows else sympy.zeros(0, grasp.object.d)


@dataclass(frozen=True)
class GraspMatrix:
    """M (eq. 34) of a grasp: its names, its blocks, and its exact value at configurations.

    The symbolic M and its blocks P, J, S and the palm rows are derived, and M compiled
    (:mod:`symclosure.model.evaluate`), on first use, once. Where every phalanx contact is
    given by geometry, :meth:`at` needs neither until M is compiled: each contact's row is
    then the exact gradient of its gap function at the configuration (eq. 6, 11, 34;
    :func:`symclosure.order2.constraints.taylor2`), the same numbers in the same rows, and
    certifying at one configuration skips the symbolic derivation. After the first
    derivation (:attr:`evaluator`, a sweep) every configuration goes through the compiled M.

    Attributes
    ----------
    matrix : sympy.ImmutableMatrix
        Symbolic in the configuration.
    columns, rows : tuple of str
        Names of the motions :math:`\\dot w` and of the constraints.
    P, J, S, K, L, palm : sympy.ImmutableMatrix
        The blocks (P and J over all phalanges; L: the locked rows).
    angles, coordinates : tuple of sympy.Symbol
        Configuration symbols that are angles, and the others.
    closures : tuple of (str, sympy.Expr)
        Expressions that vanish at every valid configuration (loop closures).
    notes : tuple of str
    hand_class : HandClass
    """

    columns: tuple
    rows: tuple
    K: sympy.ImmutableMatrix
    L: sympy.ImmutableMatrix
    angles: tuple
    coordinates: tuple
    closures: tuple
    notes: tuple
    hand_class: HandClass
    closure_evaluator: CompiledMatrix = field(repr=False, compare=False)
    check_labels: tuple = ()
    solver: object = field(default=None, repr=False, compare=False)
    path: str = ""
    #: the grasp M is derived from
    grasp: Grasp | None = field(default=None, repr=False, compare=False)
    #: the contact checks (gap 0, on the feature and the pad) at zero displacement, in the order of ``check_labels``
    checks: tuple = field(default=(), repr=False, compare=False)
    #: the configuration symbols that M, a loop closure or a contact check may depend on
    needed: frozenset = field(default=frozenset(), repr=False, compare=False)

    @property
    def g(self) -> int:
        """Dimension of the grasp motions (eq. 53)."""
        return len(self.columns)

    @property
    def n_k(self) -> int:
        """Number of unilateral constraints (eq. 52), an equality counting as two."""
        return len(self.rows)

    @cached_property
    def _blocks(self) -> dict:
        return _symbolic_blocks(self.grasp, self.K, self.L, set(self.angles) | set(self.coordinates))

    @property
    def matrix(self) -> sympy.ImmutableMatrix:
        """M, symbolic in the configuration (derived on first use)."""
        return self._blocks["M"]

    @property
    def P(self) -> sympy.ImmutableMatrix:
        return self._blocks["P"]

    @property
    def J(self) -> sympy.ImmutableMatrix:
        return self._blocks["J"]

    @property
    def S(self) -> sympy.ImmutableMatrix:
        return self._blocks["S"]

    @property
    def palm(self) -> sympy.ImmutableMatrix:
        return self._blocks["palm"]

    @cached_property
    def evaluator(self) -> CompiledMatrix:
        """M compiled, for exact evaluation at configurations (a singular entry is named)."""
        return CompiledMatrix(self.matrix, self.angles, self.coordinates, rows=self.rows, columns=self.columns)

    @cached_property
    def check_evaluator(self) -> CompiledMatrix | None:
        """The contact checks compiled (None without geometric contacts)."""
        if not self.checks:
            return None
        return CompiledMatrix(sympy.Matrix([[e] for e in self.checks]), self.angles, self.coordinates)

    @property
    def direct(self) -> bool:
        """True when :meth:`at` takes M from the gap functions (every phalanx contact geometric, M not compiled)."""
        return "evaluator" not in self.__dict__ and _direct(self.grasp)

    def symbol(self, name: str) -> sympy.Symbol:
        for s in self.angles + self.coordinates:
            if str(s) == name:
                return s
        raise InputError(f"configuration: unknown coordinate {clip(name)}; expected one of "
                         f"{', '.join(str(s) for s in self.angles + self.coordinates)}")

    def values(self, configuration: Mapping) -> dict:
        """Exact values of every configuration symbol, from a mapping of names (or symbols) to values.

        Angles accept ``"30 deg"``, ``"pi/6"``, ``"tan_half:1/3"`` or an :class:`Angle`.
        Coordinates that M does not depend on may be omitted.
        """
        out = {}
        for key, value in configuration.items():
            s = key if isinstance(key, sympy.Symbol) else self.symbol(str(key))
            where = f"configuration: {s}"
            if s in self.angles:
                _refuse_bare_angle(value, where)
                v = angle(value, where)
            else:
                v = exact_expr(value, where)
            if isinstance(v, Angle):
                out[s] = v
                continue
            expr = v
            if expr.free_symbols:
                raise InputError(f"{where} = {expr}: expected a number, not an expression in "
                                 f"{', '.join(sorted(map(str, expr.free_symbols)))}")
            if not expr.is_real:
                raise InputError(f"{where} = {expr}: expected a real number")
            out[s] = v
        for m in pose_symbols().values():  # the object pose: 0 unless given
            out.setdefault(m, sympy.Integer(0))
        if self.solver is not None:  # loop closure: the crank angles from the joints
            out.update(self.solver(out))
        needed = set(self.evaluator_symbols())
        missing = [str(s) for s in self.angles + self.coordinates if s in needed and s not in out]
        if missing:
            raise InputError(f"configuration: no value for {', '.join(missing)}")
        for s in self.angles + self.coordinates:  # unused coordinates: any value will do
            out.setdefault(s, sympy.Integer(0))
        return out

    def evaluator_symbols(self) -> set:
        """The configuration symbols that M, a loop closure or a contact check depends on."""
        return set(self.needed)

    def check_contacts(self, vals) -> None:
        """Prove every geometric contact at exact values (gap 0, on its feature and pad), or raise."""
        if not self.checks:
            return
        from symclosure.model.geometry import check_contacts

        if "check_evaluator" in self.__dict__:  # compiled (a sweep)
            E = self.check_evaluator.exact(vals)
            values = [E[i, 0] for i in range(E.rows)]
        else:  # one configuration: the values put in, as the compiled checks would evaluate them
            from symclosure.model.geometry import configuration_substitution

            put = configuration_substitution(vals, self.angles)
            values = [put(e) for e in self.checks]
            if any(v.has(*_UNDEFINED) for v in values):  # singular there: the compiled checks name the entry
                E = self.check_evaluator.exact(vals)
                values = [E[i, 0] for i in range(E.rows)]
            else:
                values = [_entry(v) for v in values]
        check_contacts(None, values, self.check_labels)

    def _check_closures(self, vals) -> None:
        if not self.closures:
            return
        q = self.closure_evaluator.rational(vals)
        if q is not None:
            bad = [i for i, row in enumerate(q) if row[0] != 0]
        else:
            E = self.closure_evaluator.exact(vals)
            bad = [i for i in range(E.rows) if E[i, 0] != 0]
        if bad:
            name, _ = self.closures[bad[0]]
            raise InputError(f"configuration: {name} does not close at this configuration; give the "
                             f"transmission coordinates that close it")

    @cached_property
    def _direct_memo(self) -> dict:
        return {}

    def _exact(self, configuration: Mapping) -> sympy.Matrix:
        key = _memo_key(configuration) if self.direct else None
        if key is not None and key in self._direct_memo:  # the same configuration again (order 2 after order 1)
            return self._direct_memo[key].copy()
        vals = self.values(configuration)
        self._check_closures(vals)
        self.check_contacts(vals)
        if self.direct:
            M = _direct_matrix(self, vals)
            if M is not None:
                if key is not None:
                    if len(self._direct_memo) >= 8:
                        self._direct_memo.pop(next(iter(self._direct_memo)))
                    self._direct_memo[key] = M.copy()
                return M
        return self.evaluator.exact(vals)  # also where a gradient is undefined: the compiled M names the entry

    def rational_at(self, configuration: Mapping):
        """M at a configuration as rows of Fractions, or None if M is irrational there."""
        if not self.direct:
            vals = self.values(configuration)
            self._check_closures(vals)
            self.check_contacts(vals)
            return self.evaluator.rational(vals)
        M = self._exact(configuration)
        if not all(x.is_Rational for x in M):
            return None
        return tuple(tuple(Fraction(int(x.p), int(x.q)) for x in M.row(i)) for i in range(M.rows))

    def at(self, configuration: Mapping) -> sympy.Matrix:
        """M at a configuration, exactly (a sympy Matrix, rational or algebraic)."""
        return self._exact(configuration)


_UNDEFINED = (sympy.zoo, sympy.nan, sympy.oo, -sympy.oo)


def _memo_key(configuration: Mapping):
    """A configuration given by texts and integers as a hashable key, or None (then it is not remembered)."""
    items = []
    for k, v in configuration.items():
        if isinstance(v, bool) or not isinstance(v, (str, int)) or not isinstance(k, (str, sympy.Symbol)):
            return None
        items.append((str(k), type(v).__name__, str(v)))
    return tuple(sorted(items))


def _entry(v) -> sympy.Expr:
    """An exact entry as the compiled evaluator gives it (rational, else tidied; no float)."""
    if v.is_Rational:
        return v
    if v.atoms(sympy.Float):
        raise FloatInputError(f"a float {v} reached the exact evaluator of M; give exact values")
    return tidy(v)


def _direct(grasp) -> bool:
    """Every contact on a phalanx is given by geometry (its row of M is the gradient of its gap)."""
    return grasp is not None and bool(grasp.pairings) and all(c.on_palm for c in grasp.contacts)


def _direct_matrix(gm: GraspMatrix, vals) -> sympy.Matrix | None:
    r"""M at exact values from the gap functions, in the rows of :func:`constraint_matrix`; None where undefined.

    A geometric contact's row is :math:`\nabla\varphi(w_0)` (eq. 6, 11, 34): the configuration's
    values put into its gap function, each joint displaced
    (:func:`~symclosure.model.geometry.configuration_substitution`), then the exact 1-jet at zero
    displacement (:func:`~symclosure.order2.constraints.taylor2`). K, L and the palm rows placed
    by hand are the symbolic blocks at the values.
    """
    from symclosure.model.geometry import configuration_substitution, displacement_symbols
    from symclosure.order2.constraints import taylor2

    grasp = gm.grasp
    obj, hand = grasp.object, grasp.hand
    disp = displacement_symbols(obj.motions)
    delta = {j.symbol: (j.kind, sympy.Symbol(f"_d_{j.name}", real=True)) for f in hand.fingers for j in f.joints}
    variables = [disp[m] for m in obj.motions] + [d for _, d in delta.values()]
    zero = (sympy.Integer(0),) * len(variables)
    put = configuration_substitution(vals, gm.angles, delta)

    def gradient(name: str):
        phi = put(grasp.contact_functions[name].phi)
        jet = taylor2(phi, variables, zero)
        if jet is None:
            p = dict(zip(variables, zero))
            row = [sympy.diff(phi, v).xreplace(p) for v in variables]
            if any(x.has(*_UNDEFINED) for x in row):
                return None
        else:
            row = [jet[1].get(k, sympy.Integer(0)) for k in range(len(variables))]
        return [_entry(x) for x in row]

    rows = []
    for _, _, c in _phalanges(grasp):
        if c is not None:
            r = gradient(c.name)
            if r is None:
                return None
            rows.append(r)
    plain = configuration_substitution(vals, gm.angles)
    d, n_p = obj.d, hand.n_p
    for B in (gm.K, gm.L):
        for i in range(B.rows):
            rows.append([sympy.Integer(0)] * d + [_entry(plain(x)) for x in B.row(i)])
    for c in grasp.contacts:  # palm contacts placed by hand
        if c.on_palm:
            rows.append([_entry(plain(x)) for x in contact_row(obj, c.point, c.normal)] + [sympy.Integer(0)] * n_p)
    for c in grasp.pairings:
        if c.on_palm:
            r = gradient(c.name)
            if r is None:
                return None
            rows.append(r[:d] + [sympy.Integer(0)] * n_p)
    M = sympy.Matrix(rows) if rows else sympy.zeros(0, d + n_p)
    if any(x.has(*_UNDEFINED) for x in M):
        return None
    return M


_BARE = re.compile(r"\s*[+-]?(\d+(\.\d*)?|\.\d+)(\s*/\s*\d+)?\s*")


def _refuse_bare_angle(value, where: str) -> None:
    """Issue 12, item 5: an angle written as a bare number has no unit; refuse it (0 excepted)."""
    import decimal
    from fractions import Fraction

    text = None
    if isinstance(value, str) and _BARE.fullmatch(value):
        text = value.strip()
    elif isinstance(value, (int, Fraction, decimal.Decimal)) and not isinstance(value, bool):
        text = str(value)
    elif isinstance(value, sympy.Rational):
        text = str(value)
    if text is None:
        return
    try:
        zero = sympy.Rational(sympy.nsimplify(text) if "." in text else text) == 0
    except (ZeroDivisionError, ValueError, TypeError, sympy.SympifyError):
        return  # not a number at all ("1/0"): the value's own reader names what is wrong
    if zero:
        return
    raise InputError(f"{where} = {text}: an angle needs a unit; write \"{text} deg\" or \"{text} rad\" "
                     f"(or an expression in pi such as \"pi/6\", or \"tan_half:1/3\")")


def _symbolic_blocks(grasp: Grasp, K, L, known: set | None = None) -> dict:
    """P, J, S, the palm rows and M (eq. 34), symbolic in the configuration (M's symbols checked against ``known``)."""
    hand, obj = grasp.hand, grasp.object
    P = projection_matrix(grasp)
    J = hand_jacobian(grasp)
    S = selection_matrix(grasp)
    Np = palm_rows(grasp)
    d, n_p = obj.d, hand.n_p
    blocks = [sympy.Matrix.hstack(S * P, -(S * J)).applyfunc(sympy.expand)]
    if K.rows:
        blocks.append(sympy.Matrix.hstack(sympy.zeros(K.rows, d), K))
    if L.rows:
        blocks.append(sympy.Matrix.hstack(sympy.zeros(L.rows, d), L))
    if Np.rows:
        blocks.append(sympy.Matrix.hstack(Np, sympy.zeros(Np.rows, n_p)))
    M = sympy.Matrix.vstack(*blocks)
    extra = sorted(M.free_symbols - known, key=str) if known is not None else ()
    if extra:
        raise InputError(f"grasp {grasp.name}: M depends on {', '.join(map(str, extra))}, which are not joints, "
                         f"object pose or transmission coordinates")
    return {"M": sympy.ImmutableMatrix(M), "P": sympy.ImmutableMatrix(P), "J": sympy.ImmutableMatrix(J),
            "S": sympy.ImmutableMatrix(S), "palm": sympy.ImmutableMatrix(Np)}


def constraint_matrix(grasp: Grasp) -> GraspMatrix:
    r"""Derive M (eq. 34) and its blocks symbolically, and compile it.

    Where every phalanx contact is given by geometry, the symbolic M is derived on
    first use only (:class:`GraspMatrix`).

    Examples
    --------
    The gripper of Fig. 3c: two prismatic jaws behind a geared differential,
    a worm drive on each jaw (eq. 39-41).

    >>> from symclosure.model import *
    >>> jaws = (Finger("jaw1", (Joint("x_1", "prismatic"),), (0,)),
    ...         Finger("jaw2", (Joint("x_2", "prismatic"),), (0,)))
    >>> t = Transmission(
    ...     members=(Member("m"), Member("s1", "member"), Member("s2", "member")),
    ...     links=(Link("m", "s1", "-1/2", "differential"), Link("m", "s2", "1/2", "differential"),
    ...            Link("s1", "x_1", 40, "worm"), Link("s2", "x_2", 40, "worm")),
    ...     unidirectional=(Unidirectional("worm1", "x_1", 1), Unidirectional("worm2", "x_2", -1)))
    >>> grasp = Grasp(GraspedObject(("u_x",)), Hand(jaws, t), (
    ...     Contact("c1", "jaw1", 1, 0, normal=(1, 0, 0)), Contact("c2", "jaw2", 1, 0, normal=(-1, 0, 0))))
    >>> gm = constraint_matrix(grasp)
    >>> gm.matrix, gm.columns
    (Matrix([
    [ 1, -1,  0],
    [-1,  0,  1],
    [ 0,  1,  0],
    [ 0,  0, -1]]), ('u_x', 'x_1', 'x_2'))
    >>> str(gm.hand_class)
    'differential + self-locking'
    """
    hand, obj = grasp.hand, grasp.object
    G = hand.graph
    K, knames, knotes = unidirectional_matrix(G)
    L, lnames, lnotes = lock_rows(G)
    rows = []
    for f, i, c in _phalanges(grasp):
        if c is not None:
            rows.append(f"contact {c.name} ({f.name}, phalanx {i})")
    rows += knames + lnames + [f"palm contact {c.name}" for c in grasp.contacts + grasp.pairings if c.on_palm]
    columns = tuple(obj.motions) + hand.joints
    pose = pose_symbols()
    angles = [j.symbol for f in hand.fingers for j in f.joints if j.kind == "revolute"]
    angles += [pose[m] for m in ("psi_x", "psi_y", "psi_z")]
    angles += [sympy.Symbol(c, real=True) for c in G.graph["coordinates"]]
    others = [j.symbol for f in hand.fingers for j in f.joints if j.kind == "prismatic"]
    others += [pose[m] for m in ("u_x", "u_y", "u_z")]
    closures = tuple(G.graph["closures"])
    known = set(angles) | set(others)
    direct = _direct(grasp)
    if direct:  # M's symbols are among those of the gap functions, K, L and the palm rows placed by hand
        from symclosure.model.geometry import displacement_symbols

        used = set(K.free_symbols) | set(L.free_symbols)
        used |= set().union(*[grasp.contact_functions[c.name].phi.free_symbols for c in grasp.pairings])
        used |= set().union(*[contact_row(obj, c.point, c.normal).free_symbols for c in grasp.contacts])
        used -= set(displacement_symbols(obj.motions).values())
        blocks = None
    else:
        blocks = _symbolic_blocks(grasp, K, L)
        used = set(blocks["M"].free_symbols)
    extra = sorted((used | set().union(*[F.free_symbols for _, F in closures])) - known, key=str)
    if extra:
        raise InputError(f"grasp {grasp.name}: M depends on {', '.join(map(str, extra))}, which are not joints, "
                         f"object pose or transmission coordinates")
    labels, checks = [], []
    for c in grasp.pairings:
        cf = grasp.contact_functions[c.name]
        for kind, items in (("eq", cf.equalities), ("ge", cf.inequalities)):
            for text, e in items:
                labels.append((c.name, kind, text))
                checks.append(e)
    if checks:
        from symclosure.model.geometry import displacement_symbols

        zero = {d: 0 for d in displacement_symbols(obj.motions).values()}
        checks = [e.xreplace(zero) for e in checks]
        extra = sorted(set().union(*[e.free_symbols for e in checks]) - known, key=str)
        if extra:
            raise InputError(f"grasp {grasp.name}: the contacts depend on {', '.join(map(str, extra))}, which are "
                             f"not joints or object pose coordinates")
    solver = _loop_solver(hand) if any(d.kind == "four_bar" and d.assembly for d in hand.transmission.drives) else None
    cev = CompiledMatrix(sympy.Matrix([[F] for _, F in closures]) if closures else sympy.zeros(0, 1), angles, others)
    needed = used | set(cev.used) | set().union(*[e.free_symbols for e in checks])
    gm = GraspMatrix(
        columns=columns, rows=tuple(rows), K=sympy.ImmutableMatrix(K), L=sympy.ImmutableMatrix(L),
        angles=tuple(angles), coordinates=tuple(others), closures=closures,
        notes=tuple(knotes + lnotes), hand_class=hand_class(G), closure_evaluator=cev,
        check_labels=tuple(labels), solver=solver, grasp=grasp, checks=tuple(checks), needed=frozenset(needed),
    )
    if blocks is not None:  # contacts placed by hand: M derived and compiled now
        gm.__dict__["_blocks"] = blocks
        gm.evaluator  # noqa: B018 - compiled now, so that an entry that cannot be compiled is refused here
    return gm


def _loop_solver(hand: Hand):
    """The crank angles of every four-bar finger from its joint angles (:mod:`symclosure.model.loops`)."""
    from symclosure.model.loops import as_configuration_angle, solve_cranks
    from symclosure.model.quantities import cos_sin

    fingers = {f.name: f for f in hand.fingers}
    drives = [d for d in hand.transmission.drives if d.kind == "four_bar" and d.assembly]

    def solve(values: dict) -> dict:
        out = {}
        for d in drives:
            f = fingers[d.finger]
            cs = []
            for j in f.joints:
                v = values.get(j.symbol)
                if v is None:
                    raise InputError(f"configuration: no value for {j.name} (finger {f.name})")
                cs.append(v.cs if hasattr(v, "cs") else cos_sin(v))
            syms = [sympy.Symbol(d.coordinates[f"psi_{k}"], real=True) for k in range(1, f.n)]
            given = {}
            for k, sym in enumerate(syms):
                g = values.get(sym)
                if g is not None:  # given explicitly (another assembly): kept, and checked by the loop closures
                    given[k] = g.cs if hasattr(g, "cs") else cos_sin(g)
            psi = solve_cranks(d.model, cs, d.assembly, f"four-bar finger {f.name}", given)
            for k, (sym, a) in enumerate(zip(syms, psi)):
                if k in given:
                    continue
                out[sym] = as_configuration_angle(a)
        return out

    return solve
