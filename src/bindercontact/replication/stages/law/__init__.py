r"""The law stage: the contact law that chooses its model (:mod:`bindercontact.chooser`).

Modules: ``datasets`` (the modelling-error envelopes of the reduced models from the layer
model, their validation, the law on the layer stage's held-out FEM points and its
model-choice map, and their verdicts), ``figures``.

Units: a = 1, G2 = 1 (compliances in 1/(a G2)); errors dimensionless.
"""

from bindercontact.replication.stages.law.datasets import (
                                                           envelope_dataset,
                                                           envelope_validation_dataset,
                                                           judge_contact_law_claims,
                                                           judge_envelope_claims,
                                                           law_heldout_dataset,
                                                           model_choice_dataset,
                                                           write_envelope,
)

__all__ = ["envelope_dataset", "envelope_validation_dataset", "judge_contact_law_claims", "judge_envelope_claims",
           "law_heldout_dataset", "model_choice_dataset", "write_envelope"]
