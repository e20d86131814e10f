r"""The adequacy stage: the paper's reduced model (7) against full axisymmetric elasticity.

Eq. (7) idealises the joint three ways: the particle is a half-space loaded by
normal pressure only (the bonded interface's shear is dropped), the binder is in
uniaxial strain (w2 = h p/E2, no bulging at its free edge), and E1, E2 are moduli of
the right kind. The finite-element reference (:mod:`bindercontact.fem.normal`) makes none of
these choices. Modules: ``datasets`` (the sweep, the thin-layer limit, the punch
checks, the FEM's convergence, the larger map), ``cost`` (the cost per point of each
model, timings only), ``judges`` (the verdicts, read from the datasets), ``tangential``
(the reduced tangential model against mode-1 FEM, and its verdicts), ``common``,
``figures``. The edge-aware layer model against FEM is the layer stage
(:mod:`bindercontact.replication.stages.layer`), the law that chooses its model the law
stage (:mod:`bindercontact.replication.stages.law`).

Units: the sweep runs at a = 1 and G2 = 1, so compliances are given in units of
1/(a G2); the punch checks at E1 = 1, in units of 1/(a E1). The stiffness ratio is
E1/M2, the paper's E1/E2 with E2 read as the constrained modulus.
"""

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
from bindercontact.replication.stages.adequacy.tangential import (
                                                                judge_tangential_adequacy_claims,
                                                                tangential_adequacy_dataset,
)

__all__ = ["COMPARED", "TIMED", "adequacy_dataset", "binder_moduli", "convergence_dataset", "cost_dataset",
           "extrapolate_to_zero", "judge_adequacy_claims", "judge_tangential_adequacy_claims", "punch_dataset",
           "sweep_dataset", "tangential_adequacy_dataset", "thin_layer_dataset", "thin_layer_slopes",
           "validity_domain", "within"]
