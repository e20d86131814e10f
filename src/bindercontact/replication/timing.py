"""Wall-clock timing for the benchmark datasets (never used in tests' assertions)."""

from __future__ import annotations

import time

import numpy as np


def median_seconds(call, repeats: int) -> float:
    """Median wall time of ``call()`` over ``repeats`` runs (at least one), in seconds."""
    times = []
    for _ in range(max(1, int(repeats))):
        start = time.perf_counter()
        call()
        times.append(time.perf_counter() - start)
    return float(np.median(times))
