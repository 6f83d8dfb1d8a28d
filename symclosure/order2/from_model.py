r"""Order 2 straight from a hand model: the constraint functions :math:`\varphi_i(w)` it generates (issue 12, item 4).

Every variable is a *displacement* from the model's configuration :math:`w_0`
(so :math:`w_0 = 0`): the object's studied motions (a rotation about the palm
origin, then a translation, :func:`symclosure.model.geometry.object_placement`)
and every joint (:math:`\theta = \theta_0 + \delta\theta`, with the exact
cosine and sine of :math:`\theta_0`). The gradients at 0 are M's rows (eq. 34).

* a contact given by geometry: its exact gap function (:mod:`symclosure.model.geometry`);
* a unidirectional mechanism at a member of position :math:`q(\theta)`:
  :math:`\varphi = \delta\,(q(w) - q(w_0))` — the ratchet's "relative"
  convention, the mechanism locking at whatever value it has at :math:`w_0`
  (eq. 4, 24-27); with ``relative_to``, the difference of the two members;
* a locked member: the two functions :math:`\pm(q(w) - q(w_0))`.

A member's position is its ``position`` expression, or the joints' positions
through constant ratios; a ratio that depends on the configuration (a four-bar
finger) has no closed-form position here and is refused, as are contacts placed
by hand (no shapes) and features exact to first order only (a parametric curve).
"""

from __future__ import annotations

import sympy

from symclosure.errors import InputError
from symclosure.order2.constraints import ConstraintSystem

__all__ = ["has_constraint_functions", "system_from_model"]


def has_constraint_functions(model) -> bool:
    """Whether the model's shapes give its unilateral constraint functions, so that an undetermined grasp goes on
    to order 2 (``certify``, ``derive``, ``sweep``): every contact from a (feature, pad) pairing, none placed by hand."""
    return bool(model.grasp.pairings) and not model.grasp.contacts


def system_from_model(model, assignments=None) -> ConstraintSystem:
    """The :class:`~symclosure.order2.constraints.ConstraintSystem` of a model at a configuration (module docstring)."""
    from symclosure.model.geometry import configuration_substitution, displacement_symbols
    from symclosure.model.transmission import velocity_row

    path = model.path or model.name
    grasp, gm = model.grasp, model.matrix
    conf = model.configuration_with(assignments or {})
    M0 = gm.at(conf)  # proves every contact and loop at w0
    vals = gm.values(conf)
    legacy = [c.name for c in grasp.contacts]
    if legacy:
        raise InputError(f"{path}: contact {legacy[0]} is placed by hand (location, normal), not by shapes; order 2 "
                         f"needs the shapes of the object and the pads (docs/geometry.rst)")
    motions = grasp.object.motions
    disp = displacement_symbols(motions)
    joints = [j for f in grasp.hand.fingers for j in f.joints]
    # the variables, named after the motions and the joints: the displacements are renamed in the same
    # (simultaneous) substitution that puts in the configuration's values, one pass over each function
    final = {m: sympy.Symbol(m, real=True) for m in motions} | {j.name: sympy.Symbol(j.name, real=True)
                                                                for j in joints}
    dj = {j.symbol: final[j.name] for j in joints}
    at_w = configuration_substitution(vals, gm.angles, {j.symbol: (j.kind, dj[j.symbol]) for j in joints},
                                      {disp[m]: final[m] for m in motions})

    names, phis, relative = [], [], []
    for c in grasp.pairings:
        cf = grasp.contact_functions[c.name]
        if not cf.exact:
            raise InputError(f"{path}: contact {c.name}: its gap is exact to first order only (feature "
                             f"{c.feature!r} of a parametric curve); order 2 needs a closed-form gap")
        names.append(f"contact {c.name}")
        phis.append(at_w(cf.phi))
        relative.append(False)
    G = grasp.hand.graph

    def position(node):
        data = G.nodes[node]
        if data["position"] is not None:
            return at_w(data["position"])
        r = velocity_row(G, node)
        if r is None:
            return None
        if any(x.free_symbols for x in r):
            raise InputError(f"{path}: transmission member {node}: its ratios depend on the configuration (a four-bar "
                             f"or a cable), so its position has no closed form here; order 2 from this model is not "
                             f"available")
        return sum((r[0, k] * dj[j.symbol] for k, j in enumerate(joints)), sympy.Integer(0))

    for n in G.nodes:
        for u in G.nodes[n]["unidirectional"]:
            q = position(u.at)
            if q is not None and u.relative_to is not None:
                q2 = position(u.relative_to)
                q = None if q2 is None else q - q2
            if q is None or sympy.expand(q - q.xreplace({d: 0 for d in final.values()})) == 0:
                continue  # dropped from K too (unidirectional_matrix): no joint motion reaches it
            names.append(f"unidirectional {u.name}")
            phis.append(u.direction * q)
            relative.append(True)
        if G.nodes[n]["control"] == "locked":
            q = position(n)
            if q is not None:
                names += [f"locked {n} (+)", f"locked {n} (-)"]
                phis += [q, -q]
                relative += [True, True]
    variables = [final[m] for m in motions] + [final[j.name] for j in joints]
    phis = [sympy.sympify(p) for p in phis]
    system = ConstraintSystem(
        variables=tuple(variables), constraints=tuple(phis), at=(sympy.Integer(0),) * len(variables),
        names=tuple(names), name=model.name, source=model.source,
        notes=("variables are displacements from the model's configuration (w0 = 0): the object rotated about the "
               "palm origin then translated, each joint from its value",),
        relative=tuple(relative),
    )
    if system.g != M0.cols:  # pragma: no cover - the columns are M's
        raise InputError(f"{path}: {system.g} variables for {M0.cols} columns of M")
    return system
