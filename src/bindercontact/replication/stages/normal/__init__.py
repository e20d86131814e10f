"""The normal stage: the normal compliance of eq. (7) solved, and the claims judged from it.

Scenes are set in units a = 1, E2 = 1 (so E1 = E1/E2 and compliances are in units of
1/(a E2)); every solver call goes through :mod:`bindercontact.reduced.normal`. Modules:

``sweep``         the Fig. 4 scene: every method, the closed forms, the limits;
``convergence``   error of each method as its resolution grows;
``stability``     extreme scenes, condition numbers, Gauss rules at the log singularity;
``cost``          accuracy against wall time (the only dataset with timings,
                  ``contains_timings = 1``);
``errata``        the Appendix A scheme as printed against its intended form;
``judges``        the verdicts, read from those datasets.
"""

from bindercontact.replication.stages.normal.convergence import convergence_dataset
from bindercontact.replication.stages.normal.cost import cost_dataset, cost_table
from bindercontact.replication.stages.normal.errata import appendix_a_variant, errata_dataset
from bindercontact.replication.stages.normal.judges import (
                                                            judge_errata_claims,
                                                            judge_limit_claims,
                                                            judge_scheme_claims,
                                                            judge_sweep_claims,
)
from bindercontact.replication.stages.normal.stability import stability_dataset
from bindercontact.replication.stages.normal.sweep import sweep_dataset

__all__ = ["appendix_a_variant", "convergence_dataset", "cost_dataset", "cost_table", "errata_dataset",
           "judge_errata_claims", "judge_limit_claims", "judge_scheme_claims", "judge_sweep_claims",
           "stability_dataset", "sweep_dataset"]
