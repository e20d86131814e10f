"""The replication pipeline's library: what the Snakemake rules call.

``io`` (NetCDF with units and provenance), ``claims`` (the ledger of the paper's
claims and their verdicts), ``report`` (the replication report), ``archive`` (archives
and their verification), ``plotting`` (the figures' shared style),
``config`` (validation of the workflow's configuration), ``sweeps``, ``progress``
and ``workflow_support`` (glue for ``workflow/scripts``), and
``stages.<topic>``, one package per stage: builders (``*_dataset``) compute Datasets
from config values, judges (``judge_*``) read Datasets and return verdicts, figures
(``figures.fig_*``) draw them.

The contact-law library (the top level of :mod:`bindercontact`) never imports this
package; it depends on xarray, netCDF4, matplotlib, yaml and Jinja2.
"""
