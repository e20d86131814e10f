r"""The adequacy stage: the paper's reduced model (7) against full axisymmetric elasticity.

Eq. (7) idealises the joint three ways: the particle is a half-space loaded by
normal pressure only (the bonded interface's shear is dropped), the binder is in
uniaxial strain (w2 = h p/E2, no bulging at its free edge), and E1, E2 are moduli of
the right kind. The finite-element reference (:mod:`bindercontact.fem.normal`) makes none of
these choices. Modules: ``datasets`` (the sweep, the thin-layer limit, the punch
checks, the FEM's convergence), ``cost`` (the cost per point of each model, timings
only), ``judges`` (the verdicts, read from the datasets),
``tangential`` (the reduced tangential model against mode-1 FEM, and its verdicts),
``layer`` and ``layer_tangential`` (the edge-aware layer model against FEM on held-out
points, normal and tangential, and their verdicts), ``chooser`` (the modelling-error
envelope of the contact law that chooses its model, its validation, the law on the
held-out points and its model-choice map).

Units: the sweep runs at a = 1 and G2 = 1, so compliances are given in units of
1/(a G2); the punch checks at E1 = 1, in units of 1/(a E1). The stiffness ratio is
E1/M2, the paper's E1/E2 with E2 read as the constrained modulus.
"""

from bindercontact.replication.stages.adequacy.chooser import (
                                                                envelope_dataset,
                                                                envelope_validation_dataset,
                                                                judge_contact_law_claims,
                                                                judge_envelope_claims,
                                                                law_heldout_dataset,
                                                                model_choice_dataset,
                                                                write_envelope,
)
from bindercontact.replication.stages.adequacy.common import COMPARED, TIMED, within
from bindercontact.replication.stages.adequacy.cost import cost_dataset
from bindercontact.replication.stages.adequacy.datasets import (
                                                                adequacy_dataset,
                                                                binder_moduli,
                                                                convergence_dataset,
                                                                punch_dataset,
                                                                sweep_dataset,
                                                                thin_layer_dataset,
)
from bindercontact.replication.stages.adequacy.judges import (
                                                                extrapolate_to_zero,
                                                                judge_adequacy_claims,
                                                                thin_layer_slopes,
                                                                validity_domain,
)
from bindercontact.replication.stages.adequacy.layer import draw_points, judge_layer_claims, layer_validation_dataset
from bindercontact.replication.stages.adequacy.layer_table import (
                                                                judge_layer_table_claims,
                                                                layer_table_chunk_dataset,
                                                                layer_table_validation_dataset,
                                                                write_layer_table,
)
from bindercontact.replication.stages.adequacy.layer_tangential import (
                                                                judge_layer_tangential_claims,
                                                                layer_tangential_validation_dataset,
)
from bindercontact.replication.stages.adequacy.tangential import (
                                                                judge_tangential_adequacy_claims,
                                                                tangential_adequacy_dataset,
)

__all__ = ["COMPARED", "TIMED", "adequacy_dataset", "binder_moduli", "convergence_dataset", "cost_dataset",
           "draw_points", "envelope_dataset", "envelope_validation_dataset", "extrapolate_to_zero",
           "judge_adequacy_claims", "judge_contact_law_claims", "judge_envelope_claims", "judge_layer_claims",
           "judge_layer_table_claims", "judge_layer_tangential_claims", "judge_tangential_adequacy_claims",
           "law_heldout_dataset", "layer_table_chunk_dataset", "layer_table_validation_dataset",
           "layer_tangential_validation_dataset", "layer_validation_dataset", "model_choice_dataset",
           "punch_dataset", "sweep_dataset", "tangential_adequacy_dataset", "thin_layer_dataset",
           "thin_layer_slopes", "validity_domain", "within", "write_envelope", "write_layer_table"]
