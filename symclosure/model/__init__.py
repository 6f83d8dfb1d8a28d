"""Hand and grasp models: sympy derives J, P, S, K and M from a description of the hand (issue 4).

See :doc:`/models` for the model-file schema. The pieces, following §III.B:

* :mod:`.objects` — the object and its studied motions, contact rows (eq. 6, 17-20);
* :mod:`.contacts` — contacts on phalanges or on the palm (eq. 10, 35);
* :mod:`.fingers` — serial fingers, forward kinematics and :func:`finger_jacobian` (eq. 11-16);
* :mod:`.transmission` — the transmission graph, K (eq. 26-32) and the hand's class (§II.A.2);
* :mod:`.hand` — the grasp and :func:`constraint_matrix` (eq. 23, 33-35);
* :mod:`.evaluate` — M compiled once into an exact evaluator;
* :mod:`.modelfile` — TOML model files; :mod:`.commands` — the CLI entry points.
"""

from symclosure.model.contacts import Contact
from symclosure.model.fingers import Finger, Joint, closed_form_jacobian, finger_jacobian, phalanx_frames, rotation
from symclosure.model.hand import (
    Grasp,
    GraspMatrix,
    Hand,
    constraint_matrix,
    hand_jacobian,
    palm_rows,
    projection_matrix,
    selection_matrix,
)
from symclosure.model.objects import GraspedObject, contact_row
from symclosure.model.quantities import Angle, angle
from symclosure.model.transmission import (
    FingerDrive,
    HandClass,
    Link,
    Member,
    Transmission,
    Unidirectional,
    hand_class,
    transmission_graph,
    unidirectional_matrix,
    velocity_row,
)

__all__ = [
    "Angle",
    "Contact",
    "Finger",
    "FingerDrive",
    "Grasp",
    "GraspMatrix",
    "GraspedObject",
    "Hand",
    "HandClass",
    "Joint",
    "Link",
    "Member",
    "Transmission",
    "Unidirectional",
    "angle",
    "closed_form_jacobian",
    "constraint_matrix",
    "contact_row",
    "finger_jacobian",
    "hand_class",
    "hand_jacobian",
    "palm_rows",
    "phalanx_frames",
    "projection_matrix",
    "rotation",
    "selection_matrix",
    "transmission_graph",
    "unidirectional_matrix",
    "velocity_row",
]
