r"""The layer stage: the edge-aware layer model (:mod:`bindercontact.layer.normal`,
:mod:`bindercontact.layer.tangential`) against FEM, and its tables.

Modules: ``normal`` and ``tangential`` (the model against FEM on held-out points drawn at
random over the box, normal and tangential, and their verdicts), ``table`` (the model at
closed-form cost, :mod:`bindercontact.fastlaw.layer_interpolated`: its table, built in chunks,
and the table's validation), ``figures``.

Units: a = 1, G2 = 1, so compliances are in units of 1/(a G2).
"""

from bindercontact.replication.stages.layer.normal import draw_points, judge_layer_claims, layer_validation_dataset
from bindercontact.replication.stages.layer.table import (
                                                          judge_layer_table_claims,
                                                          layer_table_chunk_dataset,
                                                          layer_table_slice_dataset,
                                                          layer_table_validation_dataset,
                                                          write_layer_table,
)
from bindercontact.replication.stages.layer.tangential import (
                                                               judge_layer_tangential_claims,
                                                               layer_tangential_validation_dataset,
)

__all__ = ["draw_points", "judge_layer_claims", "judge_layer_table_claims", "judge_layer_tangential_claims",
           "layer_table_chunk_dataset", "layer_table_slice_dataset", "layer_table_validation_dataset",
           "layer_tangential_validation_dataset", "layer_validation_dataset", "write_layer_table"]
