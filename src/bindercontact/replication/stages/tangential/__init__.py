"""The tangential stage: eq. (12) as posed (scalar) and the full Cerruti (vector) model.

Scenes are set in units a = 1, G2 = 1 (so G1 = G1/G2 and compliances are in units of
1/(a G2); tractions per unit force P_x are in units P_x/a^2). Every solve goes
through :mod:`bindercontact.reduced.tangential`. Modules:

``sweep``         the Fig. 4 scene: both models, the closed forms, the limits;
``coupling``      scalar against vector as a function of nu1;
``derivation``    the numbers behind the derivation (12)-(37) and its errata;
``convergence``   error against a fine reference as the resolution grows;
``cost``          error against wall time (the only dataset with timings,
                  ``contains_timings = 1``);
``judges``        the verdicts, read from those datasets.
"""

from bindercontact.replication.stages.tangential.convergence import convergence_dataset
from bindercontact.replication.stages.tangential.cost import cost_dataset
from bindercontact.replication.stages.tangential.coupling import coupling_dataset
from bindercontact.replication.stages.tangential.derivation import derivation_dataset, fx_direct
from bindercontact.replication.stages.tangential.judges import (
                                                                judge_coupling_claims,
                                                                judge_derivation_claims,
                                                                judge_limit_claims,
                                                                judge_sweep_claims,
)
from bindercontact.replication.stages.tangential.sweep import sweep_dataset

__all__ = ["convergence_dataset", "cost_dataset", "coupling_dataset", "derivation_dataset", "fx_direct",
           "judge_coupling_claims", "judge_derivation_claims", "judge_limit_claims", "judge_sweep_claims",
           "sweep_dataset"]
