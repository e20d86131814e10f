# One rule per figure of FIGURE_TABLE (common.smk): NetCDF in, PNG out.

for figure_name, figure in FIGURE_TABLE.items():

    rule:
        name:
            figure_name
        input:
            results(*figure["inputs"]),
        output:
            fig=report(
                f"{FIGURES}/{figure_name}.png",
                caption=f"../captions/{figure_name}.rst",
                category=f"{figure['stage']}: {STAGES[figure['stage']]}",
            ),
        params:
            draw=f"stages.{figure['stage']}.figures:{figure_name}",
            style=plot_style(),
        log:
            f"{LOGS}/{figure_name}.log",
        benchmark:
            f"{BENCHMARKS}/{figure_name}.tsv",
        conda:
            ENV
        script:
            "../scripts/figure.py"
