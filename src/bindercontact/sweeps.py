"""Chunked sweeps: split a parameter axis into jobs, gather the parts into one Dataset.

A large sweep is run as several jobs (one per value of d, say), so a cluster can run
them side by side; :func:`gather` joins the parts along the chunked dimension.
Variables without that dimension (e.g. C2z over the ratio axis) must agree between
parts and are taken once.
"""

from __future__ import annotations

import xarray as xr


def gather(*parts: xr.Dataset, dim: str = "d") -> xr.Dataset:
    """Concatenate chunk Datasets along ``dim``; other variables must be identical."""
    if not parts:
        raise ValueError("gather needs at least one part (allowed: one or more Datasets)")
    for p in parts:
        if dim not in p.dims:
            raise ValueError(f"a part lacks the dimension {dim!r} (allowed: parts chunked along {dim!r})")
    out = xr.concat(parts, dim=dim, data_vars="minimal", coords="minimal", compat="equals",
                    join="exact", combine_attrs="drop_conflicts")
    for name, var in parts[0].variables.items():
        out[name].attrs = dict(var.attrs)
    return out.sortby(dim)
