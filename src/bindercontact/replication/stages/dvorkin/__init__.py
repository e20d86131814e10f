r"""The dvorkin stage: touching grains and Dvorkin's contact-cement law.

Modules: ``factors`` (Dvorkin's law as rockphypy and open_petro_elastic code it, against
the exact touching-grain model of :mod:`bindercontact.reduced.spheres`, and the film-to-touching
sweep), ``verification`` (the evidence for the sphere-gap solvers), ``figures``.
"""

from bindercontact.replication.stages.dvorkin.factors import (
                                                              FIT,
                                                              LIBRARIES,
                                                              PROBLEMS,
                                                              TOLERANCES,
                                                              accuracy_table,
                                                              alpha_scheme1,
                                                              cement_for_lambda_n,
                                                              factors_dataset,
                                                              judge_factors_claims,
                                                              judge_touching_claims,
                                                              lambda_band,
                                                              porosity_for_alpha,
                                                              relative_error,
                                                              rockphypy_factors,
                                                              runs,
                                                              touching_dataset,
)
from bindercontact.replication.stages.dvorkin.verification import judge_verification_claims, verification_dataset

__all__ = ["FIT", "LIBRARIES", "PROBLEMS", "TOLERANCES", "accuracy_table", "alpha_scheme1", "cement_for_lambda_n",
           "factors_dataset", "judge_factors_claims", "judge_touching_claims", "judge_verification_claims",
           "lambda_band", "porosity_for_alpha", "relative_error", "rockphypy_factors", "runs", "touching_dataset",
           "verification_dataset"]
