"""Command-line entry points for model files (wired into :mod:`symclosure.cli` by the lead).

* ``symclosure certify hand.toml --at theta_1_1=30deg ...`` uses :func:`load_grasp_matrix`;
* ``symclosure show hand.toml [--at ...]`` uses :func:`add_show_arguments` and :func:`show_command`;
* ``symclosure forces hand.toml [--at ...] [--torques f1=1,-1/10] [--finger f1]`` uses
  :func:`add_forces_arguments` and :func:`forces_command` (contact forces and ejection, :func:`model_forces`).

>>> from pathlib import Path
>>> M, cols, rows = load_grasp_matrix(str(Path(__file__).parents[2] / "derivations" / "fig3c.toml"), [])
>>> M.tolist(), cols
([[1, -1, 0], [-1, 0, 1], [0, 1, 0], [0, 0, -1]], ['u_x', 'x_1', 'x_2'])
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy

from symclosure.errors import InputError
from symclosure.exact.parse import clip
from symclosure.model.modelfile import Model, load, parse_assignments, parse_parameters

__all__ = [
    "FingerForces",
    "forces_command",
    "is_model_file",
    "load_grasp_matrix",
    "model_forces",
    "parse_torques",
    "show_command",
]


def is_model_file(path: str) -> bool:
    """Whether ``path`` names a model file (``.toml``) rather than a matrix file.

    >>> is_model_file("hand.toml"), is_model_file("m.json")
    (True, False)
    """
    return str(path).lower().endswith(".toml")


def _configuration(model: Model, at) -> dict:
    """The model's configuration updated by the ``--at`` strings (errors name the file)."""
    return model.configuration_with(parse_assignments(at, f"{model.path}: --at" if model.path else "--at"))


def _naming(path, exc: InputError) -> InputError:
    """``exc`` with its message naming ``path`` (the configuration errors of :mod:`symclosure.model` do not)."""
    return exc if str(exc).startswith(str(path)) else type(exc)(f"{path}: {exc}")


def load_grasp_matrix(path: str, at: list[str]) -> tuple[sympy.Matrix, list[str], list[str]]:
    """M of the model file at the configuration (its ``[configuration]`` updated by ``--at``).

    Returns the exact matrix (rational where the configuration allows it), the
    column names (the grasp motion :math:`\\dot w`) and the row names.

    Raises
    ------
    symclosure.errors.InputError
        Bad file, bad ``--at`` assignment, missing coordinate, loops that do not close.
    """
    model = load(path)
    gm = model.matrix
    try:
        M = gm.at(_configuration(model, at))
    except InputError as exc:  # name the file in configuration errors
        raise _naming(path, exc) from None
    return M, list(gm.columns), list(gm.rows)


def _pythagorean(e: sympy.Expr) -> sympy.Expr:
    """``sin(a)**n`` rewritten as ``sin(a)**(n % 2) * (1 - cos(a)**2)**(n // 2)`` and expanded: the same value."""
    powers = {p: sympy.sin(p.base.args[0]) ** (p.exp % 2) * (1 - sympy.cos(p.base.args[0]) ** 2) ** (p.exp // 2)
              for p in e.atoms(sympy.Pow)
              if isinstance(p.base, sympy.sin) and p.exp.is_Integer and p.exp >= 2}
    return sympy.expand(e.xreplace(powers)) if powers else e


def _tidy_entry(e) -> sympy.Expr:
    """An entry as ``show`` prints it: :func:`symclosure.exact.sign.tidy` (value-preserving), after sin^2 = 1 - cos^2.

    >>> th = sympy.Symbol("th", real=True)
    >>> _tidy_entry(3 * sympy.sin(th)**2 / 2 + 3 * sympy.cos(th)**2 / 2)
    3/2
    """
    from symclosure.exact.sign import tidy

    e = sympy.sympify(e)
    if e.is_Rational:
        return e
    return tidy(_pythagorean(e) if e.free_symbols else e)


def _block(title: str, matrix, columns=None) -> str:
    matrix = sympy.Matrix(matrix).applyfunc(_tidy_entry)
    head = f"{title} ({matrix.rows}x{matrix.cols})" + (f"  columns: {', '.join(columns)}" if columns else "")
    if matrix.rows == 0:
        return head + "\n  (none)"
    text = sympy.pretty(matrix, use_unicode=False, wrap_line=False)
    if len(text) <= 2000 and max(len(line) for line in text.splitlines()) <= 120:
        return head + "\n" + "\n".join("  " + line for line in text.splitlines())
    entries = [f"  [{i}, {j}] = {sympy.sstr(matrix[i, j])}" for i in range(matrix.rows) for j in range(matrix.cols)
               if matrix[i, j] != 0]
    return head + ", nonzero entries:\n" + "\n".join(entries)


def _angle_text(v) -> str:
    from symclosure.model.quantities import Angle

    if isinstance(v, Angle):
        return f"tan_half:{v.tan_half} (cos = {v.cos}, sin = {v.sin})"
    return str(v)


def show_command(args) -> int:
    """``symclosure show``: print the derived P, J, S, K, palm rows and M, symbolic then at the configuration."""
    model = load(args.file, parse_parameters(getattr(args, "param", None), args.file))
    gm = model.matrix
    out = [f"{args.file}: {model.name}"]
    if model.source:
        out.append(f"source: {model.source}")
    out.append(f"hand class (§II.A.2): {gm.hand_class}")
    out.append(f"g = {gm.g} grasp motions, n_k = {gm.n_k} unilateral constraints"
               + ("  (n_k < g + 1: never first-order form-closed, eq. 51)" if gm.n_k < gm.g + 1 else ""))
    out += [f"note: {n}" for n in gm.notes]
    out.append(_block("P = N^T G^T (eq. 17-20), one row per phalanx", gm.P, list(model.grasp.object.motions)))
    out.append(_block("J = diag(J_k) (eq. 11-16)", gm.J, list(model.grasp.hand.joints)))
    out.append(_block("S (eq. 23)", gm.S))
    out.append(_block("K (eq. 26-32)", gm.K))
    if gm.L.rows:
        out.append(_block("locked actuators (equalities, as opposite rows)", gm.L))
    out.append(_block("palm rows n_p (eq. 35)", gm.palm))
    out.append(_block("M (eq. 34)", gm.matrix, list(gm.columns)))
    if args.symbolic and args.at:
        raise InputError(f"{args.file}: --at gives a configuration, --symbolic prints no matrix at one: "
                         "give one of them")
    if not args.symbolic:
        conf = _configuration(model, args.at)
        if conf:
            try:
                M = gm.at(conf)
                cranks = model.solved_cranks(parse_assignments(args.at, f"{args.file}: --at"))
            except InputError as exc:  # name the file in configuration errors
                raise _naming(args.file, exc) from None
            given = ", ".join(f"{k}={v}" for k, v in conf.items())
            if cranks:
                out.append("crank angles solved from the joints (loop closure, exact):\n" + "\n".join(
                    f"  {k}: {_angle_text(v)}" for k, v in cranks.items()))
            out.append(_block(f"M at {given}", M, list(gm.columns)))
    out.append("rows: " + "; ".join(f"{i}: {r}" for i, r in enumerate(gm.rows)))
    print("\n\n".join(out))
    return 0


# --------------------------------------------------------------------------- symclosure forces

#: Where the forces come from (the paper cites [1] for the ejection phenomenon, §I).
_FORCES_EQ = "f = J^-T T^-T t ([1]; J: eq. 12-14, T: eq. 30-32)"


@dataclass(frozen=True)
class FingerForces:
    r"""The contact forces of one finger of a model (``result`` is None without a finger drive).

    Attributes
    ----------
    finger : str
    drive : FingerDrive or None
        The four-bar or tendon drive of the finger (eq. 31, 32), None if it has none.
    result : ContactForces or None
        :func:`symclosure.model.forces.finger_forces` at the configuration.
    locations : tuple
        :math:`k_1..k_n` from the model's contacts.
    at : dict
        The finger's configuration, by the hand's coordinate names (the text given).
    torques : tuple
        :math:`t = (T_a, T_2, \\dots, T_n)`.
    default_torques : bool
        True when no ``--torques`` was given for the finger (then :math:`t = (1, 0, \\dots, 0)`).
    """

    finger: str
    drive: object = None
    result: object = None
    locations: tuple = ()
    at: dict | None = None
    torques: tuple = ()
    default_torques: bool = False


def parse_torques(items, path: str = "") -> dict[str, tuple]:
    r"""Read ``--torques NAME=T_a,T_2,...,T_n`` options (one per finger) into exact numbers.

    >>> parse_torques(["f1=1,-1/10, 0.2", "f2=sqrt(2)"])
    {'f1': (1, -1/10, 1/5), 'f2': (sqrt(2),)}
    >>> parse_torques(["f1=1,x"], "hand.toml")
    Traceback (most recent call last):
      ...
    symclosure.errors.InputError: hand.toml: --torques f1[1]: unknown name 'x' in 'x'; ...
    """
    from symclosure.model.quantities import exact_expr

    pre = f"{path}: " if path else ""
    out = {}
    for item in items or ():
        name, eq, values = str(item).partition("=")
        name = name.strip()
        if not eq or not name.isidentifier() or not values.strip():
            raise InputError(f"{pre}--torques {item!r}: expected FINGER=T_a,T_2,...,T_n, e.g. f1=1,-1/10,-1/10")
        if name in out:
            raise InputError(f"{pre}--torques: finger {name} is given twice")
        ts = []
        for i, v in enumerate(values.split(",")):
            where = f"{pre}--torques {name}[{i}]"
            t = exact_expr(v, where)
            if t.free_symbols or not t.is_real:
                raise InputError(f"{where}: {t}; expected a real number")
            ts.append(t)
        out[name] = tuple(ts)
    return out


def _finger_at(model: Model, finger, drive, conf: dict, given: set) -> tuple[dict, dict]:
    """The finger's configuration for :func:`finger_forces` (``theta_j``, ``psi_j``) and by the hand's names."""
    from symclosure.model.fourbar import HalfTangent
    from symclosure.model.quantities import Angle, angle

    names = [(f"theta_{j}", jt.name) for j, jt in enumerate(finger.joints, start=1)]
    names += sorted(drive.coordinates.items())
    at, shown = {}, {}
    for local, name in names:
        if name not in conf:
            raise InputError(f"{model.path}: configuration: no value for {name} (finger {finger.name}); give "
                             f"--at {name}=... or set it in [configuration]")
        where = f"{model.path}: " + (f"--at {name}" if name in given else f"configuration.{name}")
        v = angle(conf[name], where)
        at[local] = HalfTangent(v.tan_half) if isinstance(v, Angle) else v
        shown[name] = conf[name]
    return at, shown


def _finger_locations(model: Model, finger, conf: dict) -> tuple:
    """:math:`k_1..k_n` from the contacts on the finger's phalanges (every phalanx must touch: J square).

    A contact given by geometry (a pad on the object) is placed at the configuration
    (:func:`symclosure.model.geometry.phalanx_contact`): its normal must be the phalanx
    normal :math:`y_i` and :math:`k_i` is its point's coordinate along the phalanx.
    """
    from symclosure.model.forces import exact_sign

    ks = []
    for i in range(1, finger.n + 1):
        c = model.grasp.phalanx_contact(finger.name, i)
        pairing = model.grasp.phalanx_pairing(finger.name, i)
        if c is None and pairing is not None:
            from symclosure.model.geometry import phalanx_contact

            point, normal = phalanx_contact(model.grasp, pairing, model.matrix.values(conf))
            if normal != (0, 1, 0):
                raise InputError(f"{model.path}: contact {pairing.name}: normal {list(normal)} in the frame of "
                                 f"phalanx {i} at this configuration; the force analysis takes contacts along the "
                                 f"phalanx normal y_i = [0, 1, 0] (eq. 12-14)")
            ks.append(point[0])  # the coordinate along the phalanx: k_i (an offset along y_i changes no row of J)
            continue
        if c is None:
            raise InputError(f"{model.path}: contacts: finger {finger.name} has no contact on phalanx {i}; the forces "
                             f"f = J^-T T^-T t need a contact on every phalanx (J square)")
        if c.normal is not None and not (c.normal[0] == 0 and c.normal[2] == 0 and exact_sign(c.normal[1]) > 0):
            raise InputError(f"{model.path}: contact {c.name}: normal {list(c.normal)}; the force analysis takes "
                             f"contacts along the phalanx normal y_i = [0, 1, 0] (eq. 12-14)")
        ks.append(c.location)  # an offset along y_i changes no row of J (eq. 13)
    return tuple(ks)


def _solved(model: Model, assignments: dict) -> dict:
    """The solved crank angles, as angles that :func:`symclosure.model.quantities.angle` reads."""
    from symclosure.model.loops import SolvedAngle

    try:
        cranks = model.solved_cranks(assignments)
    except InputError as exc:  # the force analysis reports a bad value itself, naming the option
        if "cannot close" in str(exc) or "dead centre" in str(exc):
            raise InputError(f"{model.path}: {exc}") from None
        return {}
    return {k: (v.expr if isinstance(v, SolvedAngle) else v) for k, v in cranks.items()}


def _read_given(model: Model, assignments: dict) -> None:
    """Read every ``--at`` value as ``show`` and ``certify`` read it, whether a driven finger uses it or not.

    An angle coordinate takes an angle with a unit (``30 deg``, ``pi/6``, ``tan_half:1/3``),
    any other an exact real number; errors name the file and the option.
    """
    from symclosure.model.hand import _refuse_bare_angle
    from symclosure.model.quantities import Angle, angle, exact_expr

    gm = model.matrix
    angles = {str(s) for s in gm.angles}
    for name, value in assignments.items():
        where = f"{model.path}: --at {name}"
        if name in angles:
            _refuse_bare_angle(value, where)
            v = angle(value, where)
        else:
            v = exact_expr(value, where)
        if not isinstance(v, Angle) and (v.free_symbols or not v.is_real):
            raise InputError(f"{where} = {clip(value)}: expected a real number")


def model_forces(path: str, at=(), torques=(), finger: str | None = None,
                 parameters: dict | None = None) -> list[FingerForces]:
    r"""Exact contact forces :math:`f = J^{-T}T^{-T}t` of every finger of a model file with a finger drive.

    Parameters
    ----------
    path : str
        A model file (``.toml``).
    at : list of str
        ``NAME=VALUE`` assignments overriding its ``[configuration]`` (as for ``show``).
    torques : list of str
        ``FINGER=T_a,T_2,...,T_n``; a driven finger without one gets :math:`t = (1, 0, \dots, 0)`
        (unit actuator torque, no springs).
    finger : str, optional
        Only this finger.
    parameters : dict, optional
        Overrides of the file's ``[parameters]`` (name -> exact value), as ``--param``.

    Returns
    -------
    list of FingerForces
        In the order of the file's fingers; ``result`` is None for a finger without a
        four-bar or tendon drive.

    Raises
    ------
    symclosure.errors.InputError
        Unknown finger or coordinate, bad number, wrong torque count, a phalanx without
        a contact, a configuration that does not close the loops, a singular J or T.

    >>> from pathlib import Path
    >>> fig4 = str(Path(__file__).parents[2] / "derivations" / "fig4.toml")
    >>> [(r.finger, r.result.forces) for r in model_forces(fig4, torques=["f1=1,1/5"], finger="f1")]
    [('f1', (-12/25, 7/10))]
    """
    from symclosure.model.forces import finger_forces
    from symclosure.model.objects import pose_symbols

    model = load(path, parameters)
    hand = model.grasp.hand
    fingers = {f.name: f for f in hand.fingers}
    drives = {d.finger: d for d in hand.transmission.drives}
    if finger is not None and finger not in fingers:
        raise InputError(f"{path}: --finger {finger!r}: unknown finger; expected one of {', '.join(fingers)}")
    assignments = parse_assignments(at, f"{path}: --at")
    known = set(hand.joints) | {c for d in drives.values() for c in d.coordinates.values()} | set(pose_symbols())
    for name in assignments:
        if name not in known:
            raise InputError(f"{path}: --at {name if len(name) <= 80 else clip(name)}: unknown coordinate; expected "
                             f"one of {', '.join(sorted(known))}")
    _read_given(model, assignments)
    conf = model.configuration_with(assignments)
    if model.grasp.pairings:  # contacts given by geometry: proved to touch here (gap 0), or refused naming one
        try:
            model.matrix.check_contacts(model.matrix.values(conf))
        except InputError as exc:
            raise type(exc)(f"{path}: {exc}") from None
    for k, v in _solved(model, assignments).items():  # crank angles solved from the joints (loop closure)
        conf.setdefault(k, v)
    ts = parse_torques(torques, path)
    selected = [f for f in hand.fingers if finger is None or f.name == finger]
    for name in ts:
        where = f"{path}: --torques {name}"
        if name not in fingers:
            raise InputError(f"{where}: unknown finger; expected one of {', '.join(fingers)}")
        if finger is not None and name != finger:
            raise InputError(f"{where}: finger {name} is not analysed (--finger {finger})")
        if name not in drives:
            raise InputError(f"{where}: finger {name} has no four-bar or tendon drive, so {_FORCES_EQ} does not apply")
        n = fingers[name].n
        if len(ts[name]) != n:
            expected = ", ".join(["T_a"] + [f"T_{j}" for j in range(2, n + 1)])
            raise InputError(f"{where}: {len(ts[name])} torques; finger {name} has {n} phalanges, "
                             f"expected {n}: {expected}")
    out = []
    for f in selected:
        d = drives.get(f.name)
        if d is None:
            out.append(FingerForces(f.name))
            continue
        prismatic = [j.name for j in f.joints if j.kind != "revolute"]
        if prismatic:
            raise InputError(f"{path}: fingers: finger {f.name} has prismatic joints ({', '.join(prismatic)}); the "
                             f"force analysis of a {d.kind} drive takes revolute joints")
        locations = _finger_locations(model, f, conf)
        fat, shown = _finger_at(model, f, d, conf, set(assignments))
        t = ts.get(f.name, (sympy.Integer(1),) + (sympy.Integer(0),) * (f.n - 1))
        try:
            r = finger_forces(d.model, locations, fat, t, lengths=None if d.kind == "four_bar" else f.lengths)
        except InputError as exc:
            msg = str(exc)
            for local, name in [(f"theta_{j}", jt.name) for j, jt in enumerate(f.joints, start=1)] + \
                    sorted(d.coordinates.items()):
                msg = msg.replace(f"'{local}'", f"'{name}'")
            if "does not close" in msg and d.coordinates:
                msg += f" (the crank angles {', '.join(sorted(d.coordinates.values()))} are configuration coordinates)"
            raise type(exc)(f"{path}: finger {f.name} ({d.kind.replace('_', '-')} drive): {msg}") from None
        out.append(FingerForces(f.name, d, r, locations, shown, tuple(t), f.name not in ts))
    return out


def forces_command(args) -> int:
    """``symclosure forces``: exact contact forces of every driven finger and the phalanges that eject.

    Exit status 0 whatever the forces (an ejection is a result, not an error).
    """
    from symclosure.model.forces import forces_report

    params = parse_parameters(getattr(args, "param", None), args.file)
    results = model_forces(args.file, args.at, args.torques, args.finger, params)
    model = load(args.file, params)
    out = [f"{args.file}: {model.name}", f"contact forces {_FORCES_EQ}; f_i < 0: the phalanx would have to pull, "
                                         f"the object is ejected"]
    ejections = []
    for r in results:
        if r.result is None:
            out.append(f"finger {r.finger}: no underactuated drive: forces not defined by {_FORCES_EQ} "
                       f"(no four-bar or tendon drive on this finger)")
            continue
        n = len(r.torques)
        names = ", ".join(["T_a"] + [f"T_{j}" for j in range(2, n + 1)])
        lines = [f"finger {r.finger} ({r.drive.kind.replace('_', '-')} drive from {r.drive.source}):",
                 f"  at {', '.join(f'{k}={v}' for k, v in r.at.items())}",
                 f"  contacts k = ({', '.join(sympy.sstr(k) for k in r.locations)})",
                 f"  t = ({names}) = ({', '.join(sympy.sstr(x) for x in r.torques)})"
                 + ("  (default: unit actuator torque, no springs)" if r.default_torques else "")]
        lines += ["  " + line for line in forces_report(r.result).splitlines()]
        out.append("\n".join(lines))
        ejections += [f"{r.finger} phalanx {i}" for i in r.result.ejected]
    if any(r.result is not None for r in results):
        out.append("summary: ejection at " + ", ".join(ejections) if ejections else "summary: no ejection")
    print("\n".join(out))
    return 0
