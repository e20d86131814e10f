"""Where the build's time goes: every job's benchmark file (Snakemake's ``benchmark:``) in one table.

Each rule writes ``results/benchmarks/<rule>.tsv`` (``<rule>/<wildcards>.tsv`` for a rule
with wildcards): the job's wall time ``s``, its peak resident memory ``max_rss`` (MB), its
CPU time and mean load. Snakemake samples the job's processes every 0.5 s at first, then
every 30 s: the memory and CPU time of a short-lived subprocess (YADE) can be missed or
undercounted; the wall time is exact.
Writes two CSV files: one row per job (rule, wildcards, seconds, max RSS, CPU seconds),
longest first, and one row per rule (jobs, total and longest seconds, largest max RSS),
largest total first, beside the benchmark files. Run by the rule ``rule_times`` after a full build, or by hand after
any part of it:

    python workflow/scripts/rule_times.py results/benchmarks results/benchmarks/rule_times.csv \
        results/benchmarks/rule_times_by_rule.csv
"""

import argparse
from pathlib import Path

import pandas as pd


def job_table(folder) -> pd.DataFrame:
    """One row per benchmark file under ``folder`` (a repeated benchmark: the mean of its runs)."""
    folder = Path(folder)
    rows = []
    for path in sorted(folder.rglob("*.tsv")):
        nested = path.parent != folder
        bench = pd.read_csv(path, sep="\t").apply(pd.to_numeric, errors="coerce")  # "NA": too short to sample
        rows.append({"rule": path.parent.name if nested else path.stem, "wildcards": path.stem if nested else "",
                     "seconds": bench["s"].mean(), "max_rss_mb": bench["max_rss"].max(),
                     "cpu_seconds": bench["cpu_time"].mean(), "mean_load_percent": bench["mean_load"].mean()})
    table = pd.DataFrame(rows, columns=["rule", "wildcards", "seconds", "max_rss_mb", "cpu_seconds",
                                        "mean_load_percent"])
    return table.sort_values("seconds", ascending=False, ignore_index=True)


def rule_table(jobs: pd.DataFrame) -> pd.DataFrame:
    """One row per rule: its jobs, their total and longest wall time, the largest peak memory, and the
    rule's share of the total job time."""
    by_rule = jobs.groupby("rule").agg(jobs=("seconds", "size"), total_seconds=("seconds", "sum"),
                                       longest_seconds=("seconds", "max"), max_rss_mb=("max_rss_mb", "max"),
                                       cpu_seconds=("cpu_seconds", "sum"))
    by_rule["share"] = by_rule["total_seconds"] / by_rule["total_seconds"].sum()
    return by_rule.sort_values("total_seconds", ascending=False).reset_index()


def write_tables(folder, jobs_csv, rules_csv) -> None:
    jobs = job_table(folder)
    jobs.to_csv(jobs_csv, index=False, float_format="%.6g")
    rule_table(jobs).to_csv(rules_csv, index=False, float_format="%.6g")


if "snakemake" in globals():
    from bindercontact.replication.workflow_support import logged

    with logged(snakemake):
        write_tables(Path(snakemake.output.jobs).parent, snakemake.output.jobs, snakemake.output.rules)
elif __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder", help="the benchmark files' folder (results/benchmarks)")
    parser.add_argument("jobs_csv", help="the table of jobs to write")
    parser.add_argument("rules_csv", help="the table of rules to write")
    opts = parser.parse_args()
    write_tables(opts.folder, opts.jobs_csv, opts.rules_csv)
