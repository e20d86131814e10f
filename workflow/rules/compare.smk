# compare: the Fig. 4 comparison (normal and tangential, drawn in those stages), the
# accuracy-versus-cost chart and the replication report.


FIGURE_TABLE.update(
    {
        "fig_cost": {"stage": "compare", "inputs": ["normal/cost.nc", "tangential/cost.nc", "fastlaw/cost.nc"],
                     "claims": ["fastlaw-throughput"]},
    }
)


rule compare:
    input:
        figures_of("compare"),
        list(REPORT.values()),
