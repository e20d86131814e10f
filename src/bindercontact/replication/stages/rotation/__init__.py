r"""The rotation stage: the joint's stiffness against rotation, so far its twisting stiffness.

The torsion FEM (:mod:`bindercontact.fem.torsion`) is checked against its exact limits
(Reissner–Sagoci's bonded disc with a stiff binder, the twisted thin layer with a rigid
particle) and for convergence, and the closed-form twisting law C1t + C2t
(:func:`bindercontact.closed_form.twisting_compliance`) is judged against it over a box of
joints. The paper has no twisting law: every claim here is the library's. Modules:
``twisting`` (the dataset), ``judges`` (the verdicts, read from it), ``figures``.

Units: a = 1, G2 = 1, so compliances phi/T are in units of 1/(G2 a^3); the stiffness
ratio is G1/G2.
"""

from bindercontact.replication.stages.rotation.judges import (
                                                              judge_twisting_claims,
                                                              observed_orders,
                                                              successive_change_ratios,
)
from bindercontact.replication.stages.rotation.twisting import twisting_dataset

__all__ = ["judge_twisting_claims", "observed_orders", "successive_change_ratios", "twisting_dataset"]
