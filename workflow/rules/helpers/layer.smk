# Helpers of the layer rules (layer.smk).

LAYER_TABLE_AXES = ("h0_over_a", "nu2", "log10_ratio", "d", "nu1")


def layer_table_counts(problem):
    """Nodes per axis of ``problem``'s table, in the table's axis order."""
    return [section("layer.table")["counts"][problem][k] for k in LAYER_TABLE_AXES]
